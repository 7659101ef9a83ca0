// What every fuzz target shares: the libFuzzer entry points, and FUZZ_CHECK, which turns a
// broken promise of the code under test (not only a crash) into a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv);

namespace crackfx::fuzz {

[[noreturn]] inline void fail(const char* file, int line, const char* what,
                              const std::string& detail) {
  std::fprintf(stderr, "%s:%d: broken promise: %s %s\n", file, line, what, detail.c_str());
  std::abort();
}

// Reads the input front to back: small numbers to steer the target, the rest as text.
class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | byte();
    return v;
  }
  // An int in [lo, hi].
  int range(int lo, int hi) {
    const std::uint64_t span = std::uint64_t(std::int64_t(hi) - lo) + 1;
    return int(std::int64_t(lo) + std::int64_t(u32() % span));
  }
  bool flag() { return (byte() & 1) != 0; }
  // Up to `max` bytes as text.
  std::string text(std::size_t max) {
    std::size_t n = 0;
    while (n < max && at_ + n < size_ && data_[at_ + n] != '\n') ++n;
    std::string s(reinterpret_cast<const char*>(data_ + at_), n);
    at_ += n + (at_ + n < size_ ? 1 : 0);  // the newline
    return s;
  }
  std::string rest() {
    std::string s(reinterpret_cast<const char*>(data_ + at_), size_ - at_);
    at_ = size_;
    return s;
  }
  std::size_t left() const { return size_ - at_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

}  // namespace crackfx::fuzz

#define FUZZ_CHECK(condition, detail)                                                \
  do {                                                                               \
    if (!(condition)) ::crackfx::fuzz::fail(__FILE__, __LINE__, #condition, detail); \
  } while (0)
