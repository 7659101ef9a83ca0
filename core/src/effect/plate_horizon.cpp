#include "effect/plate_horizon.h"

#include <cmath>
#include <string>
#include <vector>

#include "camera/horizon_find.h"
#include "common/build_cache.h"
#include "common/number_text.h"
#include "crackfx/key.h"
#include "crackfx/profile.h"

namespace crackfx::ground {
namespace {

using Candidates = std::vector<double>;  // canonical rows, lowest first

detail::BuildCache<const Candidates>& searches() {
  static detail::BuildCache<const Candidates> cache("the horizon search", 8);
  return cache;
}

// What the search depends on: the mattes with their outline band and painted shadow (the
// scene's mattes key, which holds the scale), and the plate.
std::uint64_t searchKey(const scene::Scene& sc, const EffectInputs& in, int threads) {
  const std::uint64_t plate = in.hashes != nullptr ? in.hashes->image[InputHashes::kSource]
                                                   : scene::hashInput(in.source, threads);
  return KeyBuilder(0x686f72697a6f6eull).add(sc.mattesKey).add(plate).value();
}

Candidates search(const scene::Scene& sc, const EffectInputs& in, int threads) {
  std::shared_ptr<const Candidates> found;
  const Status s = searches().get(
      searchKey(sc, in, threads),
      [&](std::shared_ptr<const Candidates>& built) {
        const profile::Scope timer("horizon from plate");
        detail::HorizonSearch q;
        q.plate = in.source;
        for (int l = 0; l < sc.layerCount; ++l) q.masks.push_back(&sc.layers->matte[l]);
        if (!sc.layers->shadowMatte.empty()) q.masks.push_back(&sc.layers->shadowMatte);
        q.scale = sc.scale;
        q.frameHeight = sc.layers->frameHeight;
        q.threads = threads;
        built = std::make_shared<const Candidates>(detail::paintedHorizonCandidates(q));
        return Status::success();
      },
      found);
  return s && found ? *found : Candidates{};
}

std::string percentUp(double row, double frameHeight) {
  return numberText(std::round(1000.0 * row / frameHeight) / 10.0) + "% up";
}

}  // namespace

EffectParams withPlateHorizon(const scene::Scene& sc, const EffectInputs& inputs,
                              const EffectParams& params, int threads, Diagnostics* diagnostics) {
  EffectParams out = params;
  if (!params.camera.horizonFromPlate) return out;
  out.camera.horizonFromPlate = false;
  const CameraParams& c = params.camera;
  const double floorRow = c.floorFromMattes ? sc.objectBounds.min.y : c.floorY;
  const std::optional<double> found = detail::horizonAbove(search(sc, inputs, threads), floorRow);
  if (!found) return out;
  out.camera.horizonY = *found;
  const double handleDefault = defaultEffectParams(sc.frameWidth, sc.frameHeight).camera.horizonY;
  if (diagnostics != nullptr && std::fabs(c.horizonY - handleDefault) > 0.5) {
    diagnostics->warn("Horizon From Plate found the horizon painted at " +
                      percentUp(*found, sc.frameHeight) + " and uses it, not the Horizon handle (" +
                      percentUp(c.horizonY, sc.frameHeight) +
                      "): untick Horizon From Plate to place the horizon by hand");
  }
  return out;
}

void purge() {
  searches().clear();
}

}  // namespace crackfx::ground
