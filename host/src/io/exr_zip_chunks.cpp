#include "io/exr_zip_chunks.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfVersion.h>
#include <zlib.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <thread>

#include "crackfx/key.h"
#include "io/cpus.h"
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

// One row of an RGBA image rounded to half, each channel's samples together: the rows a chunk's
// half channels of that image take theirs from, converted once for all four.
struct HalfRow {
  const Image* image = nullptr;
  int row = -1;
  std::vector<std::uint16_t> interleaved, planes;
  bool clamped = false;  // a sample converted was over the half range

  const std::uint16_t* plane(const Image& of, int y, int component) {
    const std::size_t n = std::size_t(of.width);
    if (image != &of || row != y) {
      interleaved.resize(4 * n);
      planes.resize(4 * n);
      clamped = floatsToHalves(of.row(y), 4 * n, interleaved.data()) || clamped;
      deinterleaveFour(interleaved.data(), n, planes.data());
      image = &of, row = y;
    }
    return planes.data() + std::size_t(component) * n;
  }
};

// The scratch rows of one thread's chunks.
struct RowScratch {
  std::vector<float> floats;
  std::vector<std::uint16_t> halves;
  HalfRow rgba;
  bool clamped = false;  // a sample of the other half rows was over the half range

  bool anyClamped() const { return clamped || rgba.clamped; }
};

// File row y (top first) of one channel, as the file stores its samples (little-endian).
void appendRow(const ExrChannel& c, int y, int width, int height, RowScratch& scratch,
               std::string& raw) {
  const std::size_t n = std::size_t(width);
  if (c.half != nullptr) {
    const std::uint16_t* row = c.half->bits.data() + std::size_t(height - 1 - y) * n;
    raw.append(reinterpret_cast<const char*>(row), n * sizeof(std::uint16_t));
    return;
  }
  const Image& image = *c.image;
  if (!c.floatPixels && image.channels == 4) {  // each sample rounds alone: the same bits
    const std::uint16_t* row = scratch.rgba.plane(image, height - 1 - y, c.component);
    raw.append(reinterpret_cast<const char*>(row), n * sizeof(std::uint16_t));
    return;
  }
  const float* in = image.row(height - 1 - y) + c.component;
  const std::size_t step = std::size_t(image.channels);
  std::vector<float>& floats = scratch.floats;
  floats.resize(n);
  for (std::size_t x = 0; x < n; ++x) floats[x] = in[x * step];
  if (c.floatPixels) {
    raw.append(reinterpret_cast<const char*>(floats.data()), n * sizeof(float));
    return;
  }
  std::vector<std::uint16_t>& halves = scratch.halves;
  halves.resize(n);
  scratch.clamped = floatsToHalves(floats.data(), n, halves.data()) || scratch.clamped;
  raw.append(reinterpret_cast<const char*>(halves.data()), n * sizeof(std::uint16_t));
}

// Bytes 0, 2, 4... of `raw` to `even` and 1, 3, 5... to `odd`: the first step of OpenEXR's
// ZIP compressor, 16 byte pairs at a time.
void splitBytes(const unsigned char* raw, std::size_t n, unsigned char* even, unsigned char* odd) {
  std::size_t i = 0;
#if defined(__SSE2__)
  const __m128i low = _mm_set1_epi16(0x00ff);
  for (; i + 32 <= n; i += 32) {
    const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(raw + i));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(raw + i + 16));
    const __m128i e = _mm_packus_epi16(_mm_and_si128(a, low), _mm_and_si128(b, low));
    const __m128i o = _mm_packus_epi16(_mm_srli_epi16(a, 8), _mm_srli_epi16(b, 8));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(even + i / 2), e);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(odd + i / 2), o);
  }
#endif
  for (; i < n; ++i) (i % 2 == 0 ? even : odd)[i / 2] = raw[i];
}

// out[0] = in[0], out[i] = in[i] - in[i - 1] + 128 (mod 256): OpenEXR's byte predictor.
void predict(const unsigned char* in, std::size_t n, unsigned char* out) {
  if (n == 0) return;
  out[0] = in[0];
  std::size_t i = 1;
#if defined(__SSE2__)
  const __m128i bias = _mm_set1_epi8(char(-128));
  for (; i + 16 <= n; i += 16) {
    const __m128i now = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + i));
    const __m128i before = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + i - 1));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i),
                     _mm_add_epi8(_mm_sub_epi8(now, before), bias));
  }
#endif
  for (; i < n; ++i) out[i] = static_cast<unsigned char>(in[i] - in[i - 1] + 128);
}

// OpenEXR's ZIP compressor on one chunk: the bytes split into their even and odd halves, each
// byte then stored as its difference from the one before (plus 128), then zlib. The result has
// the capacity of its size: a frame keeps its chunks until the next frame is written.
std::string zipCompress(const std::string& raw, int level, std::string& split,
                        std::string& predicted, std::string& zipped) {
  const std::size_t n = raw.size();
  split.resize(n);
  predicted.resize(n);
  auto* s = reinterpret_cast<unsigned char*>(split.data());
  splitBytes(reinterpret_cast<const unsigned char*>(raw.data()), n, s, s + (n + 1) / 2);
  predict(s, n, reinterpret_cast<unsigned char*>(predicted.data()));
  uLong size = compressBound(uLong(n));
  zipped.resize(size);
  if (compress2(reinterpret_cast<Bytef*>(zipped.data()), &size,
                reinterpret_cast<const Bytef*>(predicted.data()), uLong(n), level) != Z_OK) {
    throw std::runtime_error("ZIP compression (zlib) failed");
  }
  return size < n ? std::string(zipped.data(), size) : raw;
}

template <class T>
void writeLittleEndian(Imf::OStream& out, T value) {
  out.write(reinterpret_cast<const char*>(&value), int(sizeof value));  // x86-64, ARM64: LE
}

// Whether OpenEXR sets the long-names flag for `header`: a name of an attribute, of its type
// or of a channel of 32 characters or more.
bool longNames(const Imf::Header& header) {
  for (auto i = header.begin(); i != header.end(); ++i) {
    if (std::strlen(i.name()) >= 32 || std::strlen(i.attribute().typeName()) >= 32) return true;
  }
  for (auto i = header.channels().begin(); i != header.channels().end(); ++i) {
    if (std::strlen(i.name()) >= 32) return true;
  }
  return false;
}

// The file OpenEXR's OutputFile writes for a single-part scan-line `header` with these chunks
// (copyPixels from a file of them): magic number, version, the header, the line offset table,
// then each chunk's first row, size and bytes.
void writeFile(Imf::OStream& out, const Imf::Header& header, const std::vector<std::string>& stored,
               int top, int linesPerChunk) {
  writeLittleEndian<std::int32_t>(out, Imf::MAGIC);
  writeLittleEndian<std::int32_t>(
      out, Imf::EXR_VERSION | (longNames(header) ? Imf::LONG_NAMES_FLAG : 0));
  header.writeTo(out);
  std::uint64_t offset = out.tellp() + 8 * stored.size();
  std::vector<std::uint64_t> offsets;
  offsets.reserve(stored.size());
  for (const std::string& chunk : stored) {
    offsets.push_back(offset);
    offset += 8 + chunk.size();
  }
  out.write(reinterpret_cast<const char*>(offsets.data()), int(8 * offsets.size()));
  for (std::size_t c = 0; c < stored.size(); ++c) {
    writeLittleEndian<std::int32_t>(out, std::int32_t(top + int(c) * linesPerChunk));
    writeLittleEndian<std::int32_t>(out, std::int32_t(stored[c].size()));
    out.write(stored[c].data(), int(stored[c].size()));
  }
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

void writeZipFile(Imf::OStream& out, const Imf::Header& header,
                  const std::vector<ExrChannel>& channels, ZipChunks& previous) {
  header.sanityCheck();  // as OutputFile checks it
  if (header.hasType() && header.type() != Imf::SCANLINEIMAGE) {
    throw std::invalid_argument("a ZIP frame is a scan-line image");
  }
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
  const int threads = std::clamp(usableCpus().cpus, 1, 8);
  std::vector<int> reused(static_cast<std::size_t>(threads), 0);
  std::vector<char> clamped(static_cast<std::size_t>(threads), 0);
  // Chunks k, k + n, k + 2n... on thread k: each chunk's bytes depend on its samples alone.
  auto work = [&](int first, int step) {
    RowScratch rows;
    std::string raw, split, predicted, zipped;
    for (int c = first; c < count; c += step) {
      raw.clear();
      for (int y = c * lines; y < std::min(height, (c + 1) * lines); ++y) {
        for (const ExrChannel* channel : sorted) {
          appendRow(*channel, y, width, height, rows, raw);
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
      now.stored[i] = zipCompress(raw, level, split, predicted, zipped);
    }
    clamped[std::size_t(first)] = rows.anyClamped();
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
  now.clamped = std::find(clamped.begin(), clamped.end(), 1) != clamped.end();
  writeFile(out, header, now.stored, box.min.y, lines);
  previous = std::move(now);
}

}  // namespace crackfx::io
