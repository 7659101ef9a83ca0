// Horizon From Plate, resolved for a frame: the horizon painted in the plate replaces the
// Horizon handle, before anything is built from the camera (so every cache and simulation key
// holds the row the camera was built with).
#pragma once

#include "crackfx/effect.h"
#include "crackfx/status.h"
#include "scene/scene.h"

namespace crackfx::ground {

// `params` with camera.horizonFromPlate resolved: when it is on and the plate shows a horizon
// above the floor line (camera/horizon_find.h), camera.horizonY is that row; the flag is then
// off, so that the set-up keys like the same horizon placed by hand. Warns (when `diagnostics`
// is given) that the Horizon handle is not used when it was moved from its default. The search
// is cached per plate and mattes. Thread safe.
EffectParams withPlateHorizon(const scene::Scene& scene, const EffectInputs& inputs,
                              const EffectParams& params, int threads, Diagnostics* diagnostics);

// Drops the cached searches.
void purge();

}  // namespace crackfx::ground
