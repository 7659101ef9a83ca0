// Building a Scene from its layers: each layer's contours, sites, cells and crack graph, the cell
// ids numbered across the layers.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "scene/scene.h"

namespace crackfx::scene {

// The positions of the enabled impacts, in order (Central sites gather around them).
std::vector<Vec2> impactPositions(const EffectParams& p);

// The scene of `layers`' mattes; `key` and `mattesKey` are what it is cached under. Counts the
// builds (sceneBuilds).
Status buildScene(const std::shared_ptr<const Layers>& layers, const EffectParams& p,
                  std::uint64_t key, std::uint64_t mattesKey, int threads,
                  std::shared_ptr<const Scene>& out);

}  // namespace crackfx::scene
