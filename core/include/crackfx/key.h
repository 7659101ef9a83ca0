// The one way crackfx builds a cache key: every value the cached thing depends on is added, in
// a fixed order, to a 64-bit hash. A key is stable across processes and builds of the same
// version. Each parameter struct says which fields it has beside its definition, in a
// `hashFields(KeyBuilder&, const Params&)` next to it, so that a key takes a struct whole and a
// field added to the struct is added to it there (tests/core/test_keys.cpp changes every field
// of every parameter struct and checks that the key changes).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "crackfx/geometry.h"
#include "crackfx/rng.h"

namespace crackfx {

class KeyBuilder {
 public:
  // `domain`: a different starting value for each kind of key, so two kinds never collide by
  // adding the same values.
  explicit KeyBuilder(std::uint64_t domain = 0x637261636b667821ull) : hash_(mix64(domain)) {}
  // A key that starts from `state` itself, unmixed: the host's shot keys have always started
  // so, and frames already written carry them.
  static KeyBuilder fromState(std::uint64_t state) {
    KeyBuilder key;
    key.hash_ = state;
    return key;
  }

  // Integers (sign-extended), bools, enums, floating point numbers (every bit), fixed arrays,
  // vectors and strings (their size first), and any struct with a hashFields (found by ADL).
  template <class T>
  KeyBuilder& add(const T& value) {
    if constexpr (std::is_same_v<T, bool>) {
      mixIn(value ? 1 : 0);
    } else if constexpr (std::is_enum_v<T>) {
      mixIn(std::uint64_t(static_cast<std::underlying_type_t<T>>(value)));
    } else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) {
      mixIn(std::uint64_t(std::int64_t(value)));
    } else if constexpr (std::is_integral_v<T>) {
      mixIn(std::uint64_t(value));
    } else if constexpr (std::is_floating_point_v<T>) {
      mixIn(bitsOf(double(value)));  // a float converts to double exactly
    } else if constexpr (std::is_array_v<T>) {
      for (const auto& element : value) add(element);
    } else {
      hashFields(*this, value);
    }
    return *this;
  }
  template <class T>
  KeyBuilder& add(const std::vector<T>& values) {
    add(values.size());
    for (const T& v : values) add(v);
    return *this;
  }
  KeyBuilder& add(const std::string& text) {
    add(text.size());
    return addBytes(text.data(), text.size());
  }
  // Raw bytes, eight at a time (the tail with the count, so a shorter run never matches).
  KeyBuilder& addBytes(const void* data, std::size_t count) {
    const auto* p = static_cast<const unsigned char*>(data);
    std::size_t i = 0;
    for (; i + 8 <= count; i += 8) {
      std::uint64_t word;
      std::memcpy(&word, p + i, 8);
      mixIn(word);
    }
    std::uint64_t tail = 0;
    std::memcpy(&tail, p + i, count - i);
    mixIn(tail ^ (std::uint64_t(count - i) << 56));
    return *this;
  }

  std::uint64_t value() const { return hash_; }

 private:
  void mixIn(std::uint64_t v) { hash_ = mix64(hash_ ^ v); }
  std::uint64_t hash_;
};

inline void hashFields(KeyBuilder& key, const Vec2& v) {
  key.add(v.x).add(v.y);
}
inline void hashFields(KeyBuilder& key, const Vec3& v) {
  key.add(v.x).add(v.y).add(v.z);
}

}  // namespace crackfx
