#include "effect/output_packing.h"

#include <algorithm>

namespace crackfx::fracture {
namespace {

template <class Fn>
void forPixels(const PixelRect& window, Fn fn) {
  for (int y = window.y1; y < window.y2; ++y) {
    for (int x = window.x1; x < window.x2; ++x) fn(x, y);
  }
}

}  // namespace
Image imageOver(const PixelRect& window, int channels) {
  return Image(PixelRect{window.x1, window.y1, window.x1 + std::max(1, window.width()),
                         window.y1 + std::max(1, window.height())},
               channels);
}

void packDepth(const Image& depth, const Image& id, const PixelRect& window, const ImageView& out) {
  forPixels(window, [&](int x, int y) {
    float* o = out.at(x, y);
    o[0] = *depth.atFrame(x, y);
    o[1] = *id.atFrame(x, y);
    o[2] = 0.0f;
    o[3] = 1.0f;
  });
}

void packMotion(const Image& motion, double renderScale, const PixelRect& window,
                const ImageView& out) {
  forPixels(window, [&](int x, int y) {
    const float* m = motion.atFrame(x, y);
    float* o = out.at(x, y);
    o[0] = float(m[0] * renderScale);
    o[1] = float(m[1] * renderScale);
    o[2] = 0.0f;
    o[3] = 1.0f;
  });
}

void fadeShadow(const Image& painted, float fade, const PixelRect& window, const ImageView& out) {
  if (fade >= 1.0f) return;
  forPixels(window, [&](int x, int y) {
    float* o = out.at(x, y);
    const bool inside = x >= 0 && y >= 0 && x < painted.width && y < painted.height;
    const float p = inside ? painted.at(x, y)[0] : 0.0f;
    const float v = p * (1.0f - fade) + o[0] * fade;
    std::fill(o, o + 4, v);
  });
}

void copyRedToAllChannels(const PixelRect& window, const ImageView& out) {
  forPixels(window, [&](int x, int y) {
    float* o = out.at(x, y);
    std::fill(o + 1, o + 4, o[0]);
  });
}

}  // namespace crackfx::fracture
