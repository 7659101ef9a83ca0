// Baking a shot's simulation into the cache folder: the whole run to rest in one file, written
// once, which later renders read without simulating; the same frames and the same file as a run
// simulated by a render; a stopped bake writes nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "crackfx/bake.h"
#include "effect_fixtures.h"
#include "sim_store.h"
#include "simulation/sim_internal.h"

namespace crackfx {
namespace {

namespace fs = std::filesystem;

struct BakeFolder {
  fs::path path;
  BakeFolder() {
    path = fs::temp_directory_path() /
           ("crackfx-bake-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
  }
  ~BakeFolder() { fs::remove_all(path); }
};

std::string bytesOf(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

// The bowl with its cache in `folder`, every in-memory cache dropped: as a fresh process.
test::Bowl freshBowl(const BakeFolder& folder) {
  purgeCaches();
  test::Bowl bowl;
  bowl.store = ofx::folderStore(folder.path.string());
  return bowl;
}

TEST(Bake, WritesTheWholeRunOnceAndSaysSoTheSecondTime) {
  const BakeFolder folder;
  test::Bowl bowl = freshBowl(folder);
  std::vector<double> fractions;
  BakeResult result;
  const Status s = bakeSimulation(
      bowl.inputs(), bowl.params, 2, bowl.store,
      [&](double f) {
        fractions.push_back(f);
        return true;
      },
      &result);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_FALSE(result.nothingFalls);
  EXPECT_FALSE(result.alreadyBaked);
  EXPECT_GT(result.pieces, 10);
  EXPECT_TRUE(std::isfinite(result.restTime));
  EXPECT_EQ(result.file, simCacheFileName(result.key));
  const std::string file = (folder.path / result.file).string();
  ASSERT_TRUE(fs::exists(file));
  ASSERT_GE(fractions.size(), 3u);
  EXPECT_EQ(fractions.front(), 0.0);
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  const std::string baked = bytesOf(file);

  bowl = freshBowl(folder);
  const std::uint64_t runs = simulationRunsStarted();
  BakeResult again;
  ASSERT_TRUE(bakeSimulation(bowl.inputs(), bowl.params, 1, bowl.store, {}, &again).ok());
  EXPECT_TRUE(again.alreadyBaked);
  EXPECT_EQ(again.key, result.key);
  EXPECT_EQ(simulationRunsStarted(), runs);  // read, not simulated
  EXPECT_EQ(bytesOf(file), baked);
}

TEST(Bake, ARenderAfterTheBakeNeverSimulatesAndGivesTheSameFrames) {
  const BakeFolder folder;
  test::Bowl unbaked;  // no cache folder: simulated by the render itself
  purgeCaches();
  const double t = unbaked.release() + 0.5;
  const Image simulated = unbaked.render(t, OutputPass::Beauty);

  test::Bowl bowl = freshBowl(folder);
  BakeResult result;
  ASSERT_TRUE(bakeSimulation(bowl.inputs(), bowl.params, 1, bowl.store, {}, &result).ok());
  bowl = freshBowl(folder);
  const std::uint64_t runs = simulationRunsStarted();
  const Image fromBake = bowl.render(t, OutputPass::Beauty);
  EXPECT_EQ(simulationRunsStarted(), runs);
  EXPECT_TRUE(test::identical(fromBake, simulated));

  // A render in a fresh folder simulates (the counter can tell).
  const BakeFolder other;
  bowl.store = ofx::folderStore(other.path.string());
  purgeCaches();
  bowl.render(t, OutputPass::Beauty);
  EXPECT_EQ(simulationRunsStarted(), runs + 1);
}

TEST(Bake, TheBakedFileIsTheFileARenderWrites) {
  const BakeFolder rendered, baked;
  test::Bowl bowl = freshBowl(rendered);
  bowl.render(bowl.release() + 0.2, OutputPass::Beauty);  // runs to rest and writes the cache file
  bowl = freshBowl(baked);
  BakeResult result;
  ASSERT_TRUE(bakeSimulation(bowl.inputs(), bowl.params, 1, bowl.store, {}, &result).ok());
  const std::string name = simCacheFileName(result.key);
  EXPECT_EQ(bytesOf((baked.path / name).string()), bytesOf((rendered.path / name).string()));
}

TEST(Bake, AStoppedBakeWritesNothingAndADamagedFileIsReplaced) {
  const BakeFolder folder;
  test::Bowl bowl = freshBowl(folder);
  BakeResult result;
  int calls = 0;
  Status s = bakeSimulation(
      bowl.inputs(), bowl.params, 1, bowl.store, [&](double) { return ++calls < 2; }, &result);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("nothing was written"), std::string::npos) << s.message();
  EXPECT_FALSE(fs::exists(folder.path) && !fs::is_empty(folder.path));

  s = bakeSimulation(bowl.inputs(), bowl.params, 1, bowl.store, {}, &result);
  ASSERT_TRUE(s.ok()) << s.message();
  const std::string file = (folder.path / result.file).string();
  const std::string whole = bytesOf(file);
  std::ofstream(file, std::ios::binary) << whole.substr(0, whole.size() / 2);
  bowl = freshBowl(folder);
  ASSERT_TRUE(bakeSimulation(bowl.inputs(), bowl.params, 1, bowl.store, {}, &result).ok());
  EXPECT_FALSE(result.alreadyBaked);
  EXPECT_EQ(bytesOf(file), whole);
}

TEST(Bake, NeedsACacheFolder) {
  test::Bowl bowl;
  BakeResult result;
  const Status s = bakeSimulation(bowl.inputs(), bowl.params, 1, bowl.store, {}, &result);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("set Cache Folder"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace crackfx
