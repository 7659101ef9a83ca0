// Output paths with a frame number: "out/shot.####.exr" (four digits, zero padded) or
// "out/shot.%04d.exr" (printf style). A path without a pattern names a single frame.
#pragma once

#include <string>

#include "crackfx/status.h"

namespace crackfx::job {

struct OutputPattern {
  std::string prefix;  // text before the frame number
  std::string suffix;  // text after it
  int padding = 0;     // minimum digits (zero padded)
  bool hasFrame = false;

  // The path of one frame; negative frames keep their sign before the padded digits.
  std::string pathFor(int frame) const;
};

// Finds the frame pattern in the file name of `path` (input sequences use this too). Fails with
// more than one pattern.
Status parseFramePattern(const std::string& path, OutputPattern* pattern);
// parseFramePattern, and the path must name an .exr file.
Status parseOutputPattern(const std::string& path, OutputPattern* pattern);

}  // namespace crackfx::job
