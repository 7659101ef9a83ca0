#include "effect/fracture_model.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <mutex>
#include <set>
#include <utility>

#include "common/build_cache.h"
#include "crackfx/key.h"
#include "crackfx/profile.h"

namespace crackfx::fracture {
namespace {

// What a model depends on: the cells (scene key), the textures (side colours, and the painted
// light with the plate and clean background), the camera set-up and the thickness parameters.
std::uint64_t fractureModelKey(const scene::Scene& sc, std::uint64_t texturesKey,
                               const EffectParams& p) {
  return KeyBuilder(0x66726163747572)
      .add(sc.key)
      .add(texturesKey)
      .add(p.camera)
      .add(p.fragments)
      .value();
}

Status buildFractureModel(const scene::Scene& sc, const EffectInputs& inputs, const EffectParams& p,
                          int threads, FractureModel& model) {
  if (Status s =
          buildCamera(p.camera, sc.frameWidth, sc.frameHeight, sc.objectBounds, model.camera);
      !s) {
    return s;
  }
  const Image* textures[2] = {&model.textures->texture[kFrontLayer],
                              sc.layerCount > 1 ? &model.textures->texture[kBackLayer] : nullptr};
  if (Status s = buildFragments(sc.allCells(), model.camera, p.fragments, textures, sc.scale,
                                model.fragments, threads);
      !s) {
    return s;
  }
  if (!model.textures->shadowMatte.empty()) {
    model.paintedLight =
        shadow::estimateLight(model.camera, *model.textures, *inputs.source, inputs.background);
  }
  return Status::success();
}

detail::BuildCache<const FractureModel>& fractureModels() {
  static detail::BuildCache<const FractureModel> cache("the fragments", 4);
  return cache;
}

}  // namespace

Status acquireFractureModel(const scene::Scene& sc, const EffectInputs& inputs,
                            const EffectParams& p, int threads,
                            std::shared_ptr<const FractureModel>& out) {
  std::shared_ptr<const Layers> textures;
  std::uint64_t texturesKey = 0;
  if (Status s = scene::acquireTextures(sc, inputs, threads, textures, &texturesKey); !s) return s;
  return fractureModels().get(
      fractureModelKey(sc, texturesKey, p),
      [&](std::shared_ptr<const FractureModel>& built) {
        const profile::Scope timer("camera, fragments");
        auto model = std::make_shared<FractureModel>();
        model->textures = textures;
        Status s = buildFractureModel(sc, inputs, p, threads, *model);
        built = std::move(model);
        return s;
      },
      out);
}

Status releaseSchedule(const scene::Scene& sc, const scene::Cracks& cracks, const Camera& camera,
                       const std::vector<Fragment>& fragments, const EffectParams& p,
                       ReleaseSchedule& schedule) {
  LayerCracks layerCracks[2];
  for (int l = 0; l < sc.layerCount; ++l) {
    layerCracks[l] = {&sc.layer[l].cells.graph, &cracks.timing[l]};
  }
  return computeReleaseSchedule(fragments, layerCracks, camera, p.impacts, p.release, schedule);
}

std::shared_ptr<SimTimeline> timelineOf(const FractureModel& model, const ReleaseSchedule& schedule,
                                        const EffectParams& params,
                                        std::shared_ptr<SimulationStore> store) {
  return acquireTimeline(model.fragments, schedule, params.sim, std::move(store));
}

namespace {

// The timeline of a scene from fragments built without textures: their bodies are the fracture
// model's (only the side colours, which the simulation does not see, differ), so the run is the
// one the frames then ask for (the same key, timeline and cache file). Null on a failure, which
// is left for the frame's own path to report.
std::shared_ptr<SimTimeline> timelineAhead(const scene::Scene& sc, const scene::Cracks& cracks,
                                           const EffectParams& p,
                                           const std::shared_ptr<SimulationStore>& store) {
  const profile::Scope bodiesTimer("bodies ahead");
  Camera camera;
  std::vector<Fragment> bodies;
  ReleaseSchedule schedule;
  if (!buildCamera(p.camera, sc.frameWidth, sc.frameHeight, sc.objectBounds, camera) ||
      !buildFragments(sc.allCells(), camera, p.fragments, nullptr, sc.scale, bodies) ||
      !releaseSchedule(sc, cracks, camera, bodies, p, schedule)) {
    return nullptr;
  }
  return acquireTimeline(bodies, schedule, p.sim, store);
}

// Runs the simulation of a scene up to time t.
void simulateAhead(const scene::Scene& sc, const scene::Cracks& cracks, const EffectParams& p,
                   double t, int threads, const std::shared_ptr<SimulationStore>& store,
                   const CancelCheck& cancel) {
  const profile::Scope timer("simulation ahead");
  const std::shared_ptr<SimTimeline> timeline = timelineAhead(sc, cracks, p, store);
  if (!timeline) return;
  const profile::Scope runTimer("simulation run ahead");
  std::vector<Pose> poses;
  timeline->posesAt(t, poses, nullptr, threads, cancel);
}

// What the simulation of a scene and set-up depends on.
std::uint64_t simulationAskKey(const scene::Scene& sc, const EffectParams& p) {
  return KeyBuilder(0x61686561640a)
      .add(sc.key)
      .add(p.camera)
      .add(p.fragments)
      .add(p.timing)
      .add(p.impacts)
      .add(p.release)
      .add(p.sim)
      .value();
}

// The simulations asked for since the caches were last purged, and how far each was asked to
// run ahead.
struct AskedSimulations {
  std::mutex mutex;
  std::set<std::uint64_t> keys;
  std::map<std::pair<std::uint64_t, std::uint64_t>, double> ahead;  // by (ask key, sequence)
};

AskedSimulations& askedSimulations() {
  static AskedSimulations asked;
  return asked;
}

// True the first time a scene and set-up ask (later frames find their model and timeline
// built), and again after a purge.
bool firstAskFor(const scene::Scene& sc, const EffectParams& p) {
  AskedSimulations& asked = askedSimulations();
  std::lock_guard<std::mutex> lock(asked.mutex);
  return asked.keys.insert(simulationAskKey(sc, p)).second;
}
}  // namespace

SimulationAhead::SimulationAhead(const scene::Scene& sc, const scene::Cracks& cracks,
                                 const EffectParams& p, double t, int threads,
                                 const std::shared_ptr<SimulationStore>& store,
                                 const CancelCheck& cancel) {
  if (threads > 1 && firstAskFor(sc, p)) {
    thread_ = std::thread([&sc, &cracks, &p, t, threads, store, &cancel] {
      simulateAhead(sc, cracks, p, t, threads, store, cancel);
    });
    simulates_ = store == nullptr;
  }
}

int SimulationAhead::besideThreads(int threads) const {
  return simulates_ ? std::max(1, threads - 1) : threads;
}

SimulationAhead::~SimulationAhead() {
  if (thread_.joinable()) thread_.join();
}

void purgeFractureModels() {
  fractureModels().clear();
  AskedSimulations& asked = askedSimulations();
  std::lock_guard<std::mutex> lock(asked.mutex);
  asked.keys.clear();
  asked.ahead.clear();
}

void forgetSimulationsAhead(std::uint64_t sequence) {
  AskedSimulations& asked = askedSimulations();
  std::lock_guard<std::mutex> lock(asked.mutex);
  for (auto it = asked.ahead.begin(); it != asked.ahead.end();) {
    it = sequence == 0 || it->first.second == sequence ? asked.ahead.erase(it) : std::next(it);
  }
}

void runSimulationAhead(const scene::Scene& sc, const scene::Cracks& cracks, const EffectParams& p,
                        double until, int threads, const std::shared_ptr<SimulationStore>& store,
                        std::uint64_t sequence) {
  if (threads < 2 || !std::isfinite(until)) return;
  {
    AskedSimulations& asked = askedSimulations();
    std::lock_guard<std::mutex> lock(asked.mutex);
    const auto [at, added] =
        asked.ahead.emplace(std::make_pair(simulationAskKey(sc, p), sequence), until);
    if (!added && at->second >= until) return;
    at->second = until;
  }
  if (const std::shared_ptr<SimTimeline> timeline = timelineAhead(sc, cracks, p, store)) {
    timeline->runAheadTo(until, sequence);
  }
}

}  // namespace crackfx::fracture
