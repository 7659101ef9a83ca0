// Private to the simulation: Bullet's narrowphase of one step on several threads, to the bits of
// one. Bullet's dispatcher walks the overlapping pairs in order; a pair's algorithm creates its
// contact manifold in its first processCollision (appended to the dispatcher's manifold array:
// the order the solver meets the contacts in), and a compound pair creates and frees child
// algorithms and their manifolds as its parts' boxes meet and part. All of that still happens
// in Bullet's own walk, on the calling thread. What is kept for afterwards is only the
// processCollision of a hull-hull algorithm (at the top or a compound's child) or a ground
// algorithm that owns its manifold already: such a call reads the two bodies, which nothing
// moves during the walk, and writes only that manifold and the algorithm's own scratch, which
// nothing else in the walk reads. The kept calls then run on the given threads, so the manifold
// array, every allocation and every contact are what the sequential walk gives, whatever the
// thread count.
#pragma once

#include <btBulletCollisionCommon.h>

#include <cstdint>
#include <vector>

namespace crackfx {

class ParallelDispatcher : public btCollisionDispatcher {
 public:
  // What a kept call runs: the algorithm's own processCollision, not the one that keeps it.
  using Compute = void (*)(btCollisionAlgorithm& algorithm, const btCollisionObjectWrapper* w0,
                           const btCollisionObjectWrapper* w1, const btDispatcherInfo& info,
                           btManifoldResult* result);

  // Makes `config`'s hull-hull pairs (top-level and compound children) keepable.
  explicit ParallelDispatcher(btDefaultCollisionConfiguration* config);
  ~ParallelDispatcher() override;
  // Threads for the steps that follow (1: every call runs where Bullet makes it); never changes
  // a result.
  void setThreads(int threads) { threads_ = threads; }
  void dispatchAllCollisionPairs(btOverlappingPairCache* pairCache, const btDispatcherInfo& info,
                                 btDispatcher* dispatcher) override;

  // For the keepable algorithms, whose manifold exists: keeps this call for after the walk and
  // returns true, or returns false (not walking, or one thread) and the caller runs it now.
  // `keptCall` is the algorithm's own: the call's number while it waits, else -1.
  bool keep(btCollisionAlgorithm& algorithm, Compute compute, const btCollisionObjectWrapper* w0,
            const btCollisionObjectWrapper* w1, const btDispatcherInfo& info,
            const btManifoldResult& result, int& keptCall);
  // Runs the algorithm's kept call, if it has one, now: before the algorithm is destroyed.
  void runKeptCall(int& keptCall);

  // Calls kept and run on the threads so far, over every step, and those of them that were a
  // compound's parts (for tests: the split happened).
  std::uint64_t callsOnThreads() const { return callsOnThreads_; }
  std::uint64_t partCallsOnThreads() const { return partCallsOnThreads_; }

 private:
  struct Side {  // a btCollisionObjectWrapper's fields, its world transform copied
    const btCollisionShape* shape;
    const btCollisionObject* object;
    btTransform transform;
    int partId, index;
  };
  struct KeptCall {
    btCollisionAlgorithm* algorithm;
    int* keptCall;  // the algorithm's number of this call; -1 once run
    bool done;      // run already (before its algorithm was freed: never read keptCall then)
    Compute compute;
    Side args[2], result[2];
    btScalar closestPointDistanceThreshold;
    const btDispatcherInfo* info;
  };
  struct HullCreateFunc;

  static Side sideOf(const btCollisionObjectWrapper& w);
  static void run(KeptCall& call);
  void runKeptCalls();

  int threads_ = 1;
  bool walking_ = false;
  std::vector<KeptCall> kept_;  // this step's, in the walk's order
  std::uint64_t callsOnThreads_ = 0, partCallsOnThreads_ = 0;
  std::uint64_t partCallsKept_ = 0;  // this step's
  HullCreateFunc* hullCreateFunc_ = nullptr;
};

}  // namespace crackfx
