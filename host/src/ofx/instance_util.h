// Small helpers shared by the instance_*.cpp files (private to the host runtime).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "crackfx/image.h"
#include "ofxImageEffect.h"

namespace crackfx::host::detail {

inline bool succeeded(OfxStatus status) {
  return status == kOfxStatOK || status == kOfxStatReplyDefault;
}

inline std::vector<double> rectValues(const OfxRectD& r) {
  return {r.x1, r.y1, r.x2, r.y2};
}
inline std::vector<int> rectValues(const PixelRect& r) {
  return {r.x1, r.y1, r.x2, r.y2};
}

inline OfxRectD rectFrom(const std::vector<double>& v) {
  if (v.size() < 4) return {0, 0, 0, 0};
  return {v[0], v[1], v[2], v[3]};
}

inline OfxRectD unite(const OfxRectD& a, const OfxRectD& b) {
  return {std::min(a.x1, b.x1), std::min(a.y1, b.y1), std::max(a.x2, b.x2), std::max(a.y2, b.y2)};
}

// Canonical coordinates: x = pixel x * pixel aspect ratio / render scale, y = pixel y / render
// scale (the scale is image pixels per canonical pixel: 1 at full size, 0.5 for a half proxy).

// Pixels touched by a canonical rectangle.
inline PixelRect pixelsOf(const OfxRectD& r, double pixelAspectRatio, double scale = 1.0) {
  auto lo = [](double v) { return int(std::max(-1e9, std::floor(v))); };
  auto hi = [](double v) { return int(std::min(1e9, std::ceil(v))); };
  // Multiplied before dividing, so that at scale 1 these are x / ratio exactly.
  return {lo(r.x1 * scale / pixelAspectRatio), lo(r.y1 * scale),
          hi(r.x2 * scale / pixelAspectRatio), hi(r.y2 * scale)};
}

// The canonical rectangle of a pixel rectangle.
inline OfxRectD canonicalOf(const PixelRect& r, double pixelAspectRatio, double scale = 1.0) {
  return {r.x1 * pixelAspectRatio / scale, r.y1 / scale, r.x2 * pixelAspectRatio / scale,
          r.y2 / scale};
}

// The first depth in the host's order of preference that the plug-in also lists.
inline std::string bestDepth(const std::vector<std::string>& supported) {
  for (const char* depth : {kOfxBitDepthFloat, kOfxBitDepthShort, kOfxBitDepthByte}) {
    if (supported.empty() ||
        std::find(supported.begin(), supported.end(), depth) != supported.end()) {
      return depth;
    }
  }
  return kOfxBitDepthFloat;
}

// The components a clip gets when `wanted` is what the pixels have.
inline std::string bestComponents(const std::vector<std::string>& supported,
                                  const std::string& wanted) {
  auto has = [&](const char* c) {
    return supported.empty() || std::find(supported.begin(), supported.end(), c) != supported.end();
  };
  if (has(wanted.c_str())) return wanted;
  for (const char* c : {kOfxImageComponentRGBA, kOfxImageComponentRGB, kOfxImageComponentAlpha}) {
    if (has(c)) return c;
  }
  return kOfxImageComponentRGBA;
}

inline std::string frameName(double time) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", time);
  return buf;
}

}  // namespace crackfx::host::detail
