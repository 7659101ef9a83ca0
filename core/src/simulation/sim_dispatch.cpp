#include "simulation/sim_dispatch.h"

#include <BulletCollision/CollisionDispatch/btConvexConvexAlgorithm.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "common/task_arenas.h"
#include "simulation/sim_ground.h"

namespace crackfx {

namespace {

// Below this many pairs a step's narrowphase is cheaper than waking a second thread.
constexpr int kMinPairsForThreads = 32;

const btCollisionObject* objectOf(const btBroadphaseProxy* proxy) {
  return static_cast<const btCollisionObject*>(proxy->m_clientObject);
}

}  // namespace

ParallelDispatcher::ParallelDispatcher(btCollisionConfiguration* config)
    : btCollisionDispatcher(config) {}

// The split is exact only where the pairs are walked as Bullet's own dispatcher walks them: the
// hashed pair cache in array order (not sorted), discrete collision, Bullet's near callback.
bool ParallelDispatcher::walksAsBullet(btOverlappingPairCache* pairCache,
                                       const btDispatcherInfo& info) const {
  return dynamic_cast<btHashedOverlappingPairCache*>(pairCache) != nullptr &&
         !info.m_deterministicOverlappingPairs &&
         info.m_dispatchFunc == btDispatcherInfo::DISPATCH_DISCRETE &&
         getNearCallback() == &btCollisionDispatcher::defaultNearCallback;
}

// A hull-hull algorithm (Bullet's) or a ground one (ours) that owns its manifold already: its
// processCollision reads the two bodies and writes only that manifold and its own scratch.
bool ParallelDispatcher::runsAlone(const btBroadphasePair& pair) {
  btCollisionAlgorithm* algorithm = pair.m_algorithm;
  if (!algorithm) return false;
  if (auto* hulls = dynamic_cast<btConvexConvexAlgorithm*>(algorithm)) {
    if (!hulls->getManifold()) return false;
  } else if (!isGroundAlgorithmWithManifold(*algorithm)) {
    return false;
  }
  return needsCollision(objectOf(pair.m_pProxy0), objectOf(pair.m_pProxy1));
}

void ParallelDispatcher::dispatchAllCollisionPairs(btOverlappingPairCache* pairCache,
                                                   const btDispatcherInfo& info,
                                                   btDispatcher* dispatcher) {
  if (threads_ <= 1 || !walksAsBullet(pairCache, info) ||
      pairCache->getNumOverlappingPairs() < kMinPairsForThreads) {
    btCollisionDispatcher::dispatchAllCollisionPairs(pairCache, info, dispatcher);
    return;
  }
  btBroadphasePair* pairs = pairCache->getOverlappingPairArrayPtr();
  const int count = pairCache->getNumOverlappingPairs();
  alone_.clear();
  for (int i = 0; i < count; ++i) {
    if (runsAlone(pairs[i])) {
      alone_.push_back(&pairs[i]);
    } else {
      defaultNearCallback(pairs[i], *this, info);
    }
  }
  pairsOnThreads_ += alone_.size();
  processOnThreads(info);
}

// Isolated: while a thread waits for the loop it takes no other task of the arena, which could be
// a render asking for this simulation's lock, held by the caller.
void ParallelDispatcher::processOnThreads(const btDispatcherInfo& info) {
  const tbb::blocked_range<std::size_t> all(0, alone_.size());
  sharedArena(threads_).execute([&] {
    tbb::this_task_arena::isolate([&] {
      tbb::parallel_for(all, [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          defaultNearCallback(*alone_[i], *this, info);
        }
      });
    });
  });
}

}  // namespace crackfx
