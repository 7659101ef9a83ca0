// Frames that repeat the one before. Once the pieces have come to rest, the shadows have faded
// in and the ink has settled, every later fracture frame renders the same bits: the house shot
// at 1080p repeats frame 87 to its end (34 of its 121 frames). A thread keeps the outputs of a
// frame whose key repeated the key of the frame it rendered before, and serves a copy of them to
// a frame with that key instead of rendering it. The key holds everything the outputs depend on
// (the model by identity), so a served frame is the frame its render would give, bit for bit.
#pragma once

#include <cstdint>
#include <memory>

#include "crackfx/effect.h"
#include "effect/fracture_model.h"

namespace crackfx::fracture {

// What a fracture frame's outputs depend on besides the model: the scene, the parameters, each
// layer's ink time (its time, or the time its ink settles), the poses, the frame's render
// parameters and shadow fade, the side texture the sides take (an input outside the scene), the
// window, the render scale and the outputs asked for.
struct StillFrameInputs {
  const scene::Scene* scene = nullptr;
  const EffectParams* params = nullptr;
  double inkTime[kLayerCount] = {0, 0};
  const FramePoses* poses = nullptr;
  const RenderParams* render = nullptr;
  float fade = 1.0f;
  std::uint64_t sideTexture[kLayerCount] = {0, 0};  // its content hash per layer; 0: none taken
  PixelRect window;
  const FrameOutputs* outputs = nullptr;
};

std::uint64_t stillFrameKey(const StillFrameInputs& in);

// Copies this thread's kept outputs into `outputs` if they were kept under `key` for `model`
// over `window` with the same outputs asked for; false otherwise.
bool serveStillFrame(std::uint64_t key, const std::shared_ptr<const FractureModel>& model,
                     const PixelRect& window, const FrameOutputs& outputs, int threads);

// After a render of `outputs` under `key`: keeps a copy of them when `key` is the key of the
// frame this thread rendered before (the frame repeats, so the next may too) and the window is
// at most 2K (2048x1080: a UHD frame's copy would add its size to the frame's peak memory).
void rememberRenderedFrame(std::uint64_t key, const std::shared_ptr<const FractureModel>& model,
                           const PixelRect& window, const FrameOutputs& outputs, int threads);

// How many frames this process has served from kept outputs (for tests).
std::uint64_t stillFramesServed();

}  // namespace crackfx::fracture
