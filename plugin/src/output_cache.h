// The last frame's outputs, for hosts that render one frame once per option of the Output choice
// in a row (the crackfx CLI's --layers): when the same frame comes back with another output,
// every output is computed in one pass (crackfx::renderFrameOutputs) and the following ones are
// copies. A frame rendered once costs nothing extra. Pure (no OFX calls), unit tested.
//
// The key is the caller's: it must cover everything the frame depends on except the Output
// choice (every other parameter, the inputs' content, the time, the frame duration, the window
// and the render scale), since a stale hit would be a wrong frame (see frameKey).
//
// Memory: while a combined frame is kept, one RGBA float image of the window per output (seven:
// about 230 MB at 1920x1080), released once every output has been served or another frame comes.
// Thread safe: concurrent renders (tiles) share it under a lock; computing happens outside it.
#pragma once

#include <array>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "crackfx/effect.h"

namespace crackfx::ofx {

// What a frame depends on besides the Output choice, as one hash.
struct FrameKeyParts {
  std::uint64_t settings = 0;  // settingsKey(settings, "output")
  std::uint64_t inputs = 0;    // crackfx::hashInputs
  double time = 0;             // seconds of effect time
  double frameDuration = 0;    // seconds
  PixelRect window;
  double renderScale[2] = {1, 1};
  double pixelAspect = 1;
  bool general = false;  // the General context (else Filter)
};
std::uint64_t frameKey(const FrameKeyParts& parts);

class OutputCache {
 public:
  // Renders request.window of params.output into `out` through the cache; `key` from frameKey.
  Status render(std::uint64_t key, const EffectInputs& inputs, const EffectParams& params,
                const FrameRequest& request, const ImageView& out, Diagnostics* diagnostics);
  void clear();

  struct Counts {
    int single = 0;    // renders of one output
    int combined = 0;  // renders of every output at once
    int copied = 0;    // outputs served from a combined render
  };
  Counts counts() const;

 private:
  struct Frame {
    std::uint64_t key = 0;
    bool valid = false;
    OutputPass last = OutputPass::Beauty;  // the output rendered alone for this key
    bool combined = false;                 // `passes` hold every output
    PixelRect window;
    std::array<Image, kOutputPassCount> passes;
    std::array<bool, kOutputPassCount> served{};
    std::vector<std::string> warnings;  // the combined render's, replayed with each copy
  };
  bool serve(std::uint64_t key, OutputPass output, const PixelRect& window, const ImageView& out,
             Diagnostics* diagnostics);
  // `alreadyServed`: the output the frame was first rendered alone for.
  Status renderCombined(std::uint64_t key, OutputPass alreadyServed, const EffectInputs& inputs,
                        const EffectParams& params, const FrameRequest& request,
                        const ImageView& out, Diagnostics* diagnostics);

  mutable std::mutex mutex_;
  Frame frame_;
  Counts counts_;
};

}  // namespace crackfx::ofx
