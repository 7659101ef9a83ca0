// The keys of the crack model's caches: what the mattes, the scene and the textured layers are
// each built from (image contents hashed by hashInput, or taken as the caller hashed them).
#pragma once

#include <cstdint>

#include "scene/scene.h"

namespace crackfx::scene {

// The parameters the mattes layer set is built with: the outline band's, and the pinholes filled
// (Minimum Island Area and Matte Threshold, which the outline drops such holes by).
struct MatteParams {
  InkOutlineParams outline;
  double pinholeArea = 0.0;  // canonical pixels^2
  float pinholeThreshold = 0.5f;
};
MatteParams matteParamsOf(const EffectParams& p);

// What the mattes layer set depends on: the matte clips, the plate's size, the scale, the
// pinholes' parameters, and the outline band's parameters and the plate when it is on.
std::uint64_t mattesKeyOf(const EffectInputs& in, const MatteParams& mattes, int threads);

// What the cells depend on: the mattes, the contour and site parameters, and (for Central sites)
// the impact positions.
std::uint64_t sceneKeyOf(std::uint64_t mattesKey, const EffectParams& p);

// What the layers with textures are built from: the mattes (the scene's), the plate, BackTexture
// and Background.
std::uint64_t texturesKeyOf(const Scene& scene, const EffectInputs& inputs, int threads);

}  // namespace crackfx::scene
