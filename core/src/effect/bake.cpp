#include "crackfx/bake.h"

#include <exception>
#include <memory>
#include <new>

#include "effect/fracture_phase.h"
#include "effect/plate_horizon.h"
#include "scene/scene.h"

namespace crackfx {
namespace {

constexpr double kSceneShare = 0.1;  // of the progress: the scene and fragments, before the run

Status bake(const EffectInputs& inputs, const EffectParams& params, int threads,
            const std::shared_ptr<SimulationStore>& store,
            const std::function<bool(double)>& progress, BakeResult* result) {
  if (inputs.source == nullptr || inputs.source->empty()) {
    return Status::error("Source has no image: connect the plate to the Source input");
  }
  if (Status s = validate(params); !s) return s;
  if (!store) {
    return Status::error(
        "a simulation is baked into the Cache Folder: set Cache Folder to a "
        "folder every render node sees");
  }
  if (progress && !progress(0.0)) return Status::error("the bake was stopped: nothing was written");
  std::shared_ptr<const scene::Scene> sc;
  if (Status s = scene::acquireScene(inputs, params, threads, sc); !s) return s;
  scene::Cracks cracks;
  if (Status s = scene::computeCracks(*sc, params, cracks, nullptr); !s) return s;
  const EffectParams set = ground::withPlateHorizon(*sc, inputs, params, threads, nullptr);
  std::shared_ptr<SimTimeline> timeline;
  if (Status s = fracture::simulationOf(*sc, cracks, inputs, set, threads, store, &timeline,
                                        &result->pieces);
      !s) {
    return s;
  }
  if (!timeline) {
    result->nothingFalls = true;
    return Status::success();
  }
  result->key = timeline->key();
  result->file = simCacheFileName(result->key);
  const auto runProgress = [&](double fraction) {
    return !progress || progress(kSceneShare + (1.0 - kSceneShare) * fraction);
  };
  bool written = false;
  if (Status s = bakeTimeline(*timeline, *store, runProgress, &written, threads); !s) {
    return s;
  }
  result->alreadyBaked = !written;
  result->restTime = timeline->restTime();
  return Status::success();
}

}  // namespace

Status bakeSimulation(const EffectInputs& inputs, const EffectParams& params, int threads,
                      const std::shared_ptr<SimulationStore>& store,
                      const std::function<bool(double)>& progress, BakeResult* result) {
  *result = BakeResult();
  // No exception may cross into the OFX plugin: anything thrown becomes an error message.
  try {
    return bake(inputs, params, std::max(1, threads), store, progress, result);
  } catch (const std::bad_alloc&) {
    return Status::error("out of memory while baking: lower Cell Count or the resolution");
  } catch (const std::exception& e) {
    return Status::error(std::string("internal error while baking: ") + e.what());
  }
}

}  // namespace crackfx
