// Stage 7 (paper §6): the fragments as rigid bodies (Bullet) falling onto the ground plane.
// Fixed 1/240 s steps, bodies created in fragment order (collision detection on several threads,
// to the bits of one), one continuous run from
// the first release: the pose at any time comes from that run's recorded transforms, so a frame
// rendered alone equals the same frame rendered in a sequence, bit for bit. The run is never
// restarted from saved body states (Bullet's contact caches are not body state).
//
// World scale: the run happens in a space where the object is 1 unit tall, with gravity scaled
// to match, which is exact for Newtonian motion and keeps Bullet's tolerances right for a 0.3 m
// cup and a 6 m house alike. Speeds given "per object height" below use the height of the
// fragments' rest bounds.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "crackfx/camera.h"
#include "crackfx/cells.h"
#include "crackfx/crack_timing.h"
#include "crackfx/fragments.h"
#include "crackfx/key.h"
#include "crackfx/status.h"

namespace crackfx {

enum class CollisionShape { ConvexHull, Box };
enum class ReleaseMode { WholeObject, PerFragment };

// Speeds scale with the object so a default looks alike at any size: a unit of burst is
// sqrt(9.81 m/s^2 x object height) (a cup: 1.7 m/s, a house: 7.7 m/s, the speed gained falling
// half the height); a unit of spin is sqrt(9.81 m/s^2 / object height) rad/s.
struct ReleaseParams {
  ReleaseMode mode = ReleaseMode::WholeObject;
  double delay = 0.05;  // seconds after the cracks have crossed the object (or the fragment), >= 0
  double burst = 0.3;   // outward speed from the impact points, in burst units, in [0, 10]
  double spin = 1.0;    // spin about a random axis, in spin units, in [0, 20]
  std::uint64_t seed = 1;
};
ReleaseParams defaultReleaseParams();
Status validate(const ReleaseParams& params);
inline void hashFields(KeyBuilder& key, const ReleaseParams& p) {
  key.add(p.mode).add(p.delay).add(p.burst).add(p.spin).add(p.seed);
}

struct SimParams {
  double gravity = 9.81;        // metres per second^2, in [0, 100]
  double restitution = 0.25;    // bounce, in [0, 1] (fragment-ground and fragment-fragment alike)
  double friction = 0.6;        // Coulomb coefficient, in [0, 5]
  double density = 1500.0;      // kilograms per cubic metre, > 0
  double linearDamping = 0.05;  // fraction of speed lost per second, in [0, 1)
  double angularDamping = 0.1;  // fraction of spin lost per second, in [0, 1)
  CollisionShape shape = CollisionShape::ConvexHull;  // Box: an oriented box fit (the paper's)
  double restSpeed = 0.02;     // object heights per second: below this (and restSpin) a piece rests
  double restSpin = 0.3;       // radians per second
  double restDuration = 0.25;  // seconds below both thresholds before a piece is frozen
  double maxDuration = 30.0;   // seconds after the first release by which every piece is frozen
};
SimParams defaultSimParams();
Status validate(const SimParams& params);
inline void hashFields(KeyBuilder& key, const SimParams& p) {
  key.add(p.gravity).add(p.restitution).add(p.friction).add(p.density).add(p.linearDamping);
  key.add(p.angularDamping).add(p.shape).add(p.restSpeed).add(p.restSpin).add(p.restDuration);
  key.add(p.maxDuration);
}

constexpr double kSimStep = 1.0 / 240.0;  // seconds

// At most this many fragments are simulated (a clear error above it). On one core of this
// project's 2-core build machine (2.6 GHz, heavily loaded) a 6 m house falling to rest (about
// 3.6 s of effect time) costs 0.96 s of CPU time in 300 pieces and 17.8 s in 2000
// (BM_HouseColdToRestByPieces); 300 pieces to t = 5 s cost 0.96 s (BM_HouseColdTo5s). The demo
// house's bake at 1080p: 2002 pieces 20 s, 5002 pieces 82 to 90 s (kMaxFragments).
constexpr int kMaxSimulatedFragments = kMaxFragments;

// Release of each fragment, one entry per fragment, in the order of the fragments vector.
struct ReleaseSchedule {
  std::vector<double> time;           // seconds of effect time; kNever: stays in place
  std::vector<Vec3> linearVelocity;   // metres per second at release
  std::vector<Vec3> angularVelocity;  // radians per second at release
};

// One layer's cracks, for the release schedule. `graph` null: the layer has no cracks.
struct LayerCracks {
  const CrackGraph* graph = nullptr;
  const CrackTiming* timing = nullptr;
};

// WholeObject: every fragment once the cracks of both layers have run their course (the latest
// edge completion) + delay. PerFragment: each fragment once every crack edge on its boundary has
// completed + delay. A fragment whose cracks are never reached stays in place. Burst: outward
// from the nearest impact (back-projected onto the fragment's plane), mostly horizontal and a
// little up, random factor and spin axis keyed by (seed, kStreamBurst/kStreamSpin, fragment id).
Status computeReleaseSchedule(const std::vector<Fragment>& fragments, const LayerCracks cracks[2],
                              const Camera& camera, const std::vector<ImpactPoint>& impacts,
                              const ReleaseParams& params, ReleaseSchedule& out);

// Poses at any time from one continuous run. Thread safe: concurrent renders share one timeline
// and the run is advanced under a lock.
class SimTimeline {
 public:
  virtual ~SimTimeline() = default;
  // Poses of every fragment at time t (seconds of effect time), in fragment order. Before the
  // first release: the rest poses, without simulating. Fractional steps interpolate
  // deterministically (lerp of positions, normalised lerp of rotations). Fails only on bad input
  // (the message says which); `diagnostics` (may be null) gets a warning when the run had to be
  // cut off at maxDuration. A call that has to simulate uses at most `threads` threads for it;
  // the poses are the same bits for any count.
  // `cancel` is asked between steps of a run (every 4 steps, a sixtieth of a simulated
  // second): true stops it with cancelledStatus(), the steps made kept.
  virtual Status posesAt(double t, std::vector<Pose>& poses, Diagnostics* diagnostics, int threads,
                         const CancelCheck& cancel) = 0;
  Status posesAt(double t, std::vector<Pose>& poses, Diagnostics* diagnostics, int threads) {
    return posesAt(t, poses, diagnostics, threads, CancelCheck());
  }
  Status posesAt(double t, std::vector<Pose>& poses, Diagnostics* diagnostics) {
    return posesAt(t, poses, diagnostics, 1);
  }
  Status posesAt(double t, std::vector<Pose>& poses) { return posesAt(t, poses, nullptr, 1); }
  // 64-bit hash of everything the run depends on; names the stored run.
  virtual std::uint64_t key() const = 0;
  // Seconds of effect time after which nothing moves (every piece frozen); +infinity while the
  // run has not reached that point yet, -infinity when nothing is ever released.
  virtual double restTime() const = 0;
  // Simulates up to time t (or until every piece rests) on a thread of the timeline's own, a
  // step at a time and on one core, so that the frames of a sequence rendering meanwhile find
  // their poses made; a posesAt call that comes in goes first. Returns at once. Changes no bit
  // of any pose. Does nothing when the run has gone that far or cannot start.
  // `sequence`: the caller's id of the sequence asking (FrameRequest::sequence), for
  // stopRunsAhead(sequence); the run goes on while any sequence that asked has not stopped it.
  virtual void runAheadTo(double t, std::uint64_t sequence) {
    (void)t;
    (void)sequence;
  }
  void runAheadTo(double t) { runAheadTo(t, 0); }
  // Seconds of effect time up to which the poses are known without simulating: the end of the
  // run so far (+infinity once it rests; -infinity before it starts).
  virtual double knownUntil() const = 0;
};

// Where whole runs are kept between processes and render nodes (a farm's shared Cache Folder):
// core encodes a run's bytes, checks them when they come back (anything that does not match
// exactly is ignored and written again) and decides when to save; the store only keeps bytes
// under a name, "crackfx-sim-<key>.bin". The caller provides it (the plug-in keeps files in
// the Cache Folder, written atomically); core does no file I/O. Called from several threads at
// once: implementations must be thread safe.
class SimulationStore {
 public:
  virtual ~SimulationStore() = default;
  // The bytes kept under `name`; false when there are none or they cannot be read.
  virtual bool load(const std::string& name, std::vector<unsigned char>& bytes) = 0;
  // Keeps `bytes` under `name` so that a reader sees all of them or none; on failure a message
  // that says what could not be written.
  virtual Status save(const std::string& name, const std::vector<unsigned char>& bytes) = 0;
};

// The timeline for these fragments, schedule and parameters: from the process-wide cache, else
// from `store` (optional), else a new run (started lazily by posesAt). With a store, the first
// request after the first release runs the whole simulation to rest and saves it; any process
// that finds a valid run in the store reads it instead. Two threads asking for the same key
// share one timeline and one run. Never null.
std::shared_ptr<SimTimeline> acquireTimeline(const std::vector<Fragment>& fragments,
                                             const ReleaseSchedule& schedule,
                                             const SimParams& params,
                                             std::shared_ptr<SimulationStore> store = nullptr);

// Drops the in-memory timelines (ones still held elsewhere live on until released).
void purgeSimulationCache();

// Stops the runs ahead (SimTimeline::runAheadTo) `sequence` asked for, every one for 0, before
// their next step; what they simulated is kept, and frames simulate on from there as they ask.
// A run another sequence also asked for goes on to that one's time. When this returns, no run
// stopped takes another step after the one it may be in, until runAheadTo is called again.
void stopRunsAhead(std::uint64_t sequence = 0);

// The name of a timeline's cache file in a cache folder: "crackfx-sim-<16 hex digits of key>.bin".
std::string simCacheFileName(std::uint64_t key);

// Runs `timeline`'s whole simulation to rest, unless it is known already, and saves it in
// `store` under its cache file name. A valid record already there is kept as it is and
// `*written` is false. `progress` (may be empty) is told the fraction
// done (0..1) after each quarter of a simulated second; returning false stops the bake, nothing
// written.
// `timeline` must come from acquireTimeline. Thread safe as posesAt; simulates on at most
// `threads` threads (the file is the same for any count).
Status bakeTimeline(SimTimeline& timeline, SimulationStore& store,
                    const std::function<bool(double)>& progress, bool* written, int threads = 1);

// Simulation runs started in this process so far (a render that reads a cache file starts none).
std::uint64_t simulationRunsStarted();

}  // namespace crackfx
