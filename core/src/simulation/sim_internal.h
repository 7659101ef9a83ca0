// Private to the simulation stage: the recorded run (what the memory and disk caches hold) and
// the live Bullet run that fills it. Tests reach in here.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "crackfx/simulation.h"

namespace crackfx {

// Everything a run depends on (hashed into the key).
struct SimSetup {
  struct Body {
    int id = -1;
    std::vector<Vec3> points;  // body space, metres (the mesh vertices: the hull's source)
    Pose rest;
    double volume = 0;     // cubic metres
    double thickness = 0;  // metres
    // The front face's triangles over points [0, n): the convex parts and the mass properties.
    std::vector<std::array<int, 3>> face;
  };
  std::vector<Body> bodies;  // fragment order
  ReleaseSchedule schedule;
  SimParams params;
};

constexpr int kSampleFloats = 7;  // position x, y, z (sim space), rotation x, y, z, w

// Sim space: the object is this many units tall. Bullet keeps a few absolute tolerances (the
// 0.02 unit margin around every bounding box, the 0.2 unit/s restitution threshold), which this
// size makes small against a piece; everything of our own is relative to the object.
constexpr double kSimHeight = 30.0;

// One continuous run. Step k is the state at effect time t0 + k kSimStep. Body i rests at its rest
// pose before releaseStep[i]; from then on sample j of samples[i] is its state at step
// releaseStep[i] + j; once frozen (step freezeStep[i]) it keeps its last sample.
struct SimRecord {
  double t0 = kNever;
  Vec3 origin;               // metres: world position of the sim-space origin
  double scale = 1;          // sim units per metre (kSimHeight / the object's rest height)
  std::int64_t endStep = 0;  // states [0, endStep] are known
  bool finished = false;     // every released body frozen, none pending: nothing moves after
  bool capped = false;       // finished by maxDuration rather than by the rest rule
  std::vector<std::int64_t> releaseStep;  // -1: never released
  std::vector<std::int64_t> freezeStep;   // -1: not frozen (yet)
  std::vector<std::vector<float>> samples;

  std::size_t bytes() const;
  // Pose of body i at step k (k may exceed endStep only when finished).
  Pose pose(int i, std::int64_t k, const Pose& rest) const;
};

// Sim-space frame of a setup: origin below the centre of the rest bounds, kSimHeight units = the
// object's height.
void simFrame(const SimSetup& setup, Vec3& origin, double& scale);
// Release step of each body relative to t0 (the first finite release time), -1 for never.
void releaseSteps(const ReleaseSchedule& schedule, double& t0, std::vector<std::int64_t>& steps);

// The live Bullet world of one run. Not thread safe: the owning timeline locks around it.
class SimRun {
 public:
  SimRun(const SimSetup& setup, SimRecord& record);  // fills the record's step 0
  ~SimRun();
  SimRun(const SimRun&) = delete;
  SimRun& operator=(const SimRun&) = delete;
  // Steps until record.endStep >= step or the run is finished, on at most `threads` threads (the
  // record is the same for any count).
  void advanceTo(std::int64_t step, int threads = 1);
  // Collision calls this run's steps have left to the threads, and those that were parts of
  // compound pieces (for tests).
  std::uint64_t callsOnThreads() const;
  std::uint64_t partCallsOnThreads() const;

 private:
  struct World;
  std::unique_ptr<World> world_;
};

// A fragment as a body of the run.
SimSetup::Body simBody(const Fragment& fragment);

// Key of a setup: a hash of every bit the run depends on and of the format and Bullet versions.
std::uint64_t simKey(const SimSetup& setup);
// Serialised record (header with magic, format version, key, counts, checksum) and its reader,
// which rejects anything that does not match `key` and `bodyCount` exactly.
std::vector<unsigned char> encodeRecord(const SimRecord& record, std::uint64_t key);
bool decodeRecord(const std::vector<unsigned char>& bytes, std::uint64_t key, std::size_t bodyCount,
                  SimRecord& record);
std::string cacheFileName(std::uint64_t key);  // "crackfx-sim-<16 hex digits>.bin"
// The header's checksum of a payload (for tests that build files byte by byte).
std::uint64_t payloadChecksum(const unsigned char* bytes, std::size_t size);

// Everything of the run's own making that shapes the motion (versions, tuning constants): part
// of the key.
std::vector<double> simBehaviour();

// Number of runs started in this process (each SimRun constructed), for tests.
std::uint64_t simRunsStarted();

}  // namespace crackfx
