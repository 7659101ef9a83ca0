#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "sim_fixtures.h"
#include "sim_internal.h"

namespace crackfx {
namespace {

namespace fs = std::filesystem;
using fixtures::FallingScene;

const FallingScene& scene() {
  static const FallingScene s = fixtures::fallingScene(6, 5, 0.3);
  return s;
}

std::uint64_t poseHash(const std::vector<Pose>& poses) {
  std::uint64_t h = 0;
  const auto* p = reinterpret_cast<const unsigned char*>(poses.data());
  for (std::size_t i = 0; i + 8 <= poses.size() * sizeof(Pose); i += 8) {
    std::uint64_t w;
    std::memcpy(&w, p + i, 8);
    h = mix64(h ^ w);
  }
  return h;
}

std::vector<Pose> posesAt(const SimCacheOptions& options, double t) {
  std::vector<Pose> poses;
  const Status s = acquireTimeline(scene().fragments, scene().schedule, defaultSimParams(), options)
                       ->posesAt(t, poses);
  EXPECT_TRUE(s.ok()) << s.message();
  return poses;
}

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("crackfx-simcache-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
  }
  ~TempDir() { fs::remove_all(path); }
  fs::path file() const {
    auto t = acquireTimeline(scene().fragments, scene().schedule, defaultSimParams(), {});
    return path / cacheFileName(t->key());
  }
};

TEST(SimCache, SameInputsShareOneTimelineOtherInputsDoNot) {
  purgeSimulationCache();
  auto a = acquireTimeline(scene().fragments, scene().schedule, defaultSimParams(), {});
  auto b = acquireTimeline(scene().fragments, scene().schedule, defaultSimParams(), {});
  EXPECT_EQ(a.get(), b.get());
  SimParams p = defaultSimParams();
  p.friction = 0.61;
  auto c = acquireTimeline(scene().fragments, scene().schedule, p, {});
  EXPECT_NE(a->key(), c->key());
  ReleaseSchedule later = scene().schedule;
  later.time[3] += 1e-9;
  EXPECT_NE(acquireTimeline(scene().fragments, later, defaultSimParams(), {})->key(), a->key());
  std::vector<Fragment> moved = scene().fragments;
  moved[0].vertices[0].x = std::nextafter(moved[0].vertices[0].x, 1.0);
  EXPECT_NE(acquireTimeline(moved, scene().schedule, defaultSimParams(), {})->key(), a->key());
}

TEST(SimCache, TwoThreadsAskingForTheSameRunShareOneSimulation) {
  purgeSimulationCache();
  const std::uint64_t before = simRunsStarted();
  std::vector<Pose> a, b;
  std::thread t1([&] { a = posesAt({}, 4.0); });
  std::thread t2([&] { b = posesAt({}, 3.0); });
  t1.join();
  t2.join();
  EXPECT_EQ(simRunsStarted(), before + 1);
  EXPECT_EQ(a.size(), scene().fragments.size());
}

TEST(SimCache, TheLeastRecentlyUsedTimelinesAreDropped) {
  purgeSimulationCache();
  auto first = acquireTimeline(scene().fragments, scene().schedule, defaultSimParams(), {});
  const SimTimeline* firstAddress = first.get();
  for (int i = 0; i < 40; ++i) {
    SimParams p = defaultSimParams();
    p.density = 1000 + i;
    acquireTimeline(scene().fragments, scene().schedule, p, {});
  }
  auto again = acquireTimeline(scene().fragments, scene().schedule, defaultSimParams(), {});
  EXPECT_NE(again.get(), firstAddress);  // evicted: a new timeline (the old one is still held)
  std::vector<Pose> a, b;
  ASSERT_TRUE(first->posesAt(3.0, a).ok());
  ASSERT_TRUE(again->posesAt(3.0, b).ok());
  EXPECT_EQ(poseHash(a), poseHash(b));
}

TEST(SimCache, ATimelineReadFromTheCacheFileEqualsTheSimulatedOne) {
  const TempDir dir;
  purgeSimulationCache();
  std::vector<std::vector<Pose>> simulated;
  for (double t : {0.5, 1.2, 1.7, 2.0 + 1.0 / 3, 9.0}) simulated.push_back(posesAt({}, t));

  purgeSimulationCache();
  posesAt({dir.path.string()}, 1.2);  // a run to rest, written to the file
  ASSERT_TRUE(fs::exists(dir.file()));

  purgeSimulationCache();
  const std::uint64_t runs = simRunsStarted();
  int k = 0;
  for (double t : {0.5, 1.2, 1.7, 2.0 + 1.0 / 3, 9.0}) {
    EXPECT_EQ(poseHash(posesAt({dir.path.string()}, t)), poseHash(simulated[k++])) << t;
  }
  EXPECT_EQ(simRunsStarted(), runs);  // read, not simulated
  for (const auto& entry : fs::directory_iterator(dir.path)) {
    EXPECT_EQ(entry.path(), dir.file()) << "no temporary file is left behind";
  }
}

void corrupt(const fs::path& file, std::size_t at, bool truncate) {
  std::vector<char> bytes(fs::file_size(file));
  std::ifstream(file, std::ios::binary).read(bytes.data(), std::streamsize(bytes.size()));
  if (truncate) {
    bytes.resize(at);
  } else {
    bytes[at] = char(bytes[at] ^ 0x5a);
  }
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), std::streamsize(bytes.size()));
}

TEST(SimCache, ACorruptCacheFileIsIgnoredAndRewritten) {
  const TempDir dir;
  purgeSimulationCache();
  const std::uint64_t expected = poseHash(posesAt({dir.path.string()}, 3.0));
  const std::size_t size = fs::file_size(dir.file());
  const std::pair<std::size_t, bool> damages[] = {
      {0, false},        {9, false},       {20, false}, {60, false}, {size / 2, false},
      {size - 1, false}, {size / 2, true}, {30, true},  {0, true}};
  for (const auto& [at, truncate] : damages) {
    corrupt(dir.file(), at, truncate);
    purgeSimulationCache();
    const std::uint64_t runs = simRunsStarted();
    EXPECT_EQ(poseHash(posesAt({dir.path.string()}, 3.0)), expected) << at << " " << truncate;
    EXPECT_EQ(simRunsStarted(), runs + 1) << "a damaged file is never trusted";
    EXPECT_EQ(fs::file_size(dir.file()), size) << "and is written again whole";
  }
  // Garbage of the right size, and a file of another run under this name.
  { std::ofstream(dir.file(), std::ios::binary | std::ios::trunc) << std::string(size, 'x'); }
  purgeSimulationCache();
  EXPECT_EQ(poseHash(posesAt({dir.path.string()}, 3.0)), expected);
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

TEST(SimCache, AnUnwritableFolderOnlyWarns) {
  const TempDir dir;
  fs::create_directories(dir.path.parent_path());
  { std::ofstream(dir.path) << "a file where the folder should be"; }
  purgeSimulationCache();
  std::vector<Pose> poses;
  Diagnostics d;
  auto t = acquireTimeline(scene().fragments, scene().schedule, defaultSimParams(),
                           {(dir.path / "sub").string()});
  ASSERT_TRUE(t->posesAt(3.0, poses, &d).ok());
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("cache"), std::string::npos);
  fs::remove(dir.path);
}

// Processes: a child (this program again) prints the hash of the poses at t = 3 s and how many
// runs it started; the parent compares with its own.
struct ChildResult {
  std::uint64_t hash = 0;
  int runs = -1;
};

ChildResult runChild(const std::string& directory) {
  const std::string command = "CRACKFX_SIM_CHILD=1 CRACKFX_SIM_CHILD_DIR='" + directory +
                              "' /proc/" + std::to_string(::getpid()) +
                              "/exe --gtest_filter=SimCacheChild.* 2>&1";
  ChildResult r;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return r;
  char line[512];
  while (std::fgets(line, sizeof line, pipe)) {
    unsigned long long h;
    int runs;
    if (std::sscanf(line, "POSEHASH %llx RUNS %d", &h, &runs) == 2) r = {h, runs};
  }
  ::pclose(pipe);
  return r;
}

TEST(SimCacheChild, PrintsThePoseHash) {
  if (!std::getenv("CRACKFX_SIM_CHILD")) GTEST_SKIP() << "run by SimCache.AnotherProcess*";
  const char* dir = std::getenv("CRACKFX_SIM_CHILD_DIR");
  const std::uint64_t before = simRunsStarted();
  const std::vector<Pose> poses = posesAt({dir ? dir : ""}, 3.0);
  std::printf("POSEHASH %016llx RUNS %d\n", static_cast<unsigned long long>(poseHash(poses)),
              int(simRunsStarted() - before));
}

TEST(SimCache, AnotherProcessGetsTheSameBitsSimulatingOrReadingTheFile) {
  if (std::getenv("CRACKFX_SIM_CHILD")) GTEST_SKIP();
  const TempDir dir;
  purgeSimulationCache();
  const std::uint64_t mine = poseHash(posesAt({}, 3.0));
  const ChildResult fresh = runChild("");
  EXPECT_EQ(fresh.runs, 1);
  EXPECT_EQ(fresh.hash, mine);
  // Two processes writing the same cache file at once, then one reading it.
  ChildResult a, b;
  std::thread ta([&] { a = runChild(dir.path.string()); });
  std::thread tb([&] { b = runChild(dir.path.string()); });
  ta.join();
  tb.join();
  EXPECT_EQ(a.hash, mine);
  EXPECT_EQ(b.hash, mine);
  const ChildResult reader = runChild(dir.path.string());
  EXPECT_EQ(reader.runs, 0);
  EXPECT_EQ(reader.hash, mine);
}

}  // namespace
}  // namespace crackfx
