// Private to the simulation: Bullet's narrowphase of one step on several threads, to the bits of
// one. Bullet's dispatcher walks the overlapping pairs in order, and for a pair it may create the
// pair's algorithm, which creates its contact manifold in its first processCollision (appended to
// the dispatcher's manifold array: the order the solver meets the contacts in); a compound pair
// also creates and frees child algorithms and their manifolds as its parts' boxes meet and part.
// This dispatcher walks the pairs in the same order and does all of that on the calling thread,
// through Bullet's own near callback; it leaves for afterwards only the pairs whose algorithm is
// a hull-hull or a ground algorithm that has its manifold already, which then touch nothing but
// that manifold and their own scratch. Those run on the given threads, so the manifold array, the
// allocations and every contact are what the sequential walk gives, whatever the thread count.
#pragma once

#include <btBulletCollisionCommon.h>

#include <cstdint>
#include <vector>

namespace crackfx {

class ParallelDispatcher : public btCollisionDispatcher {
 public:
  explicit ParallelDispatcher(btCollisionConfiguration* config);
  // Threads for the steps that follow (1: the calling thread only); never changes a result.
  void setThreads(int threads) { threads_ = threads; }
  void dispatchAllCollisionPairs(btOverlappingPairCache* pairCache, const btDispatcherInfo& info,
                                 btDispatcher* dispatcher) override;
  // Pairs left for the threads so far, over every step (for tests: the split happened).
  std::uint64_t pairsOnThreads() const { return pairsOnThreads_; }

 private:
  bool walksAsBullet(btOverlappingPairCache* pairCache, const btDispatcherInfo& info) const;
  bool runsAlone(const btBroadphasePair& pair);
  void processOnThreads(const btDispatcherInfo& info);

  int threads_ = 1;
  std::uint64_t pairsOnThreads_ = 0;
  std::vector<btBroadphasePair*> alone_;  // this step's pairs left for the threads, in pair order
};

}  // namespace crackfx
