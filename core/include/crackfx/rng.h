// Deterministic random numbers keyed by identity, never by call order: value(seed, stream, index)
// is the same on every machine, thread count and library version (no std::*_distribution, whose
// output the C++ standard leaves unspecified).
#pragma once

#include <cstdint>
#include <cstring>

namespace crackfx {

// SplitMix64 finaliser: a bijective 64-bit mix.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// The bits of a double, for hashing a value exactly (every bit of it counts).
inline std::uint64_t bitsOf(double v) {
  std::uint64_t bits;
  static_assert(sizeof bits == sizeof v);
  std::memcpy(&bits, &v, sizeof bits);
  return bits;
}

constexpr std::uint64_t hashKey(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  return mix64(mix64(mix64(seed) ^ stream) ^ index);
}

// Uniform in [0, 1), 53 bits.
constexpr double uniform01(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  return double(hashKey(seed, stream, index) >> 11) * (1.0 / 9007199254740992.0);
}

// Streams: one per kind of random decision, so adding one kind never shifts another.
enum RngStream : std::uint64_t {
  kStreamSites = 1,
  kStreamZig = 2,
  kStreamBurst = 3,
  kStreamSpin = 4,
  kStreamShadowSamples = 5,
  kStreamPixelSamples = 6,
  kStreamDemo = 7,
};

// A small sequential generator for one entity: Rng(seed, stream, entityId).next() ...
class Rng {
 public:
  constexpr Rng(std::uint64_t seed, std::uint64_t stream, std::uint64_t entity)
      : key_(hashKey(seed, stream, entity)) {}
  constexpr double next01() {
    return double(mix64(key_ + counter_++) >> 11) * (1.0 / 9007199254740992.0);
  }
  constexpr double range(double lo, double hi) { return lo + (hi - lo) * next01(); }

 private:
  std::uint64_t key_;
  std::uint64_t counter_ = 0;
};

}  // namespace crackfx
