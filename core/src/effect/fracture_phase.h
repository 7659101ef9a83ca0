// The fracture phase of a Final frame: once the first fragment is released, the posed fragments
// of the cached simulation are rendered in 3D over the background, the painted shadow fading out
// and the computed shadows fading in. Before that, the frame is the 2D crack frame (the caller
// draws it), whose Fragment ID and Depth outputs come from here too (the intact object).
#pragma once

#include <limits>
#include <memory>

#include "crackfx/effect.h"
#include "scene/scene.h"

namespace crackfx::fracture {

struct FrameTime {
  double t = 0;                                                   // seconds of effect time
  double frameDuration = 1.0 / 24;                                // seconds per frame
  std::shared_ptr<SimulationStore> simulationStore;               // FrameRequest::simulationStore
  double sequenceEnd = std::numeric_limits<double>::quiet_NaN();  // FrameRequest::sequenceEnd
  std::uint64_t sequence = 0;                                     // FrameRequest::sequence
  CancelCheck cancelled;                                          // FrameRequest::cancelled
};

// Renders `window` of every output wanted in `outputs` (views with data) at time.t and sets
// `*rendered`; leaves the outputs alone and `*rendered` false while no fragment has been
// released yet. Thread safe.
Status renderFinal(const scene::Scene& scene, const scene::Cracks& cracks,
                   const EffectInputs& inputs, const EffectParams& params, const FrameTime& time,
                   const PixelRect& window, int threads, const FrameOutputs& outputs,
                   Diagnostics* diagnostics, bool* rendered);

// The FragmentId and Depth outputs of the intact object (every fragment at rest), as the
// fracture phase gives them at the first release; other views of `outputs` are left alone.
Status renderRestGeometry(const scene::Scene& scene, const EffectInputs& inputs,
                          const EffectParams& params, const PixelRect& window, int threads,
                          const FrameOutputs& outputs);

// The simulation of this scene's fragments (the timeline a Final frame is posed from), and how
// many fragments there are; `timeline` null when no fragment is ever released. Thread safe.
Status simulationOf(const scene::Scene& scene, const scene::Cracks& cracks,
                    const EffectInputs& inputs, const EffectParams& params, int threads,
                    const std::shared_ptr<SimulationStore>& store,
                    std::shared_ptr<SimTimeline>* timeline, int* pieces);

// Drops the cached fragment sets (the simulation cache has its own purge).
void purge();

}  // namespace crackfx::fracture
