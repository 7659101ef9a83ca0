// What makes a frame file this shot's frame. `crackfx render` writes the shot key into every
// frame's header, so that a later render (render --resume, a requeued farm task) can tell a
// finished frame from a foreign or stale one by its content, not by its existence.
#pragma once

#include <atomic>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "crackfx/status.h"
#include "ofx/instance.h"

namespace crackfx::job {

using Attributes = std::vector<std::pair<std::string, std::string>>;

// The attribute holding the shot key.
inline constexpr const char* kShotKeyAttribute = "crackfx:shot";

// One "crackfx:input:CLIP" attribute per connected input clip of `instance`, in its clips' order:
// the 64-bit hash (16 hex digits) of the image the clip gives the plug-in at `frame`, as decoded
// and colour converted, so a file saved again with the same pixels, or the same pixels given
// without a file, name the same input. A still's image is hashed once.
Status inputAttributes(const host::Instance& instance, int frame, Attributes* out);

// Decodes the images inputAttributes names for `frame` on a thread of its own, from the last
// clip back while the render fetches them from the first (so that a cold frame's files are
// decoded two at a time), then hashes them at the lowest priority, so that the first frame of a
// render finds them hashed: the hashes take the cores the render leaves idle (while the
// simulation runs on one), not the time after its render. The images and hashes are the same
// whoever computes them. Stops between images when destroyed.
class InputHashesAhead {
 public:
  InputHashesAhead(const host::Instance& instance, int frame);
  ~InputHashesAhead();
  InputHashesAhead(const InputHashesAhead&) = delete;
  InputHashesAhead& operator=(const InputHashesAhead&) = delete;

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// The shot key of a frame file, 16 hex digits: a hash of its attributes (plug-in identity and
// version, context, every parameter value, the inputs' identity, in order), the frame, the
// frame rate, the pixel type and this program's version.
std::string shotKey(const Attributes& attributes, int frame, double framesPerSecond,
                    bool floatPixels);

}  // namespace crackfx::job
