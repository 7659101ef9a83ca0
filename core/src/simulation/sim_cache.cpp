// The timelines' caches: one process-wide map of live timelines (LRU), and whole runs to rest
// kept in the caller's SimulationStore. A stored run is trusted only when its header (magic,
// format version, key, counts) and checksum match; anything else is ignored and saved again.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <system_error>
#include <thread>

#include "common/build_cache.h"
#include "common/number_text.h"
#include "crackfx/key.h"
#include "crackfx/rng.h"
#include "simulation/sim_internal.h"

namespace crackfx {

namespace {

constexpr std::uint32_t kFormatVersion = 1;
constexpr unsigned char kMagic[8] = {'C', 'F', 'X', 'S', 'I', 'M', '\r', '\n'};
constexpr std::uint32_t kEndianMark = 0x01020304u;
constexpr std::size_t kHeaderBytes = 48;
constexpr std::size_t kMaxCachedTimelines = 16;
constexpr std::size_t kMaxCachedBytes = std::size_t(1) << 30;
constexpr std::uint64_t kChecksumDomain = 0x243f6a8885a308d3ull;

class Writer {
 public:
  template <class T>
  void put(T v) {
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  std::vector<unsigned char> bytes;
};

class Reader {
 public:
  Reader(const unsigned char* p, std::size_t n) : p_(p), n_(n) {}
  template <class T>
  bool get(T& v) {
    if (n_ - at_ < sizeof(T)) return false;
    std::memcpy(&v, p_ + at_, sizeof(T));
    at_ += sizeof(T);
    return true;
  }
  std::size_t left() const { return n_ - at_; }

 private:
  const unsigned char* p_;
  std::size_t n_, at_ = 0;
};

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Every sample is one a run can write: a position within a billion object heights and a unit
// rotation (to float rounding). Anything else would turn the piece's pose into NaN or infinity.
bool plausibleSamples(const std::vector<float>& samples) {
  const float farthest = float(1e9 * kSimHeight);
  for (std::size_t at = 0; at + kSampleFloats <= samples.size(); at += kSampleFloats) {
    const float* p = samples.data() + at;
    if (std::fabs(p[0]) > farthest || std::fabs(p[1]) > farthest || std::fabs(p[2]) > farthest) {
      return false;
    }
    const float* q = p + 3;
    const double norm =
        double(q[0]) * q[0] + double(q[1]) * q[1] + double(q[2]) * q[2] + double(q[3]) * q[3];
    if (!(norm > 0.99 && norm < 1.01)) return false;
  }
  return true;
}

// Reads a record payload (after the header), checking every count against the rest.
bool decodePayload(Reader& in, std::size_t bodyCount, SimRecord& r) {
  std::uint64_t flags = 0;
  if (!in.get(r.t0) || !in.get(r.origin.x) || !in.get(r.origin.y) || !in.get(r.origin.z) ||
      !in.get(r.scale) || !in.get(r.endStep) || !in.get(flags)) {
    return false;
  }
  // The scale is kSimHeight over the object's height (Object Height: 0.0001 to 100000 m).
  const bool frame = std::isfinite(r.origin.x) && std::isfinite(r.origin.y) &&
                     std::isfinite(r.origin.z) && r.scale >= 1e-6 && r.scale <= 1e9;
  if (!std::isfinite(r.t0) || !frame || r.endStep < 0) return false;
  r.finished = (flags & 1) != 0;
  r.capped = (flags & 2) != 0;
  if (!r.finished) return false;  // only whole runs are written
  r.releaseStep.resize(bodyCount);
  r.freezeStep.resize(bodyCount);
  r.samples.assign(bodyCount, {});
  std::vector<std::uint64_t> counts(bodyCount);
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < bodyCount; ++i) {
    if (!in.get(r.releaseStep[i]) || !in.get(r.freezeStep[i]) || !in.get(counts[i])) return false;
    const std::int64_t rs = r.releaseStep[i], fs = r.freezeStep[i];
    const bool never = rs == -1 && fs == -1 && counts[i] == 0;
    // Counts are checked against the bytes left before any arithmetic can wrap.
    const std::uint64_t floatsLeft = in.left() / sizeof(float);
    const bool frozen =
        rs >= 0 && fs >= rs && fs <= r.endStep &&
        std::uint64_t(fs) - std::uint64_t(rs) < floatsLeft / kSampleFloats &&
        counts[i] == std::uint64_t(kSampleFloats) * (std::uint64_t(fs) - std::uint64_t(rs) + 1);
    if (!never && !frozen) return false;
    if (counts[i] > floatsLeft - std::min(total, floatsLeft)) return false;
    total += counts[i];
  }
  if (in.left() != total * sizeof(float)) return false;
  for (std::size_t i = 0; i < bodyCount; ++i) {
    r.samples[i].resize(counts[i]);
    for (float& f : r.samples[i]) {
      if (!in.get(f) || !std::isfinite(f)) return false;
    }
    if (!plausibleSamples(r.samples[i])) return false;
  }
  return true;
}

std::string hex16(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

void initRecord(const SimSetup& setup, SimRecord& r) {
  r = SimRecord{};
  simFrame(setup, r.origin, r.scale);
  releaseSteps(setup.schedule, r.t0, r.releaseStep);
  r.freezeStep.assign(setup.bodies.size(), -1);
  r.samples.assign(setup.bodies.size(), {});
  if (!std::isfinite(r.t0)) r.finished = true;  // nothing is ever released
}

Pose lerp(const Pose& a, const Pose& b, double f) {
  Pose p;
  p.translation = a.translation + (b.translation - a.translation) * f;
  Quat q = b.rotation;
  const double d =
      a.rotation.w * q.w + a.rotation.x * q.x + a.rotation.y * q.y + a.rotation.z * q.z;
  if (d < 0) q = {-q.w, -q.x, -q.y, -q.z};
  const double w = a.rotation.w + (q.w - a.rotation.w) * f,
               x = a.rotation.x + (q.x - a.rotation.x) * f,
               y = a.rotation.y + (q.y - a.rotation.y) * f,
               z = a.rotation.z + (q.z - a.rotation.z) * f;
  const double inv = 1.0 / std::sqrt(w * w + x * x + y * y + z * z);
  p.rotation = {w * inv, x * inv, y * inv, z * inv};
  return p;
}

bool finite(Vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

Status checkSetup(const std::vector<Fragment>& fragments, const ReleaseSchedule& schedule,
                  const SimParams& params) {
  if (Status s = validate(params); !s) return s;
  const std::size_t n = fragments.size();
  if (n > std::size_t(kMaxSimulatedFragments)) {
    return Status::error("the object has " + std::to_string(n) + " fragments, more than the " +
                         std::to_string(kMaxSimulatedFragments) +
                         " that can be simulated: lower Front Cell Count or Back Cell Count");
  }
  if (schedule.time.size() != n || schedule.linearVelocity.size() != n ||
      schedule.angularVelocity.size() != n) {
    return Status::error("the release schedule does not match the fragments (" +
                         std::to_string(schedule.time.size()) + " releases for " +
                         std::to_string(n) + " fragments)");
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Fragment& f = fragments[i];
    const double t = schedule.time[i];
    const bool absurd = length(schedule.linearVelocity[i]) > 1e4 ||  // m/s
                        length(schedule.angularVelocity[i]) > 1e4;   // rad/s
    if (std::isnan(t) || t == -kNever || !finite(schedule.linearVelocity[i]) ||
        !finite(schedule.angularVelocity[i]) || absurd) {
      return Status::error("the release of fragment " + std::to_string(f.id) +
                           " is not a number or absurd: check Burst, Spin and Delay");
    }
    const bool meshOk = f.vertices.size() >= 6 && f.vertices.size() % 2 == 0 && f.volume > 0 &&
                        std::isfinite(f.volume) && f.thickness > 0 && finite(f.rest.translation) &&
                        std::all_of(f.vertices.begin(), f.vertices.end(), finite);
    if (!meshOk) {
      return Status::error("fragment " + std::to_string(f.id) +
                           " has no valid shape: check the mattes and the thickness");
    }
  }
  return Status::success();
}

class Timeline;

// Every timeline alive, for stopRunsAhead (each adds itself when made, removes itself when
// destroyed; the lock is taken before a timeline's own, never after).
struct RunsAhead {
  std::mutex mutex;
  std::set<Timeline*> timelines;
};

// Never destroyed: timelines live in static caches, destroyed at exit in any order with it.
RunsAhead& runsAhead() {
  static RunsAhead* const all = new RunsAhead;
  return *all;
}

class Timeline final : public SimTimeline {
 public:
  Timeline(SimSetup setup, std::uint64_t key, Status error, std::shared_ptr<SimulationStore> store)
      : setup_(std::move(setup)), key_(key), error_(std::move(error)), store_(std::move(store)) {
    initRecord(setup_, record_);
    updateBytes();
    RunsAhead& all = runsAhead();
    std::lock_guard<std::mutex> lock(all.mutex);
    all.timelines.insert(this);
  }

  ~Timeline() override {
    {
      RunsAhead& all = runsAhead();
      std::lock_guard<std::mutex> lock(all.mutex);
      all.timelines.erase(this);
    }
    {
      const FirstInLine first(*this);  // the run ahead lets go of the lock after its step
      std::lock_guard<std::mutex> lock(mutex_);
      stopAhead_ = true;
    }
    aheadTurn_.notify_all();
    if (ahead_.joinable()) ahead_.join();
  }

  using SimTimeline::posesAt;
  using SimTimeline::runAheadTo;
  Status posesAt(double t, std::vector<Pose>& poses, Diagnostics* diagnostics, int threads,
                 const CancelCheck& cancel) override {
    if (!error_) return error_;
    if (std::isnan(t)) return Status::error("the time is not a number");
    const FirstInLine first(*this);
    std::lock_guard<std::mutex> lock(mutex_);
    if (diagnostics && !aheadProblem_.empty()) {
      diagnostics->warn(aheadProblem_);
      aheadProblem_.clear();
    }
    const std::size_t n = setup_.bodies.size();
    poses.resize(n);
    if (!std::isfinite(record_.t0) || t < record_.t0) {
      for (std::size_t i = 0; i < n; ++i) poses[i] = setup_.bodies[i].rest;
      return Status::success();
    }
    double u = std::min((t - record_.t0) / kSimStep, 1e15);
    // A time on a step (up to rounding of t0 + k h) is that step exactly.
    if (std::abs(u - std::round(u)) < 1e-6) u = std::round(u);
    const std::int64_t k = std::int64_t(std::floor(u));
    const double f = u - double(k);
    if (!ensure(f > 0 ? k + 1 : k, diagnostics, threads, cancel)) return cancelledStatus();
    for (std::size_t i = 0; i < n; ++i) {
      const Pose& rest = setup_.bodies[i].rest;
      const Pose a = record_.pose(int(i), k, rest);
      poses[i] = f > 0 ? lerp(a, record_.pose(int(i), k + 1, rest), f) : a;
    }
    // On every frame at or after the cut-off, and on no other: like the pixels, the warning is a
    // function of the frame alone, so a farm node rendering one frame reports it too (a host
    // that logs a sequence may fold repeats of the same text).
    if (diagnostics && record_.capped && u >= double(record_.endStep)) {
      diagnostics->warn("the fragments had not all come to rest " +
                        numberText(setup_.params.maxDuration) +
                        " s after the release and were stopped there: raise Max Duration or Rest "
                        "Speed, or lower Burst or Restitution");
    }
    return Status::success();
  }

  std::uint64_t key() const override { return key_; }

  double knownUntil() const override {
    const FirstInLine first(*this);
    std::lock_guard<std::mutex> lock(mutex_);
    if (record_.finished) return kNever;
    if (!run_ || !std::isfinite(record_.t0)) return -kNever;
    return record_.t0 + double(record_.endStep) * kSimStep;
  }

  void runAheadTo(double t, std::uint64_t sequence) override {
    if (!error_ || !std::isfinite(t)) return;
    const FirstInLine first(*this);
    std::lock_guard<std::mutex> lock(mutex_);
    if (record_.finished || !std::isfinite(record_.t0) || t < record_.t0) return;
    const std::int64_t step = std::int64_t(std::ceil(std::min((t - record_.t0) / kSimStep, 1e15)));
    if (run_ && record_.endStep >= step && !currentStore()) return;
    {
      std::lock_guard<std::mutex> asked(aheadMutex_);
      std::int64_t& to = aheadFor_.emplace(sequence, step).first->second;
      to = std::max(to, step);
    }
    if (aheadRunning_ || stopAhead_) return;
    // The run is started (or read from the store) here, in the render that asks, so that the
    // render that set a simulation going knows it did (simulationRunsStarted).
    if (!run_) {
      const std::string problem = advance(currentStore(), 0, 1, CancelCheck());
      if (!problem.empty()) aheadProblem_ = problem;
      if (record_.finished) return;
    }
    if (ahead_.joinable()) ahead_.join();  // a run ahead that has ended: it needs no lock
    try {
      ahead_ = std::thread([this] { runAhead(); });
      aheadRunning_ = true;
    } catch (const std::system_error&) {
      // No thread to be had: the frames simulate as they come, as without a run ahead.
    }
  }

  double restTime() const override {
    const FirstInLine first(*this);
    std::lock_guard<std::mutex> lock(mutex_);
    if (!record_.finished) return kNever;
    return std::isfinite(record_.t0) ? record_.t0 + double(record_.endStep) * kSimStep : -kNever;
  }

  // A timeline made without a store takes the first one a later request gives; never waits
  // for a run in progress.
  void adoptStore(const std::shared_ptr<SimulationStore>& store) {
    std::lock_guard<std::mutex> lock(storeMutex_);
    if (!store_) store_ = store;
  }

  std::size_t bytes() const { return bytes_.load(); }

  Status bake(SimulationStore& store, const std::function<bool(double)>& progress, bool* written,
              int threads) {
    *written = false;
    if (!error_) return error_;
    const FirstInLine first(*this);
    std::lock_guard<std::mutex> lock(mutex_);
    if (tryLoad(store)) {
      run_.reset();
      return Status::success();
    }
    if (!record_.finished) {
      if (!run_) run_ = std::make_unique<SimRun>(setup_, record_);
      while (!record_.finished) {
        run_->advanceTo(record_.endStep + kBakeStepsPerReport, threads);
        updateBytes();
        if (progress && !progress(bakedFraction())) {
          return Status::error(
              "the bake was stopped before the pieces came to rest: nothing "
              "was written");
        }
      }
      run_.reset();
      updateBytes();
    }
    if (Status saved = store.save(cacheFileName(key_), encodeRecord(record_, key_)); !saved) {
      return Status::error("the simulation could not be written to the cache (" + saved.message() +
                           "): check that Cache Folder is a writable folder");
    }
    *written = true;
    return Status::success();
  }

 private:
  static constexpr std::int64_t kBakeStepsPerReport = 60;  // a quarter of a simulated second
  // A sixtieth of a simulated second, some tens of milliseconds of a heavy run's steps: a
  // host's abort is seen that soon, at the cost of one call of it.
  static constexpr std::int64_t kStepsPerCancelCheck = 4;

  // Under the lock: how far a run is, by the larger of the time simulated against maxDuration
  // and the share of released pieces that are frozen.
  double bakedFraction() const {
    const double time = double(record_.endStep) * kSimStep / setup_.params.maxDuration;
    std::size_t released = 0, frozen = 0;
    for (std::size_t i = 0; i < record_.releaseStep.size(); ++i) {
      released += record_.releaseStep[i] >= 0 ? 1 : 0;
      frozen += record_.freezeStep[i] >= 0 ? 1 : 0;
    }
    const double rested = released > 0 ? double(frozen) / double(released) : 0.0;
    return record_.finished ? 1.0 : std::min(1.0, std::max(time, rested));
  }

  // Under the lock: makes states up to `step` known (the whole run when there is a store: a
  // run ahead's steps do not spare a frame that, running it to rest and saving it). False:
  // `cancel` stopped it first (the steps made are kept).
  bool ensure(std::int64_t step, Diagnostics* diagnostics, int threads, const CancelCheck& cancel) {
    if (record_.finished) return true;
    const std::shared_ptr<SimulationStore> store = currentStore();
    // Step 0 is recorded by the run itself: without a run (or a stored one) nothing is known.
    if (run_ && record_.endStep >= step && !store) return true;
    bool cancelled = false;
    const std::string problem =
        advance(store, store ? std::numeric_limits<std::int64_t>::max() : step, threads, cancel,
                &cancelled);
    if (!problem.empty() && diagnostics) diagnostics->warn(problem);
    return !cancelled;
  }

  // Under the lock: states up to `step` known, from the store when it holds the run (a new run
  // started otherwise); returns what went wrong saving the run once it rests, if anything.
  // With `cancel`, kStepsPerCancelCheck steps at a time, asking it before each (true: the
  // steps made are kept, `*cancelled` set, nothing saved).
  std::string advance(const std::shared_ptr<SimulationStore>& store, std::int64_t step, int threads,
                      const CancelCheck& cancel, bool* cancelled = nullptr) {
    if (!run_ && store && tryLoad(*store)) return "";
    if (!run_) run_ = std::make_unique<SimRun>(setup_, record_);
    if (!cancel) {
      run_->advanceTo(step, threads);
    } else {
      while (!record_.finished && record_.endStep < step) {
        if (cancel()) {
          if (cancelled != nullptr) *cancelled = true;
          updateBytes();
          return "";
        }
        run_->advanceTo(std::min(step, record_.endStep + kStepsPerCancelCheck), threads);
      }
    }
    std::string problem;
    if (record_.finished) {
      run_.reset();  // nothing moves any more: the Bullet world is no longer needed
      if (store) {
        const Status saved = store->save(cacheFileName(key_), encodeRecord(record_, key_));
        if (!saved) {
          problem = "the simulation cache could not be saved (" + saved.message() +
                    "): frames still render, each new process simulates again";
        }
      }
    }
    updateBytes();
    return problem;
  }

  // The step the sequences that asked for a run ahead want it to reach; -1 when none does.
  std::int64_t aheadTarget() const {
    std::lock_guard<std::mutex> asked(aheadMutex_);
    std::int64_t to = -1;
    for (const auto& [sequence, step] : aheadFor_) to = std::max(to, step);
    return to;
  }

  // The run ahead's thread: one step at a time up to aheadTarget() (to rest with a store, which
  // keeps whole runs only, as a frame's request would), waiting whenever a posesAt call is in
  // line for the lock (that frame may need more steps at once, on more threads).
  void runAhead() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      aheadTurn_.wait(lock, [this] { return inLine_.load() == 0 || stopAhead_; });
      const std::shared_ptr<SimulationStore> store = currentStore();
      const std::int64_t wanted = aheadTarget();
      const std::int64_t target = store ? std::numeric_limits<std::int64_t>::max() : wanted;
      if (stopAhead_ || wanted < 0 || record_.finished || (run_ && record_.endStep >= target))
        break;
      const std::string problem = advance(store, record_.endStep + 1, 1, CancelCheck());
      if (!problem.empty()) aheadProblem_ = problem;  // for the next frame that asks
    }
    aheadRunning_ = false;
  }

 public:
  // Stops the run ahead for `sequence` (every sequence's for 0) before its next step, unless
  // another sequence still wants it (the steps made are kept). Takes not the timeline's lock: a
  // frame or a bake holding it for a whole run to rest does not hold up the caller.
  void stopAhead(std::uint64_t sequence) {
    std::lock_guard<std::mutex> asked(aheadMutex_);
    if (sequence == 0) {
      aheadFor_.clear();
    } else {
      aheadFor_.erase(sequence);
    }
  }

 private:
  // A caller waiting for the lock, or holding it: the run ahead, which keeps the lock from one
  // step to the next, lets it go after its step and waits until no one is in line. Every
  // taker of the lock but the run ahead comes in line first.
  class FirstInLine {
   public:
    explicit FirstInLine(const Timeline& t) : t_(t) { ++t_.inLine_; }
    ~FirstInLine() {
      {
        std::lock_guard<std::mutex> lock(t_.mutex_);
        --t_.inLine_;
      }
      t_.aheadTurn_.notify_all();
    }
    FirstInLine(const FirstInLine&) = delete;
    FirstInLine& operator=(const FirstInLine&) = delete;

   private:
    const Timeline& t_;
  };

  std::shared_ptr<SimulationStore> currentStore() const {
    std::lock_guard<std::mutex> lock(storeMutex_);
    return store_;
  }

  bool tryLoad(SimulationStore& store) {
    std::vector<unsigned char> bytes;
    SimRecord r;
    if (!store.load(cacheFileName(key_), bytes) ||
        !decodeRecord(bytes, key_, setup_.bodies.size(), r)) {
      return false;
    }
    // The frame must be the one this setup gives, to the bit (the key says so; be sure).
    if (!sameBits(r.t0, record_.t0) || !sameBits(r.scale, record_.scale) ||
        !sameBits(r.origin.x, record_.origin.x) || !sameBits(r.origin.z, record_.origin.z)) {
      return false;
    }
    record_ = std::move(r);
    updateBytes();
    return true;
  }

  void updateBytes() { bytes_ = record_.bytes() + (run_ ? setup_.bodies.size() * 2048 : 0); }

  const SimSetup setup_;
  const std::uint64_t key_;
  const Status error_;
  mutable std::mutex mutex_;  // the record and the run
  mutable std::mutex storeMutex_;
  std::shared_ptr<SimulationStore> store_;
  SimRecord record_;
  std::unique_ptr<SimRun> run_;
  std::atomic<std::size_t> bytes_{0};
  // The run ahead (runAheadTo); its flags, target and problem under mutex_.
  std::thread ahead_;
  mutable std::condition_variable aheadTurn_;
  mutable std::atomic<int> inLine_{0};
  bool aheadRunning_ = false;
  bool stopAhead_ = false;  // the timeline is going
  // The step each sequence asked the run ahead to reach, until stopRunsAhead; under
  // aheadMutex_, which is taken after mutex_ (or alone), never before.
  mutable std::mutex aheadMutex_;
  std::map<std::uint64_t, std::int64_t> aheadFor_;
  std::string aheadProblem_;  // a cache save that failed on the run ahead, for the next frame
};

// The live timelines, least recently used dropped beyond a count or a memory budget.
detail::BuildCache<Timeline>& timelines() {
  static detail::BuildCache<Timeline> cache("the simulation", kMaxCachedTimelines, kMaxCachedBytes,
                                            [](const Timeline& t) { return t.bytes(); });
  return cache;
}

SimSetup makeSetup(const std::vector<Fragment>& fragments, const ReleaseSchedule& schedule,
                   const SimParams& params) {
  SimSetup s;
  s.bodies.reserve(fragments.size());
  for (const Fragment& f : fragments) s.bodies.push_back(simBody(f));
  s.schedule = schedule;
  s.params = params;
  return s;
}

}  // namespace

SimSetup::Body simBody(const Fragment& f) {
  SimSetup::Body b{f.id, f.vertices, f.rest, f.volume, f.thickness, {}};
  for (std::size_t t = 0; t < f.triangles.size() && t < f.faceKinds.size(); ++t) {
    if (f.faceKinds[t] == kFaceFront) b.face.push_back(f.triangles[t]);
  }
  return b;
}

std::uint64_t simKey(const SimSetup& setup) {
  KeyBuilder h(0x73696d756c617465);
  h.add(kFormatVersion).add(simBehaviour()).add(kSimStep);
  h.add(setup.bodies.size());
  for (const SimSetup::Body& b : setup.bodies) {
    h.add(b.id).add(b.points).add(b.rest.translation);
    h.add(b.rest.rotation.w).add(b.rest.rotation.x).add(b.rest.rotation.y).add(b.rest.rotation.z);
    h.add(b.volume).add(b.thickness).add(b.face.size());
    for (const auto& t : b.face) h.add(t[0]).add(t[1]).add(t[2]);
  }
  const ReleaseSchedule& r = setup.schedule;
  h.add(r.time).add(r.linearVelocity).add(r.angularVelocity);
  h.add(setup.params);
  return h.value();
}

std::string cacheFileName(std::uint64_t key) {
  return "crackfx-sim-" + hex16(key) + ".bin";
}

std::string simCacheFileName(std::uint64_t key) {
  return cacheFileName(key);
}

Status bakeTimeline(SimTimeline& timeline, SimulationStore& store,
                    const std::function<bool(double)>& progress, bool* written, int threads) {
  *written = false;
  auto* own = dynamic_cast<Timeline*>(&timeline);
  if (own == nullptr) return Status::error("this timeline was not made by acquireTimeline");
  return own->bake(store, progress, written, threads);
}

std::uint64_t simulationRunsStarted() {
  return simRunsStarted();
}

std::uint64_t payloadChecksum(const unsigned char* bytes, std::size_t size) {
  KeyBuilder check(kChecksumDomain);
  check.addBytes(bytes, size);
  return check.value();
}

std::vector<unsigned char> encodeRecord(const SimRecord& r, std::uint64_t key) {
  Writer payload;
  payload.put(r.t0);
  payload.put(r.origin.x);
  payload.put(r.origin.y);
  payload.put(r.origin.z);
  payload.put(r.scale);
  payload.put(r.endStep);
  payload.put(std::uint64_t((r.finished ? 1 : 0) | (r.capped ? 2 : 0)));
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    payload.put(r.releaseStep[i]);
    payload.put(r.freezeStep[i]);
    payload.put(std::uint64_t(r.samples[i].size()));
  }
  for (const auto& s : r.samples) {
    const auto* p = reinterpret_cast<const unsigned char*>(s.data());
    payload.bytes.insert(payload.bytes.end(), p, p + s.size() * sizeof(float));
  }
  const std::uint64_t checksum = payloadChecksum(payload.bytes.data(), payload.bytes.size());
  Writer out;
  out.bytes.assign(kMagic, kMagic + 8);
  out.put(kFormatVersion);
  out.put(kEndianMark);
  out.put(key);
  out.put(std::uint64_t(r.samples.size()));
  out.put(std::uint64_t(payload.bytes.size()));
  out.put(checksum);
  out.bytes.insert(out.bytes.end(), payload.bytes.begin(), payload.bytes.end());
  return out.bytes;
}

bool decodeRecord(const std::vector<unsigned char>& bytes, std::uint64_t key, std::size_t bodyCount,
                  SimRecord& record) {
  if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, 8) != 0) return false;
  Reader header(bytes.data() + 8, kHeaderBytes - 8);
  std::uint32_t version = 0, endian = 0;
  std::uint64_t fileKey = 0, count = 0, payloadBytes = 0, checksum = 0;
  header.get(version);
  header.get(endian);
  header.get(fileKey);
  header.get(count);
  header.get(payloadBytes);
  header.get(checksum);
  if (version != kFormatVersion || endian != kEndianMark || fileKey != key || count != bodyCount ||
      payloadBytes != bytes.size() - kHeaderBytes) {
    return false;
  }
  if (payloadChecksum(bytes.data() + kHeaderBytes, payloadBytes) != checksum) return false;
  Reader payload(bytes.data() + kHeaderBytes, payloadBytes);
  SimRecord r;
  if (!decodePayload(payload, bodyCount, r)) return false;
  record = std::move(r);
  return true;
}

std::shared_ptr<SimTimeline> acquireTimeline(const std::vector<Fragment>& fragments,
                                             const ReleaseSchedule& schedule,
                                             const SimParams& params,
                                             std::shared_ptr<SimulationStore> store) {
  Status error = checkSetup(fragments, schedule, params);
  if (!error) return std::make_shared<Timeline>(SimSetup{}, 0, error, nullptr);
  SimSetup setup = makeSetup(fragments, schedule, params);
  const std::uint64_t key = simKey(setup);
  std::shared_ptr<Timeline> timeline;
  timelines().get(
      key,
      [&](std::shared_ptr<Timeline>& made) {
        made = std::make_shared<Timeline>(std::move(setup), key, Status(), store);
        return Status::success();
      },
      timeline);
  if (store) timeline->adoptStore(store);
  return timeline;
}

void purgeSimulationCache() {
  timelines().clear();
}

void stopRunsAhead(std::uint64_t sequence) {
  RunsAhead& all = runsAhead();
  std::lock_guard<std::mutex> lock(all.mutex);
  for (Timeline* t : all.timelines) t->stopAhead(sequence);
}

}  // namespace crackfx
