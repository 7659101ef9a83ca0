#include "io/exr_zip_chunks.h"

#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfVersion.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <thread>

#include "crackfx/key.h"
#include "io/exr_memory_stream.h"
#include "io/exr_repeat.h"
#include "io/half_convert.h"

namespace crackfx::io {
namespace {

// The channels in the order a file stores them (by name, byte by byte).
std::vector<const ExrChannel*> fileOrder(const std::vector<ExrChannel>& channels) {
  std::vector<const ExrChannel*> sorted;
  for (const ExrChannel& c : channels) sorted.push_back(&c);
  std::sort(sorted.begin(), sorted.end(),
            [](const ExrChannel* a, const ExrChannel* b) { return a->name < b->name; });
  return sorted;
}

// File row y (top first) of one channel, as the file stores its samples (little-endian).
void appendRow(const ExrChannel& c, int y, int width, int height, std::vector<float>& floats,
               std::vector<std::uint16_t>& halves, std::string& raw) {
  const std::size_t n = std::size_t(width);
  if (c.half != nullptr) {
    const std::uint16_t* row = c.half->bits.data() + std::size_t(height - 1 - y) * n;
    raw.append(reinterpret_cast<const char*>(row), n * sizeof(std::uint16_t));
    return;
  }
  const Image& image = *c.image;
  const float* in = image.row(height - 1 - y) + c.component;
  const std::size_t step = std::size_t(image.channels);
  floats.resize(n);
  for (std::size_t x = 0; x < n; ++x) floats[x] = in[x * step];
  if (c.floatPixels) {
    raw.append(reinterpret_cast<const char*>(floats.data()), n * sizeof(float));
    return;
  }
  halves.resize(n);
  floatsToHalves(floats.data(), n, halves.data());
  raw.append(reinterpret_cast<const char*>(halves.data()), n * sizeof(std::uint16_t));
}

// OpenEXR's ZIP compressor on one chunk: the bytes split into their even and odd halves, each
// byte then stored as its difference from the one before (plus 128), then zlib. The result has
// the capacity of its size: a frame keeps its chunks until the next frame is written.
std::string zipCompress(const std::string& raw, int level, std::string& scratch,
                        std::string& zipped) {
  const std::size_t n = raw.size();
  scratch.resize(n);
  char* t1 = scratch.data();
  char* t2 = scratch.data() + (n + 1) / 2;
  for (std::size_t i = 0; i < n; ++i) *(i % 2 == 0 ? t1++ : t2++) = raw[i];
  auto* t = reinterpret_cast<unsigned char*>(scratch.data());
  int previous = n > 0 ? t[0] : 0;
  for (std::size_t i = 1; i < n; ++i) {
    const int d = int(t[i]) - previous + (128 + 256);
    previous = t[i];
    t[i] = static_cast<unsigned char>(d);
  }
  uLong size = compressBound(uLong(n));
  zipped.resize(size);
  if (compress2(reinterpret_cast<Bytef*>(zipped.data()), &size,
                reinterpret_cast<const Bytef*>(scratch.data()), uLong(n), level) != Z_OK) {
    throw std::runtime_error("ZIP compression (zlib) failed");
  }
  return size < n ? std::string(zipped.data(), size) : raw;
}

template <class T>
void appendLittleEndian(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);  // x86-64 and ARM64: LE
}

// The chunks as a single-part scan-line file (magic number, version with long names allowed,
// the header, the line offset table, then each chunk's first row, size and bytes).
std::string fileOf(const Imf::Header& header, const std::vector<std::string>& stored, int top,
                   int linesPerChunk) {
  std::string file;
  appendLittleEndian<std::int32_t>(file, Imf::MAGIC);
  appendLittleEndian<std::int32_t>(file, Imf::EXR_VERSION | Imf::LONG_NAMES_FLAG);
  MemoryOStream headerBytes;
  header.writeTo(headerBytes);
  file += headerBytes.bytes;
  std::uint64_t offset = file.size() + 8 * stored.size();
  for (const std::string& chunk : stored) {
    appendLittleEndian<std::uint64_t>(file, offset);
    offset += 8 + chunk.size();
  }
  for (std::size_t c = 0; c < stored.size(); ++c) {
    appendLittleEndian<std::int32_t>(file, std::int32_t(top + int(c) * linesPerChunk));
    appendLittleEndian<std::int32_t>(file, std::int32_t(stored[c].size()));
    file += stored[c];
  }
  return file;
}

std::uint64_t layoutOf(const std::vector<const ExrChannel*>& sorted, int width, int height,
                       int lines, int level) {
  KeyBuilder key(0x7a69706c61796f74ull);
  key.add(width).add(height).add(lines).add(level);
  for (const ExrChannel* c : sorted) key.add(c->name).add(c->floatPixels);
  return key.value();
}

}  // namespace

bool chunkedZip(ExrCompression compression) {
  return compression == ExrCompression::Zip || compression == ExrCompression::Zips;
}

void writeZipPixels(Imf::OutputFile& file, const Imf::Header& header,
                    const std::vector<ExrChannel>& channels, ZipChunks& previous) {
  const Imath::Box2i& box = header.dataWindow();
  const int width = box.max.x - box.min.x + 1, height = box.max.y - box.min.y + 1;
  const int lines = header.compression() == Imf::ZIPS_COMPRESSION ? 1 : 16;
  const int level = header.zipCompressionLevel();
  const std::vector<const ExrChannel*> sorted = fileOrder(channels);
  ZipChunks now;
  now.layout = layoutOf(sorted, width, height, lines, level);
  const bool same = previous.layout == now.layout;
  const int count = (height + lines - 1) / lines;
  now.hashes.resize(std::size_t(count));
  now.stored.resize(std::size_t(count));
  const int threads = int(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
  std::vector<int> reused(static_cast<std::size_t>(threads), 0);
  // Chunks k, k + n, k + 2n... on thread k: each chunk's bytes depend on its samples alone.
  auto work = [&](int first, int step) {
    std::vector<float> floats;
    std::vector<std::uint16_t> halves;
    std::string raw, scratch, zipped;
    for (int c = first; c < count; c += step) {
      raw.clear();
      for (int y = c * lines; y < std::min(height, (c + 1) * lines); ++y) {
        for (const ExrChannel* channel : sorted) {
          appendRow(*channel, y, width, height, floats, halves, raw);
        }
      }
      const std::size_t i = std::size_t(c);
      now.hashes[i] = sampleHash(raw.data(), raw.size());
      if (same && previous.hashes[i] == now.hashes[i]) {
        now.stored[i] = std::move(previous.stored[i]);
        ++reused[std::size_t(first)];
        continue;
      }
      // Stored compressed only when that is smaller, as OpenEXR stores a chunk.
      now.stored[i] = zipCompress(raw, level, scratch, zipped);
    }
  };
  std::vector<std::exception_ptr> failed(static_cast<std::size_t>(threads));
  auto guarded = [&](int k) {
    try {
      work(k, threads);
    } catch (...) {
      failed[std::size_t(k)] = std::current_exception();
    }
  };
  std::vector<std::thread> helpers;
  for (int k = 1; k < threads; ++k) helpers.emplace_back(guarded, k);
  guarded(0);
  for (std::thread& t : helpers) t.join();
  for (const std::exception_ptr& e : failed) {
    if (e) std::rethrow_exception(e);
  }
  for (int n : reused) now.reused += n;
  const std::string bytes = fileOf(header, now.stored, box.min.y, lines);
  MemoryIStream stream(bytes.data(), bytes.size());
  Imf::InputFile in(stream);
  file.copyPixels(in);
  previous = std::move(now);
}

}  // namespace crackfx::io
