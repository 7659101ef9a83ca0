#include "io/exr_repeat.h"

#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "crackfx/key.h"
#include "io/exr_memory_stream.h"

namespace crackfx::io {
namespace {

// xxHash64's lane step (its published constants), on four lanes at once: a content hash of a
// frame's samples at a few GB/s, about 2 ms for a 1080p float RGBA frame, against 55 ms to
// compress it.
constexpr std::uint64_t kPrime1 = 0x9e3779b185ebca87ull, kPrime2 = 0xc2b2ae3d27d4eb4full;

std::uint64_t lane(std::uint64_t acc, std::uint64_t word) {
  acc += word * kPrime2;
  acc = (acc << 31) | (acc >> 33);
  return acc * kPrime1;
}

}  // namespace

std::uint64_t sampleHash(const void* data, std::size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint64_t acc[4] = {1, 2, 3, 4};
  std::size_t i = 0;
  for (; i + 32 <= bytes; i += 32) {
    std::uint64_t w[4];
    std::memcpy(w, p + i, sizeof w);
    for (int k = 0; k < 4; ++k) acc[k] = lane(acc[k], w[k]);
  }
  KeyBuilder key(0x73616d706c6573ull);
  key.add(acc).add(bytes);
  return key.addBytes(p + i, bytes - i).value();
}

namespace {

// The images the channels read, each once, in the order first read.
std::vector<const Image*> imagesOf(const std::vector<ExrChannel>& channels) {
  std::vector<const Image*> images;
  for (const ExrChannel& c : channels) {
    if (c.half != nullptr || std::find(images.begin(), images.end(), c.image) != images.end()) {
      continue;
    }
    images.push_back(c.image);
  }
  return images;
}

}  // namespace

std::uint64_t exrPixelsKey(const std::vector<ExrChannel>& channels, int width, int height,
                           ExrCompression compression) {
  KeyBuilder key(0x65787270786c73ull);
  key.add(width).add(height).add(compression);
  const std::vector<const Image*> images = imagesOf(channels);
  for (const ExrChannel& c : channels) {
    key.add(c.name).add(c.floatPixels).add(c.half != nullptr);
    if (c.half != nullptr) {
      key.add(sampleHash(c.half->bits.data(), c.half->bits.size() * sizeof(std::uint16_t)));
      continue;
    }
    key.add(c.component).add(std::find(images.begin(), images.end(), c.image) - images.begin());
  }
  for (const Image* image : images) {
    key.add(image->width).add(image->height).add(image->channels);
    key.add(sampleHash(image->data(), image->sampleCount() * sizeof(float)));
  }
  return key.value();
}

bool ExrRepeats::copyPixels(std::uint64_t key, Imf::OutputFile& file) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (key != key_ || file_.empty()) return false;
  MemoryIStream stream(file_.data(), file_.size());
  Imf::InputFile in(stream);
  file.copyPixels(in);
  ++copies_;
  return true;
}

bool ExrRepeats::writeZipFile(Imf::OStream& out, const Imf::Header& header,
                              const std::vector<ExrChannel>& channels) {
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    io::writeZipFile(out, header, channels, zip_);
    reusedChunks_ += zip_.reused;
    return zip_.clamped;
  } catch (...) {
    zip_ = ZipChunks();  // its chunks may have been moved into the failed frame's
    throw;
  }
}

int ExrRepeats::reusedChunks() {
  std::lock_guard<std::mutex> lock(mutex_);
  return reusedChunks_;
}

int ExrRepeats::copies() {
  std::lock_guard<std::mutex> lock(mutex_);
  return copies_;
}

void ExrRepeats::keep(std::uint64_t key, std::vector<char> file) {
  std::lock_guard<std::mutex> lock(mutex_);
  key_ = key;
  file_ = std::move(file);
}

}  // namespace crackfx::io
