#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <thread>

#include "sim_fixtures.h"
#include "simulation/sim_internal.h"

namespace crackfx {
namespace {

using fixtures::FallingScene;

const FallingScene& scene() {
  static const FallingScene s = fixtures::fallingScene(6, 5, 0.3);
  return s;
}

std::uint64_t poseHash(const std::vector<Pose>& poses) {
  KeyBuilder h;
  h.addBytes(poses.data(), poses.size() * sizeof(Pose));
  return h.value();
}

// A store in memory: what core saves and loads, and nothing else (the plug-in's files are
// tested in tests/bundle).
class MemoryStore final : public SimulationStore {
 public:
  bool load(const std::string& name, std::vector<unsigned char>& bytes) override {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = kept.find(name);
    if (it == kept.end()) return false;
    bytes = it->second;
    return true;
  }
  Status save(const std::string& name, const std::vector<unsigned char>& bytes) override {
    std::lock_guard<std::mutex> lock(mutex);
    ++saves;
    if (failSaves) return Status::error("the store is full");
    kept[name] = bytes;
    return Status::success();
  }
  std::mutex mutex;
  std::map<std::string, std::vector<unsigned char>> kept;
  int saves = 0;
  bool failSaves = false;
};

std::vector<Pose> posesAt(const std::shared_ptr<SimulationStore>& store, double t) {
  std::vector<Pose> poses;
  const Status s = acquireTimeline(scene().fragments, scene().schedule, defaultSimParams(), store)
                       ->posesAt(t, poses);
  EXPECT_TRUE(s.ok()) << s.message();
  return poses;
}

std::string runName() {
  return cacheFileName(
      acquireTimeline(scene().fragments, scene().schedule, defaultSimParams())->key());
}

TEST(SimCache, SameInputsShareOneTimelineOtherInputsDoNot) {
  purgeSimulationCache();
  auto a = acquireTimeline(scene().fragments, scene().schedule, defaultSimParams());
  auto b = acquireTimeline(scene().fragments, scene().schedule, defaultSimParams());
  EXPECT_EQ(a.get(), b.get());
  SimParams p = defaultSimParams();
  p.friction = 0.61;
  auto c = acquireTimeline(scene().fragments, scene().schedule, p);
  EXPECT_NE(a->key(), c->key());
  ReleaseSchedule later = scene().schedule;
  later.time[3] += 1e-9;
  EXPECT_NE(acquireTimeline(scene().fragments, later, defaultSimParams())->key(), a->key());
  std::vector<Fragment> moved = scene().fragments;
  moved[0].vertices[0].x = std::nextafter(moved[0].vertices[0].x, 1.0);
  EXPECT_NE(acquireTimeline(moved, scene().schedule, defaultSimParams())->key(), a->key());
}

TEST(SimCache, TwoThreadsAskingForTheSameRunShareOneSimulation) {
  purgeSimulationCache();
  const std::uint64_t before = simRunsStarted();
  std::vector<Pose> a, b;
  std::thread t1([&] { a = posesAt(nullptr, 4.0); });
  std::thread t2([&] { b = posesAt(nullptr, 3.0); });
  t1.join();
  t2.join();
  EXPECT_EQ(simRunsStarted(), before + 1);
  EXPECT_EQ(a.size(), scene().fragments.size());
}

TEST(SimCache, TheLeastRecentlyUsedTimelinesAreDropped) {
  purgeSimulationCache();
  auto first = acquireTimeline(scene().fragments, scene().schedule, defaultSimParams());
  const SimTimeline* firstAddress = first.get();
  for (int i = 0; i < 40; ++i) {
    SimParams p = defaultSimParams();
    p.density = 1000 + i;
    acquireTimeline(scene().fragments, scene().schedule, p);
  }
  auto again = acquireTimeline(scene().fragments, scene().schedule, defaultSimParams());
  EXPECT_NE(again.get(), firstAddress);  // evicted: a new timeline (the old one is still held)
  std::vector<Pose> a, b;
  ASSERT_TRUE(first->posesAt(3.0, a).ok());
  ASSERT_TRUE(again->posesAt(3.0, b).ok());
  EXPECT_EQ(poseHash(a), poseHash(b));
}

TEST(SimCache, ATimelineReadFromTheStoreEqualsTheSimulatedOne) {
  auto store = std::make_shared<MemoryStore>();
  purgeSimulationCache();
  std::vector<std::vector<Pose>> simulated;
  for (double t : {0.5, 1.2, 1.7, 2.0 + 1.0 / 3, 9.0}) simulated.push_back(posesAt(nullptr, t));

  purgeSimulationCache();
  posesAt(store, 1.2);  // a run to rest, saved
  ASSERT_EQ(store->kept.size(), 1u);
  EXPECT_EQ(store->kept.begin()->first, runName());

  purgeSimulationCache();
  const std::uint64_t runs = simRunsStarted();
  int k = 0;
  for (double t : {0.5, 1.2, 1.7, 2.0 + 1.0 / 3, 9.0}) {
    EXPECT_EQ(poseHash(posesAt(store, t)), poseHash(simulated[k++])) << t;
  }
  EXPECT_EQ(simRunsStarted(), runs);  // loaded, not simulated
  EXPECT_EQ(store->saves, 1);
}

TEST(SimCache, ADamagedStoredRunIsIgnoredAndSavedAgain) {
  auto store = std::make_shared<MemoryStore>();
  purgeSimulationCache();
  const std::uint64_t expected = poseHash(posesAt(store, 3.0));
  const std::string name = runName();
  const std::vector<unsigned char> good = store->kept[name];
  const std::size_t size = good.size();
  const std::pair<std::size_t, bool> damages[] = {
      {0, false},        {9, false},       {20, false}, {60, false}, {size / 2, false},
      {size - 1, false}, {size / 2, true}, {30, true},  {0, true}};
  for (const auto& [at, truncate] : damages) {
    std::vector<unsigned char> bad = good;
    if (truncate) {
      bad.resize(at);
    } else {
      bad[at] ^= 0x5a;
    }
    store->kept[name] = bad;
    purgeSimulationCache();
    const std::uint64_t runs = simRunsStarted();
    EXPECT_EQ(poseHash(posesAt(store, 3.0)), expected) << at << " " << truncate;
    EXPECT_EQ(simRunsStarted(), runs + 1) << "a damaged run is never trusted";
    EXPECT_EQ(store->kept[name], good) << "and is saved again whole";
  }
  // Garbage of the right size, under this run's name.
  store->kept[name] = std::vector<unsigned char>(size, 'x');
  purgeSimulationCache();
  EXPECT_EQ(poseHash(posesAt(store, 3.0)), expected);
}

TEST(SimCache, EncodedRecordsRoundTripAndMismatchesAreRejected) {
  SimSetup setup;
  for (const Fragment& f : scene().fragments) {
    setup.bodies.push_back(simBody(f));
  }
  setup.schedule = scene().schedule;
  setup.params = defaultSimParams();
  SimRecord r;
  simFrame(setup, r.origin, r.scale);
  releaseSteps(setup.schedule, r.t0, r.releaseStep);
  r.freezeStep.assign(setup.bodies.size(), -1);
  r.samples.assign(setup.bodies.size(), {});
  {
    SimRun run(setup, r);
    run.advanceTo(std::numeric_limits<std::int64_t>::max());
  }
  const std::uint64_t key = simKey(setup);
  const std::vector<unsigned char> bytes = encodeRecord(r, key);
  SimRecord back;
  ASSERT_TRUE(decodeRecord(bytes, key, setup.bodies.size(), back));
  EXPECT_EQ(back.endStep, r.endStep);
  EXPECT_EQ(back.freezeStep, r.freezeStep);
  EXPECT_EQ(back.samples, r.samples);
  EXPECT_FALSE(decodeRecord(bytes, key + 1, setup.bodies.size(), back));
  EXPECT_FALSE(decodeRecord(bytes, key, setup.bodies.size() + 1, back));
  std::vector<unsigned char> cut(bytes.begin(), bytes.end() - 4);
  EXPECT_FALSE(decodeRecord(cut, key, setup.bodies.size(), back));
  std::vector<unsigned char> version = bytes;
  version[8] ^= 1;
  EXPECT_FALSE(decodeRecord(version, key, setup.bodies.size(), back));
  EXPECT_FALSE(decodeRecord({}, key, setup.bodies.size(), back));
  // An unfinished run is never written as a whole one.
  SimRecord partial = r;
  partial.finished = false;
  EXPECT_FALSE(decodeRecord(encodeRecord(partial, key), key, setup.bodies.size(), back));
}

// Records with a valid checksum but contents no run writes (a file damaged before it was
// summed, or made to look valid): each is refused, never read into NaN poses or a huge buffer.
TEST(SimCache, RecordsNoRunWritesAreRefusedWhateverTheirChecksum) {
  SimRecord r;
  r.t0 = 0.5;
  r.scale = 100;
  r.endStep = 2;
  r.finished = true;
  r.releaseStep = {0};
  r.freezeStep = {2};
  r.samples = {std::vector<float>(21, 0.0f)};
  for (int k = 0; k < 3; ++k) r.samples[0][std::size_t(7 * k + 6)] = 1.0f;  // w = 1
  SimRecord back;
  ASSERT_TRUE(decodeRecord(encodeRecord(r, 7), 7, 1, back));
  SimRecord zero = r;
  zero.samples[0][13] = 0.0f;  // the last sample's rotation is (0, 0, 0, 0)
  EXPECT_FALSE(decodeRecord(encodeRecord(zero, 7), 7, 1, back));
  SimRecord far = r;
  far.samples[0][0] = 3e38f;
  EXPECT_FALSE(decodeRecord(encodeRecord(far, 7), 7, 1, back));
  SimRecord tiny = r;
  tiny.scale = 1e-300;
  EXPECT_FALSE(decodeRecord(encodeRecord(tiny, 7), 7, 1, back));
  // A frozen span of 2^63 steps, whose sample count wraps round 64 bits: refused at the count.
  SimRecord span = r;
  span.endStep = span.freezeStep[0] = std::numeric_limits<std::int64_t>::max();
  EXPECT_FALSE(decodeRecord(encodeRecord(span, 7), 7, 1, back));
}

// The cache file of a pile with compound pieces, baked on one thread and on two.
TEST(SimCache, ABakeOnTwoThreadsWritesTheFileOfABakeOnOne) {
  const fixtures::FallingScene pile =
      fixtures::sceneOfCells(fixtures::concaveAndVoronoiCells(12, 10), 0.3);
  std::vector<unsigned char> files[2];
  for (int threads : {1, 2}) {
    purgeSimulationCache();  // each bake simulates
    const std::uint64_t runs = simRunsStarted();
    MemoryStore store;
    auto timeline = acquireTimeline(pile.fragments, pile.schedule, defaultSimParams());
    bool written = false;
    const Status s = bakeTimeline(*timeline, store, {}, &written, threads);
    ASSERT_TRUE(s.ok()) << s.message();
    ASSERT_TRUE(written);
    EXPECT_EQ(simRunsStarted(), runs + 1);
    files[threads - 1] = store.kept.at(simCacheFileName(timeline->key()));
  }
  EXPECT_GT(files[0].size(), 100000u);
  EXPECT_TRUE(files[0] == files[1]);
}

TEST(SimCache, AStoreThatCannotSaveOnlyWarns) {
  auto store = std::make_shared<MemoryStore>();
  store->failSaves = true;
  purgeSimulationCache();
  std::vector<Pose> poses;
  Diagnostics d;
  auto t = acquireTimeline(scene().fragments, scene().schedule, defaultSimParams(), store);
  ASSERT_TRUE(t->posesAt(3.0, poses, &d).ok());
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("the simulation cache could not be saved (the store is full)"),
            std::string::npos)
      << d.warnings[0];
}

// A timeline first asked for without a store takes the store a later request gives.
TEST(SimCache, ATimelineMadeWithoutAStoreSavesToTheFirstOneGiven) {
  auto store = std::make_shared<MemoryStore>();
  purgeSimulationCache();
  auto memoryOnly = acquireTimeline(scene().fragments, scene().schedule, defaultSimParams());
  auto withStore = acquireTimeline(scene().fragments, scene().schedule, defaultSimParams(), store);
  EXPECT_EQ(memoryOnly.get(), withStore.get());
  posesAt(store, 3.0);
  EXPECT_EQ(store->kept.count(runName()), 1u);
}

// Waits (up to a minute) for a timeline's run to reach rest without anyone asking for poses.
bool restsByItself(const SimTimeline& timeline) {
  for (int i = 0; i < 6000 && !std::isfinite(timeline.restTime()); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return std::isfinite(timeline.restTime());
}

const std::vector<double>& askedTimes() {
  static const std::vector<double> times = {0.5, 1.2, 1.7, 2.0 + 1.0 / 3, 9.0};
  return times;
}

// A run ahead (the frames of a sequence before the release) simulates by itself; frames asking
// while it runs, and after, get the poses of a run that was only asked.
TEST(SimCache, ARunAheadGivesThePosesOfARunThatWasOnlyAsked) {
  purgeSimulationCache();
  std::vector<std::uint64_t> asked;
  for (double t : askedTimes()) asked.push_back(poseHash(posesAt(nullptr, t)));

  purgeSimulationCache();
  const std::uint64_t runs = simRunsStarted();
  auto timeline = acquireTimeline(scene().fragments, scene().schedule, defaultSimParams());
  timeline->runAheadTo(1.7);
  std::vector<Pose> poses;
  ASSERT_TRUE(timeline->posesAt(1.2, poses, nullptr, 2).ok());  // while it runs
  EXPECT_EQ(poseHash(poses), asked[1]);
  timeline->runAheadTo(1e9);
  ASSERT_TRUE(restsByItself(*timeline));
  for (std::size_t i = 0; i < askedTimes().size(); ++i) {
    ASSERT_TRUE(timeline->posesAt(askedTimes()[i], poses).ok());
    EXPECT_EQ(poseHash(poses), asked[i]) << askedTimes()[i];
  }
  EXPECT_EQ(simRunsStarted(), runs + 1);
}

// Many frames asking on several threads while the run goes ahead: each waits its turn and
// gets the bits of the run that was only asked.
TEST(SimCache, FramesAskingWhileTheRunGoesAheadGetTheSameBits) {
  purgeSimulationCache();
  std::vector<std::uint64_t> asked;
  for (double t : askedTimes()) asked.push_back(poseHash(posesAt(nullptr, t)));
  purgeSimulationCache();
  auto timeline = acquireTimeline(scene().fragments, scene().schedule, defaultSimParams());
  timeline->runAheadTo(1e9);
  std::vector<std::uint64_t> got[2];
  std::vector<std::thread> frames;
  for (int f = 0; f < 2; ++f) {
    frames.emplace_back([&, f] {
      for (double t : askedTimes()) {
        std::vector<Pose> poses;
        EXPECT_TRUE(timeline->posesAt(t, poses, nullptr, 1 + f).ok());
        got[f].push_back(poseHash(poses));
      }
    });
  }
  for (std::thread& t : frames) t.join();
  EXPECT_EQ(got[0], asked);
  EXPECT_EQ(got[1], asked);
}

// A pile with compound pieces, and its poses at t from a fresh run that was only asked.
const fixtures::FallingScene& pile() {
  static const fixtures::FallingScene p =
      fixtures::sceneOfCells(fixtures::concaveAndVoronoiCells(12, 10), 0.3);
  return p;
}

std::uint64_t pileAskedAt(double t) {
  purgeSimulationCache();
  std::vector<Pose> poses;
  EXPECT_TRUE(acquireTimeline(pile().fragments, pile().schedule, defaultSimParams())
                  ->posesAt(t, poses)
                  .ok());
  return poseHash(poses);
}

// A timeline dropped (a purge, the last frame holding it gone) while its run goes ahead stops
// it and is freed; a new one runs again to the same bits.
TEST(SimCache, ATimelineDroppedWhileItRunsAheadStopsTheRun) {
  const std::uint64_t asked = pileAskedAt(2.0);
  for (int round = 0; round < 3; ++round) {
    purgeSimulationCache();
    auto timeline = acquireTimeline(pile().fragments, pile().schedule, defaultSimParams());
    timeline->runAheadTo(1e9);
    std::this_thread::sleep_for(std::chrono::milliseconds(20 * round));
    purgeSimulationCache();
    timeline.reset();  // joins the run ahead: a hang here fails the test by its time-out
  }
  EXPECT_EQ(pileAskedAt(2.0), asked);
}

// The end of a sequence stops every run ahead at once (a render cancelled early leaves no core
// busy); what it simulated is kept, and a later run ahead goes on from there to the same bits.
TEST(SimCache, StoppedRunsAheadStepNoMoreAndGoOnWhenAskedAgain) {
  const std::uint64_t asked = pileAskedAt(3.0);
  purgeSimulationCache();
  auto timeline = acquireTimeline(pile().fragments, pile().schedule, defaultSimParams());
  timeline->runAheadTo(1e9);  // a run to rest of some tens of milliseconds
  stopRunsAhead();
  const double stoppedAt = timeline->knownUntil();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(timeline->knownUntil(), stoppedAt);
  EXPECT_FALSE(std::isfinite(timeline->restTime()));
  const std::uint64_t runs = simRunsStarted();
  timeline->runAheadTo(1e9);
  ASSERT_TRUE(restsByItself(*timeline));
  EXPECT_EQ(timeline->knownUntil(), kNever);
  std::vector<Pose> poses;
  ASSERT_TRUE(timeline->posesAt(3.0, poses).ok());
  EXPECT_EQ(poseHash(poses), asked);
  EXPECT_EQ(simRunsStarted(), runs);  // the same run, gone on
}

// Two sequences (two instances in a host, or a viewer's beside a render) asking one timeline
// to run ahead: the end of one leaves the run going for the other, to the same bits; a run
// ahead only the ended sequence asked for stops.
TEST(SimCache, TheEndOfOneSequenceStopsOnlyTheRunsAheadItAskedFor) {
  const std::uint64_t asked = pileAskedAt(3.0);
  purgeSimulationCache();
  auto shared = acquireTimeline(pile().fragments, pile().schedule, defaultSimParams());
  auto alone = acquireTimeline(scene().fragments, scene().schedule, defaultSimParams());
  shared->runAheadTo(1e9, 1);
  shared->runAheadTo(1e9, 2);
  alone->runAheadTo(1e9, 1);
  stopRunsAhead(1);
  const double stoppedAt = alone->knownUntil();
  ASSERT_TRUE(restsByItself(*shared));  // sequence 2's run goes on to rest
  EXPECT_EQ(alone->knownUntil(), stoppedAt);
  EXPECT_FALSE(std::isfinite(alone->restTime()));
  std::vector<Pose> poses;
  ASSERT_TRUE(shared->posesAt(3.0, poses).ok());
  EXPECT_EQ(poseHash(poses), asked);
}

// A frame cancelled while it simulates (the host's abort) stops between steps and fails with
// cancelledStatus(); the steps made are kept, and the frame asked again has the bits of a run
// never cancelled.
TEST(SimCache, ACancelledRequestStopsBetweenStepsAndTheRunGoesOnToTheSameBits) {
  const std::uint64_t asked = pileAskedAt(3.0);
  for (int cancelAt : {1, 2, 3}) {
    SCOPED_TRACE("cancelled at ask " + std::to_string(cancelAt));
    purgeSimulationCache();
    auto timeline = acquireTimeline(pile().fragments, pile().schedule, defaultSimParams());
    int asks = 0;
    std::vector<Pose> poses;
    const Status s = timeline->posesAt(3.0, poses, nullptr, 1, [&] { return ++asks >= cancelAt; });
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.message(), cancelledStatus().message());
    EXPECT_EQ(asks, cancelAt);
    EXPECT_LT(timeline->knownUntil(), 3.0);
    ASSERT_TRUE(timeline->posesAt(3.0, poses).ok());
    EXPECT_EQ(poseHash(poses), asked);
  }
}

// With a store (which keeps whole runs only) a run ahead goes on to rest, however short the
// sequence, and saves it, as a frame's request would; a save that fails is told to the next
// frame that asks, once.
TEST(SimCache, ARunAheadSavesItsRunAndTellsTheNextFrameOfAFailedSave) {
  auto store = std::make_shared<MemoryStore>();
  purgeSimulationCache();
  auto timeline = acquireTimeline(scene().fragments, scene().schedule, defaultSimParams(), store);
  timeline->runAheadTo(1.2);
  ASSERT_TRUE(restsByItself(*timeline));
  EXPECT_EQ(store->kept.count(runName()), 1u);

  auto full = std::make_shared<MemoryStore>();
  full->failSaves = true;
  purgeSimulationCache();
  timeline = acquireTimeline(scene().fragments, scene().schedule, defaultSimParams(), full);
  timeline->runAheadTo(1e9);
  ASSERT_TRUE(restsByItself(*timeline));
  std::vector<Pose> poses;
  Diagnostics first, second;
  ASSERT_TRUE(timeline->posesAt(3.0, poses, &first).ok());
  ASSERT_TRUE(timeline->posesAt(3.5, poses, &second).ok());
  ASSERT_EQ(first.warnings.size(), 1u);
  EXPECT_NE(first.warnings[0].find("the simulation cache could not be saved (the store is full)"),
            std::string::npos)
      << first.warnings[0];
  EXPECT_TRUE(second.warnings.empty());
}

}  // namespace
}  // namespace crackfx
