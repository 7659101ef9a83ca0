// Private to the simulation: contacts between bodies (convex hulls or compounds of them) and the
// ground plane y = 0, rebuilt every step from the body's hull vertices. Bullet's generic
// convex-plane test adds one contact per step and merges nearby ones, so a thin slab landing on a
// corner rocks into the ground before its other corners touch; this one gives each hull the (up to)
// four vertices it stands on, and finds them one step of travel early (a contact at positive
// distance is speculative in Bullet's solver: it only stops the approach that would close it within
// the step).
#pragma once

#include <btBulletCollisionCommon.h>

#include <memory>
#include <vector>

#include "simulation/sim_dispatch.h"

namespace crackfx {

struct GroundContactParams {
  const std::vector<std::vector<btVector3>>* hullPoints = nullptr;  // by collision user index
  btScalar lookAhead = 0;  // sim units: vertices nearer the ground than this are candidates
  btScalar level = 0;      // sim units: vertices this close to the deepest count as level with it
};

// Registers the hull-ground algorithm on `dispatcher` for both pair orders. The object must
// outlive the dispatcher's use of it. Once an algorithm has its manifold, its processCollision
// writes only that manifold and its own scratch: the dispatcher may keep the call for its threads.
class GroundContacts {
 public:
  explicit GroundContacts(const GroundContactParams& settings);
  ~GroundContacts();
  void registerOn(ParallelDispatcher& dispatcher);

 private:
  struct CreateFunc;
  std::vector<std::unique_ptr<CreateFunc>> funcs_;
};

}  // namespace crackfx
