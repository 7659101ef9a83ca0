// Copies between OFX image memory and crackfx::Image. Pure (no OFX calls), unit tested.
#pragma once

#include <cstddef>
#include <string>

#include "crackfx/image.h"
#include "crackfx/status.h"
#include "ofxCore.h"

namespace crackfx::ofx {

// What an OFX image handle says about its pixels.
struct OfxPixels {
  const void* data = nullptr;   // kOfxImagePropData: pixel (bounds.x1, bounds.y1)
  OfxRectI bounds{0, 0, 0, 0};  // kOfxImagePropBounds, pixel coordinates
  OfxRectI rod{0, 0, 0, 0};     // kOfxImagePropRegionOfDefinition, pixel coordinates
  std::ptrdiff_t rowBytes = 0;  // kOfxImagePropRowBytes, may be negative
  int components = 0;           // 1 (Alpha), 3 (RGB) or 4 (RGBA)
  int bytesPerSample = 4;       // 1 (kOfxBitDepthByte), 2 (Short) or 4 (Float)
  // kOfxImageUnPreMultiplied: RGB not yet multiplied by A (RGBA images only)
  bool unpremultiplied = false;
};

// Bytes per sample of a kOfxBitDepth* string; 0 if unknown (or Half, which we do not take).
int depthBytes(const char* depth);

// Number of samples per pixel of a kOfxImageComponent* string; 0 if unknown.
int componentCount(const char* components);

// Checks that rows hold what the depth and components say, so no copy reads or writes past a
// row. A host whose rows are exactly as long as 8 or 16-bit pixels while it says float (some
// hosts ignore the depth the effect asks for but still report it) is read at the depth its rows
// show, with a warning in `note`; any other mismatch fails, naming `clipLabel`.
Status checkLayout(OfxPixels& pixels, const char* clipLabel, std::string& note);

// The effect's frame in pixel coordinates: (0, 0) to (width, height).
struct FrameSize {
  int width = 0;
  int height = 0;
};

// The frame of a host that says nothing of its project: the image's region of definition from
// the origin to its top right.
FrameSize regionFrame(const OfxPixels& pixels);

// A frame image of the clip: the image placed in `frame` by its bounds (pixel (x, y) of the
// host's image is pixel (x, y) of the frame); pixels the host did not supply (outside `bounds`)
// are transparent black, the OFX rule, and pixels outside the frame are left out. Alpha images
// give 1 channel, RGB and RGBA give 4 (RGB gets alpha 1); 8 and 16-bit samples are scaled to
// [0, 1]; unpremultiplied RGBA is premultiplied (the effect works on premultiplied colours).
// Fails, naming `clipLabel`, when the frame is empty or the layout unsupported.
Status copyToImage(const OfxPixels& pixels, const char* clipLabel, FrameSize frame, Image& out);

// The same frame image without a copy, when the host's pixels already are one: float RGBA or
// Alpha, premultiplied, bounds exactly the frame, rows bottom to top without padding. `out`
// then borrows them
// (valid while the host's image is held); false leaves `out` alone.
bool borrowFrameImage(const OfxPixels& pixels, FrameSize frame, Image& out);

// Writes `window` of `src` (4 channels, pixel (x, y) of the frame at src.at(x - origin.x, ...))
// into an RGBA output image of any depth: float as is, 8 and 16-bit clamped to [0, 1], rounded.
void copyFromImage(const Image& src, int originX, int originY, const OfxRectI& window,
                   const OfxPixels& dst);

}  // namespace crackfx::ofx
