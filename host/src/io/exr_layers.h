// Writing frames of several layers: one OpenEXR file whose channels come from several RGBA
// images (e.g. R,G,B,A from the beauty render, shadow.Y from the shadow render's red), written
// with OpenEXR's own API, ZIP compressed, atomically, with reproducible metadata (as
// exr_write.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "crackfx/image.h"
#include "crackfx/status.h"
#include "io/exr_write.h"

namespace crackfx::io {

// One channel's samples already rounded to half (their bits, as Imath::half(float) rounds),
// rows bottom to top, no padding: a quarter of an RGBA float image's memory.
struct HalfSamples {
  int width = 0, height = 0;
  std::vector<std::uint16_t> bits;
};

struct ExrChannel {
  std::string name;              // e.g. "R", "shadow.Y", "motion.X"
  const Image* image = nullptr;  // RGBA or 1 channel, rows bottom to top; all the same size
  int component = 0;             // which of the image's channels
  bool floatPixels = false;      // 32-bit float; else half
  // Instead of `image`: the samples as half, written as they are (floatPixels false).
  const HalfSamples* half = nullptr;
};

// Channel names must be unique; OpenEXR stores them sorted by name. `options.floatPixels` is
// ignored (each channel says); the attributes, frame and pixel aspect ratio are written as
// writeExrAtomic writes them.
Status writeChannelsExrAtomic(const std::string& path, const std::vector<ExrChannel>& channels,
                              const ExrWriteOptions& options);

}  // namespace crackfx::io
