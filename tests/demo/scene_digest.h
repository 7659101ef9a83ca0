// A digest of a whole demo scene, for comparing scenes made in different processes.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

#include "demo_scenes.h"

namespace crackfx::demo {

inline std::uint64_t mixDigest(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  return h * 0xbf58476d1ce4e5b9ull;
}

inline std::uint64_t textDigest(std::uint64_t h, const std::string& text) {
  for (unsigned char c : text) h = mixDigest(h, c);
  return mixDigest(h, text.size());
}

// Every sample's bits, every size, every parameter name and value.
inline std::uint64_t sceneDigest(const DemoScene& scene) {
  std::uint64_t h = textDigest(0, scene.name);
  for (const DemoImage* image :
       {&scene.plate, &scene.frontMatte, &scene.backMatte, &scene.shadowMatte, &scene.background}) {
    h = mixDigest(mixDigest(mixDigest(h, image->width), image->height), image->channels);
    for (float sample : image->pixels) {
      std::uint32_t bits;
      std::memcpy(&bits, &sample, sizeof bits);
      h = mixDigest(h, bits);
    }
  }
  for (const DemoParam& p : scene.params) h = textDigest(textDigest(h, p.name), p.value);
  return h;
}

}  // namespace crackfx::demo
