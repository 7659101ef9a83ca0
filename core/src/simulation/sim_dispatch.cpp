#include "simulation/sim_dispatch.h"

#include <BulletCollision/CollisionDispatch/btConvexConvexAlgorithm.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "common/task_arenas.h"

namespace crackfx {

namespace {

// Below this many kept calls a step's narrowphase is cheaper than waking a second thread. A
// shot's frames after its first (10 steps each at 24 fps, the frame before being written on the
// other core) use the threads too: they pay there as well. The house shot at 1080p in 300
// pieces, frames 60-120, four interleaved rounds each at a load average of 7-8: the 60 warm
// frames' simulation took 2.4-3.6 s of wall time and 0.6-0.8 s of the caller's CPU time on two
// threads, against 3.0-4.9 s and 0.7-1.0 s on one; the whole shot (frames 0-120, three rounds,
// load 7-10) 63.5-67.7 s and 29.4-32.6 s user on two, 62.2-66.2 s and 29.7-31.1 s on one.
constexpr std::size_t kMinCallsForThreads = 16;

// Bullet's hull-hull algorithm, whose processCollision is kept once its manifold exists. Its
// dispatcher is always a ParallelDispatcher (only that registers it). Its one member of its own
// lies in Bullet's tail padding: it fits the dispatcher's pool as Bullet's does.
class KeepingHullAlgorithm final : public btConvexConvexAlgorithm {
 public:
  using btConvexConvexAlgorithm::btConvexConvexAlgorithm;
  ~KeepingHullAlgorithm() override { dispatcher().runKeptCall(keptCall_); }

  void processCollision(const btCollisionObjectWrapper* w0, const btCollisionObjectWrapper* w1,
                        const btDispatcherInfo& info, btManifoldResult* result) override {
    if (getManifold() && dispatcher().keep(*this, &computeNow, w0, w1, info, *result, keptCall_)) {
      return;
    }
    btConvexConvexAlgorithm::processCollision(w0, w1, info, result);
  }

 private:
  ParallelDispatcher& dispatcher() { return *static_cast<ParallelDispatcher*>(m_dispatcher); }

  static void computeNow(btCollisionAlgorithm& a, const btCollisionObjectWrapper* w0,
                         const btCollisionObjectWrapper* w1, const btDispatcherInfo& info,
                         btManifoldResult* result) {
    static_cast<KeepingHullAlgorithm&>(a).btConvexConvexAlgorithm::processCollision(w0, w1, info,
                                                                                    result);
  }

  int keptCall_ = -1;  // the dispatcher's number of this algorithm's call while it waits
};
static_assert(sizeof(KeepingHullAlgorithm) == sizeof(btConvexConvexAlgorithm),
              "the dispatcher's algorithm pool is sized for Bullet's algorithms");

}  // namespace

// Makes what Bullet's hull-hull create function makes, with its settings, as a keeping one. A
// pair given a shared manifold (none of ours is) gets Bullet's own: its manifold is not its own.
struct ParallelDispatcher::HullCreateFunc : btCollisionAlgorithmCreateFunc {
  explicit HullCreateFunc(btConvexConvexAlgorithm::CreateFunc& bullet) : bullet(bullet) {}
  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                 const btCollisionObjectWrapper* w0,
                                                 const btCollisionObjectWrapper* w1) override {
    if (ci.m_manifold) return bullet.CreateCollisionAlgorithm(ci, w0, w1);
    void* mem = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(KeepingHullAlgorithm));
    return new (mem) KeepingHullAlgorithm(nullptr, ci, w0, w1, bullet.m_pdSolver,
                                          bullet.m_numPerturbationIterations,
                                          bullet.m_minimumPointsPerturbationThreshold);
  }
  btConvexConvexAlgorithm::CreateFunc& bullet;
};

ParallelDispatcher::ParallelDispatcher(btDefaultCollisionConfiguration* config)
    : btCollisionDispatcher(config) {
  const int hull = CONVEX_HULL_SHAPE_PROXYTYPE;
  auto* bullet = dynamic_cast<btConvexConvexAlgorithm::CreateFunc*>(
      config->getCollisionAlgorithmCreateFunc(hull, hull));
  if (!bullet) return;  // not Bullet's hull-hull algorithm: its pairs run where Bullet runs them
  hullCreateFunc_ = new HullCreateFunc(*bullet);
  registerCollisionCreateFunc(hull, hull, hullCreateFunc_);
}

ParallelDispatcher::~ParallelDispatcher() {
  delete hullCreateFunc_;
}

ParallelDispatcher::Side ParallelDispatcher::sideOf(const btCollisionObjectWrapper& w) {
  return {w.getCollisionShape(), w.getCollisionObject(), w.getWorldTransform(), w.m_partId,
          w.m_index};
}

bool ParallelDispatcher::keep(btCollisionAlgorithm& algorithm, Compute compute,
                              const btCollisionObjectWrapper* w0,
                              const btCollisionObjectWrapper* w1, const btDispatcherInfo& info,
                              const btManifoldResult& result, int& keptCall) {
  if (!walking_) return false;
  keptCall = int(kept_.size());
  if (w0->m_parent || w1->m_parent) ++partCallsKept_;
  kept_.push_back({&algorithm,
                   &keptCall,
                   false,
                   compute,
                   {sideOf(*w0), sideOf(*w1)},
                   {sideOf(*result.getBody0Wrap()), sideOf(*result.getBody1Wrap())},
                   result.m_closestPointDistanceThreshold,
                   &info});
  return true;
}

// The call as Bullet made it, from the copies: the wrappers of the arguments and of the result
// (a compound's child gives the result its own wrapper on its side), the result's shape
// identifiers as the wrappers have them (the side a compound sets is its child's; the other is
// never set by Bullet, and nothing reads it).
void ParallelDispatcher::run(KeptCall& call) {
  auto wrap = [](const Side& s) {
    return btCollisionObjectWrapper(nullptr, s.shape, s.object, s.transform, s.partId, s.index);
  };
  const btCollisionObjectWrapper a0 = wrap(call.args[0]), a1 = wrap(call.args[1]);
  const btCollisionObjectWrapper r0 = wrap(call.result[0]), r1 = wrap(call.result[1]);
  btManifoldResult result(&r0, &r1);
  result.m_closestPointDistanceThreshold = call.closestPointDistanceThreshold;
  result.setShapeIdentifiersA(call.result[0].partId, call.result[0].index);
  result.setShapeIdentifiersB(call.result[1].partId, call.result[1].index);
  call.compute(*call.algorithm, &a0, &a1, *call.info, &result);
  *call.keptCall = -1;
  call.done = true;
}

void ParallelDispatcher::runKeptCall(int& keptCall) {
  if (keptCall >= 0) run(kept_[std::size_t(keptCall)]);
}

void ParallelDispatcher::dispatchAllCollisionPairs(btOverlappingPairCache* pairCache,
                                                   const btDispatcherInfo& info,
                                                   btDispatcher* dispatcher) {
  kept_.clear();
  partCallsKept_ = 0;
  walking_ = threads_ > 1;
  btCollisionDispatcher::dispatchAllCollisionPairs(pairCache, info, dispatcher);
  walking_ = false;
  runKeptCalls();
  kept_.clear();
}

// Isolated: while a thread waits for the loop it takes no other task of the arena, which could be
// a render asking for the lock of this simulation, held by the caller.
void ParallelDispatcher::runKeptCalls() {
  if (kept_.size() < kMinCallsForThreads) {
    for (KeptCall& call : kept_) {
      if (!call.done) run(call);
    }
    return;
  }
  callsOnThreads_ += kept_.size();
  partCallsOnThreads_ += partCallsKept_;
  const tbb::blocked_range<std::size_t> all(0, kept_.size());
  sharedArena(threads_).execute([&] {
    tbb::this_task_arena::isolate([&] {
      tbb::parallel_for(all, [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          if (!kept_[i].done) run(kept_[i]);
        }
      });
    });
  });
}

}  // namespace crackfx
