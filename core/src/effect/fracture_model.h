// The fracture phase's model of a scene: the camera, the textured layers, the fragments and the
// painted shadow's light, built once per scene and set-up and shared by every frame; the release
// schedule and simulation timeline posed from it.
#pragma once

#include <memory>
#include <thread>
#include <vector>

#include "crackfx/effect.h"
#include "crackfx/fragments.h"
#include "crackfx/simulation.h"
#include "layers/painted_shadow.h"
#include "scene/scene.h"

namespace crackfx::fracture {

// The camera, textures and fragments of one scene and set-up, and the light of its painted
// shadow: built once, shared by every frame.
struct FractureModel {
  Camera camera;
  std::shared_ptr<const Layers> textures;
  std::vector<Fragment> fragments;
  shadow::PaintedLight paintedLight;  // estimated when there is a ShadowMatte
};

// The model for this scene and set-up, from the cache or built (once). Thread safe.
Status acquireFractureModel(const scene::Scene& sc, const EffectInputs& inputs,
                            const EffectParams& p, int threads,
                            std::shared_ptr<const FractureModel>& out);

// When each fragment lets go, from the crack timing of its layer.
Status releaseSchedule(const scene::Scene& sc, const scene::Cracks& cracks, const Camera& camera,
                       const std::vector<Fragment>& fragments, const EffectParams& p,
                       ReleaseSchedule& schedule);

// The simulation of the model's fragments under `schedule` (cached, or read from `store`).
std::shared_ptr<SimTimeline> timelineOf(const FractureModel& model, const ReleaseSchedule& schedule,
                                        const EffectParams& params,
                                        std::shared_ptr<SimulationStore> store);

// On the cold first fracture frame of a scene the simulation, one core's work and most of the
// frame, runs on a thread of its own while the caller builds the textures, the fracture model and
// the frame's cracked textures (which the simulation does not depend on) on the other threads;
// the frame waits for both. Nothing else changes: the run and every pose are the same, whoever
// runs them. Joined when it goes out of scope. The house shot's cold frame 72 at 1080p (300
// pieces, CRACKFX_PROFILE=1, 2 cores under chrt -f): the simulation starts 230 ms into the
// process and runs 1.45-1.6 s; beside it this thread needs about 70 ms on one core.
class SimulationAhead {
 public:
  // `cancel` (the frame's FrameRequest::cancelled) stops the run between steps.
  SimulationAhead(const scene::Scene& sc, const scene::Cracks& cracks, const EffectParams& p,
                  double t, int threads, const std::shared_ptr<SimulationStore>& store,
                  const CancelCheck& cancel);
  ~SimulationAhead();
  SimulationAhead(const SimulationAhead&) = delete;
  SimulationAhead& operator=(const SimulationAhead&) = delete;

  // The threads the caller's own work should use while the simulation runs: one fewer than
  // `threads`, so that the simulation keeps its core (on 2 cores the textures, 72 ms on both,
  // shared them with it; on one beside it they take 35 ms of the 1.5 s it runs). With a store
  // the thread may only read a baked run, in milliseconds: then all of them.
  int besideThreads(int threads) const;

 private:
  std::thread thread_;
  bool simulates_ = false;  // started, and without a store: it runs the simulation itself
};

// In a sequence that goes on into the fracture phase, the frames before the first release (2D,
// quick) leave a core idle: the simulation runs ahead on it up to `until`, the time of the
// sequence's last poses (SimTimeline::runAheadTo), so that the first falling frames do not wait
// for it. Started once for a scene, set-up, `until` and `sequence` (FrameRequest::sequence);
// only when `threads` > 1. Changes no bit.
void runSimulationAhead(const scene::Scene& sc, const scene::Cracks& cracks, const EffectParams& p,
                        double until, int threads, const std::shared_ptr<SimulationStore>& store,
                        std::uint64_t sequence);

// Forgets which simulations `sequence` asked to run ahead (0: every sequence), so that its next
// sequence asks again.
void forgetSimulationsAhead(std::uint64_t sequence);

// Drops the cached models.
void purgeFractureModels();

}  // namespace crackfx::fracture
