// The textures of one fracture frame with the cracks drawn in, and the ink's coverage textures
// of the Crack Matte, kept per thread: from the time a layer's ink settles, a later frame of the
// same scene is served the texture already drawn.
#pragma once

#include "crackfx/effect.h"
#include "crackfx/image.h"
#include "effect/fracture_model.h"
#include "scene/scene.h"

namespace crackfx::fracture {

// Layer `layer`'s texture with its cracks at time t, over the texture's rectangle; valid until
// this thread asks again for the layer.
const Image& crackedTextureAt(const scene::Scene& sc, const scene::Cracks& cracks,
                              const EffectParams& p, const FractureModel& model, int layer,
                              double t, int threads);

// Layer `layer`'s ink coverage texture at time t (scene::crackCoverageTexture), kept the same way;
// valid until this thread asks again for the layer's coverage.
const Image& crackCoverageAt(const scene::Scene& sc, const scene::Cracks& cracks,
                             const EffectParams& p, const FractureModel& model, int layer, double t,
                             int threads);

}  // namespace crackfx::fracture
