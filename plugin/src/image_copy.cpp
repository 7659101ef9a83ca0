#include "image_copy.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "ofxImageEffect.h"

namespace crackfx::ofx {

int componentCount(const char* components) {
  if (components == nullptr) return 0;
  if (std::strcmp(components, kOfxImageComponentRGBA) == 0) return 4;
  if (std::strcmp(components, kOfxImageComponentRGB) == 0) return 3;
  if (std::strcmp(components, kOfxImageComponentAlpha) == 0) return 1;
  return 0;
}

namespace {

const float* rowAt(const OfxPixels& px, int y) {
  const auto* base = static_cast<const unsigned char*>(px.data);
  return reinterpret_cast<const float*>(base + std::ptrdiff_t(y - px.bounds.y1) * px.rowBytes);
}

}  // namespace

Status copyToImage(const OfxPixels& px, const char* clipLabel, Image& out) {
  const std::string clip = clipLabel;
  const int width = px.rod.x2, height = px.rod.y2;
  if (width <= 0 || height <= 0) {
    return Status::error(clip + ": the image is empty; connect a clip with pixels in it");
  }
  if (px.components != 1 && px.components != 3 && px.components != 4) {
    return Status::error(clip + ": unsupported channels; give it an RGBA or Alpha image");
  }
  if (px.data == nullptr && px.bounds.x2 > px.bounds.x1 && px.bounds.y2 > px.bounds.y1) {
    return Status::error(clip + ": the host gave an image without pixel data");
  }
  const int channels = px.components == 1 ? 1 : 4;
  out = Image(width, height, channels, 0.0f);
  // Only pixels both supplied and inside the frame [0, width) x [0, height).
  const int x1 = std::max(px.bounds.x1, 0), x2 = std::min(px.bounds.x2, width);
  const int y1 = std::max(px.bounds.y1, 0), y2 = std::min(px.bounds.y2, height);
  for (int y = y1; y < y2; ++y) {
    const float* src = rowAt(px, y) + std::ptrdiff_t(x1 - px.bounds.x1) * px.components;
    float* dst = out.at(x1, y);
    if (px.components == 3) {
      for (int x = x1; x < x2; ++x, src += 3, dst += 4) {
        dst[0] = src[0];
        dst[1] = src[1];
        dst[2] = src[2];
        dst[3] = 1.0f;
      }
    } else if (x2 > x1) {
      std::memcpy(dst, src, std::size_t(x2 - x1) * std::size_t(channels) * sizeof(float));
    }
  }
  return Status::success();
}

}  // namespace crackfx::ofx
