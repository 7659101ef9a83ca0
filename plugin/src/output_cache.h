// The outputs of the frame being rendered, for hosts that render a frame once per option of the
// Output choice in a row (the crackfx CLI's --passes, a compositor showing several passes):
// no output of a frame is computed twice.
//
// - The first output of a frame is rendered alone: a frame rendered once costs nothing extra.
// - When the same frame comes back with another output, every output the host does not have
//   yet is computed in one pass (crackfx::renderFrameOutputs) and the following ones are copies.
// - When the previous frame was asked for several outputs, the next frame's first request
//   computes those outputs at once (the host is going through them frame after frame), and the
//   others of that set are copies: a host rendering N outputs a frame pays one combined render
//   a frame, not one alone and then a combined one. An output outside the set is rendered
//   alone; a frame asked for one output teaches the next that one is enough.
// Pure (no OFX calls), unit tested.
//
// The key is the caller's: it must cover everything the frame depends on except the Output
// choice (every other parameter, the inputs' content, the time, the frame duration, the window
// and the render scale), since a stale hit would be a wrong frame (see frameKey).
//
// Memory: a combined render allocates one RGBA float image of the window per output computed,
// at most 512 MB (all seven of a 2K frame; a larger window is rendered one output at a time);
// each is released once it has been served, all when another frame comes.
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

// The content hash of each clip's last image, by the host's word for it: an image whose
// identity (kOfxImagePropUniqueIdentifier, which a host changes when the image changes, with
// its bounds, row bytes, depth and components) is the last one's is not hashed again. A host
// going through the outputs of a frame hands the same images for each: with six inputs at
// 1080p, 13 ms a request. Images without an identifier are always hashed. Thread safe.
class InputHashMemo {
 public:
  // The hash remembered for `identity` of clip `clip`, or 0 (unknown; also for "").
  std::uint64_t known(int clip, const std::string& identity) const;
  void remember(int clip, const std::string& identity, std::uint64_t hash);

 private:
  struct Entry {
    std::string identity;
    std::uint64_t hash = 0;
  };
  mutable std::mutex mutex_;
  std::vector<Entry> entries_;  // by clip
};

class OutputCache {
 public:
  // All seven outputs of a 2K frame (250 MB), not of a UHD one (930 MB).
  static constexpr double kMaxCombinedBytes = 512.0 * 1024 * 1024;
  // `maxCombinedBytes`: the most a combined render may allocate for its outputs; a frame whose
  // outputs would take more is rendered one output at a time.
  explicit OutputCache(double maxCombinedBytes = kMaxCombinedBytes)
      : maxCombinedBytes_(maxCombinedBytes) {}

  // Renders request.window of params.output into `out` through the cache; `key` from frameKey.
  Status render(std::uint64_t key, const EffectInputs& inputs, const EffectParams& params,
                const FrameRequest& request, const ImageView& out, Diagnostics* diagnostics);
  void clear();

  struct Counts {
    int single = 0;    // renders of one output
    int combined = 0;  // renders of several outputs at once
    int copied = 0;    // outputs served from a combined render
  };
  Counts counts() const;

 private:
  using OutputSet = unsigned;  // bit i: OutputPass(i)

  struct Frame {
    std::uint64_t key = 0;
    bool valid = false;
    PixelRect window;
    OutputSet asked = 0;     // the outputs requested for this key so far
    OutputSet computed = 0;  // the outputs `passes` hold
    OutputSet served = 0;    // the outputs already given to the host (alone or copied)
    bool combined = false;   // a combined render was made for this key
    std::array<Image, kOutputPassCount> passes;
    std::vector<std::string> warnings;  // the combined render's, replayed with each copy
  };
  // What to do with a request, decided under the lock.
  enum class Action { Copied, Single, Combine };
  Action plan(std::uint64_t key, OutputPass output, const PixelRect& window, const ImageView& out,
              Diagnostics* diagnostics, OutputSet* combine);
  bool serve(OutputPass output, const PixelRect& window, const ImageView& out,
             Diagnostics* diagnostics);
  // Computes the outputs of `set` (params.output among them) in one pass and keeps them for
  // `key`; `served` are those the host already has.
  Status renderCombined(std::uint64_t key, OutputSet set, OutputSet served,
                        const EffectInputs& inputs, const EffectParams& params,
                        const FrameRequest& request, const ImageView& out,
                        Diagnostics* diagnostics);

  const double maxCombinedBytes_;
  mutable std::mutex mutex_;
  Frame frame_;
  Counts counts_;
};

}  // namespace crackfx::ofx
