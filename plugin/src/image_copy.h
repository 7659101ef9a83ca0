// Copies between OFX image memory and crackfx::Image. Pure (no OFX calls), unit tested.
#pragma once

#include <cstddef>

#include "crackfx/image.h"
#include "crackfx/status.h"
#include "ofxCore.h"

namespace crackfx::ofx {

// What an OFX image handle says about its pixels (float samples only).
struct OfxPixels {
  const void* data = nullptr;   // kOfxImagePropData: pixel (bounds.x1, bounds.y1)
  OfxRectI bounds{0, 0, 0, 0};  // kOfxImagePropBounds, pixel coordinates
  OfxRectI rod{0, 0, 0, 0};     // kOfxImagePropRegionOfDefinition, pixel coordinates
  std::ptrdiff_t rowBytes = 0;  // kOfxImagePropRowBytes, may be negative
  int components = 0;           // 1 (Alpha), 3 (RGB) or 4 (RGBA)
};

// Number of float samples per pixel of a kOfxImageComponent* string; 0 if unknown.
int componentCount(const char* components);

// A frame image of the clip: pixel (0, 0) is the frame's bottom-left, its size is the image's
// region of definition (x2, y2); pixels the host did not supply (outside `bounds`) are
// transparent black. Alpha images give 1 channel, RGB and RGBA give 4 (RGB gets alpha 1).
// Fails, naming `clipLabel`, when the image has no pixels or an unsupported layout.
Status copyToImage(const OfxPixels& pixels, const char* clipLabel, Image& out);

}  // namespace crackfx::ofx
