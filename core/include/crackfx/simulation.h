// Stage 7 (paper §6): the fragments as rigid bodies (Bullet) falling onto the ground plane.
// Fixed 1/240 s steps, one thread, bodies created in fragment-id order, one continuous run from
// the first release: the pose at any time comes from that run's cached transforms, so a frame
// rendered alone equals the same frame rendered in a sequence, bit for bit.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "crackfx/fragments.h"
#include "crackfx/status.h"

namespace crackfx {

enum class CollisionShape { ConvexHull, Box };
enum class ReleaseMode { WholeObject, PerFragment };

struct ReleaseParams {
  ReleaseMode mode = ReleaseMode::WholeObject;
  double delay = 0.05;   // seconds after the cracks have crossed the object (or the fragment)
  double burst = 0.4;    // metres per second, outward from the impact points
  double spin = 2.0;     // radians per second, random axis
  std::uint64_t seed = 1;
};
ReleaseParams defaultReleaseParams();
Status validate(const ReleaseParams& params);

struct SimParams {
  double gravity = 9.81;       // metres per second^2
  double restitution = 0.25;
  double friction = 0.6;
  double density = 1500.0;     // kilograms per cubic metre
  double linearDamping = 0.05;
  double angularDamping = 0.1;
  CollisionShape shape = CollisionShape::ConvexHull;
  double restSpeed = 0.02;      // metres per second: below this (and restSpin) a piece may rest
  double restSpin = 0.3;        // radians per second
  double restDuration = 0.25;   // seconds below both thresholds before a piece is frozen
};
SimParams defaultSimParams();
Status validate(const SimParams& params);

constexpr double kSimStep = 1.0 / 240.0;  // seconds

// Release time of each fragment (seconds), indexed by fragment id.
struct ReleaseSchedule {
  std::vector<double> time;
  std::vector<Vec3> linearVelocity;   // metres per second at release
  std::vector<Vec3> angularVelocity;  // radians per second at release
};

// Poses at any time from one continuous run. Thread safe: concurrent renders share one timeline
// and the run is advanced under a lock.
class SimTimeline {
 public:
  virtual ~SimTimeline() = default;
  // Poses of every fragment at time t (seconds; fractional steps interpolate deterministically).
  virtual Status posesAt(double t, std::vector<Pose>& poses) = 0;
  virtual std::uint64_t key() const = 0;
};

struct SimCacheOptions {
  std::string directory;  // empty: memory only
};

// The timeline for these fragments, schedule and parameters: from the process-wide cache, else
// from the cache file in options.directory, else a new run.
std::shared_ptr<SimTimeline> acquireTimeline(const std::vector<Fragment>& fragments,
                                             const ReleaseSchedule& schedule,
                                             const SimParams& params,
                                             const SimCacheOptions& options);

}  // namespace crackfx
