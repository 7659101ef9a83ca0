// The fracture phase of a Final frame: once the first fragment is released, the posed fragments
// of the cached simulation are rendered in 3D over the clean background. Before that, the frame
// is the 2D crack frame (the caller draws it).
#pragma once

#include "crackfx/effect.h"
#include "scene.h"

namespace crackfx::fracture {

// Renders `window` of the fracture frame at time t into `out` and sets `*rendered`; leaves
// `out` alone and `*rendered` false while no fragment has been released yet. Thread safe.
Status renderFinal(const scene::Scene& scene, const scene::Cracks& cracks,
                   const EffectInputs& inputs, const EffectParams& params, double t,
                   const PixelRect& window, int threads, const ImageView& out,
                   Diagnostics* diagnostics, bool* rendered);

// Drops the cached fragment sets (the simulation cache has its own purge).
void purge();

}  // namespace crackfx::fracture
