// Baking a shot's simulation: the whole fall of the pieces run once, to rest, and written to the
// Cache Folder, so that every later render of the shot (on any farm node) reads it instead of
// simulating.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "crackfx/effect.h"
#include "crackfx/status.h"

namespace crackfx {

struct BakeResult {
  bool nothingFalls = false;  // no piece is ever released: there is no simulation to bake
  bool alreadyBaked = false;  // the cache file was there and valid: nothing was written
  std::uint64_t key = 0;      // the simulation's key, which names its cache file
  std::string file;           // the cache file's name in the store: simCacheFileName(key)
  int pieces = 0;             // fragments in the shot
  double restTime = 0;        // seconds of effect time after which nothing moves
};

// Builds the shot's scene and fragments from `inputs` and `params` (as a render would), then
// bakes its simulation into `store` (bakeTimeline), which must be given. `progress`
// (may be empty) hears the fraction done and stops the bake by returning false. Thread safe.
Status bakeSimulation(const EffectInputs& inputs, const EffectParams& params, int threads,
                      const std::shared_ptr<SimulationStore>& store,
                      const std::function<bool(double)>& progress, BakeResult* result);

}  // namespace crackfx
