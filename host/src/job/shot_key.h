// What makes a frame file this shot's frame. `crackfx render` writes the shot key into every
// frame's header, so that a later render (render --resume, a requeued farm task) can tell a
// finished frame from a foreign or stale one by its content, not by its existence.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "crackfx/status.h"

namespace crackfx::job {

using Attributes = std::vector<std::pair<std::string, std::string>>;

// An input clip as the command line gives it.
struct InputFile {
  std::string clip;         // OFX clip name, e.g. "Source"
  std::string path;         // file, or sequence pattern (plate.####.png)
  std::string colourSpace;  // as given with --colorspace; empty: the file's default
};

// The attribute holding the shot key.
inline constexpr const char* kShotKeyAttribute = "crackfx:shot";

// One "crackfx:input:CLIP" attribute per input, in the order given: the 64-bit content hash of
// the clip's file at `frame` (16 hex digits), then " colorspace NAME" when one was given. A file
// is hashed once per process while its size and modification time stay the same.
Status inputAttributes(const std::vector<InputFile>& inputs, int frame, Attributes* out);

// The shot key of a frame file, 16 hex digits: a hash of its attributes (plug-in identity and
// version, context, every parameter value, the inputs' identity, in order), the frame, the
// frame rate, the pixel type and this program's version.
std::string shotKey(const Attributes& attributes, int frame, double framesPerSecond,
                    bool floatPixels);

}  // namespace crackfx::job
