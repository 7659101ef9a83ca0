// EXR streams in memory: bytes read as a file (a frame kept by ExrRepeats, for
// OutputFile::copyPixels), and bytes written into a string.
#pragma once

#include <OpenEXR/ImfIO.h>

#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>

namespace crackfx::io {

class MemoryIStream : public Imf::IStream {
 public:
  // `bytes` must outlive the stream.
  MemoryIStream(const char* bytes, std::size_t size)
      : Imf::IStream("a frame in memory"), bytes_(bytes), size_(size) {}
  bool read(char c[], int n) override {
    if (n < 0 || position_ + std::size_t(n) > size_) {
      throw std::runtime_error("a frame in memory: read past its end");
    }
    std::memcpy(c, bytes_ + position_, std::size_t(n));
    position_ += std::size_t(n);
    return position_ < size_;
  }
  uint64_t tellg() override { return position_; }
  void seekg(uint64_t position) override { position_ = std::size_t(position); }

 private:
  const char* bytes_;
  std::size_t size_;
  std::size_t position_ = 0;
};

// Writes append to `bytes`; no seeking back (a header, or a file written in order, needs none).
class MemoryOStream : public Imf::OStream {
 public:
  MemoryOStream() : Imf::OStream("bytes in memory") {}
  void write(const char c[], int n) override { bytes.append(c, std::size_t(n)); }
  uint64_t tellp() override { return bytes.size(); }
  void seekp(uint64_t) override { throw std::runtime_error("bytes in memory: no seeking"); }
  std::string bytes;
};

}  // namespace crackfx::io
