// crackfx bake and crackfx farm chunks end to end on CrackFX.ofx.bundle and a small demo shot:
// the bake writes the cache once and says so, a render that finds it never simulates (the
// plug-in's log line at --verbose says when a render simulates), and the chunk commands cover
// the frames once each.
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace crackfx::test {
namespace {

constexpr const char* kSimulatedLog = "this render simulated the pieces' fall";

class BakeCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    shotDir = new std::string(makeTempDir());
    RunResult r = runCrackfx(
        {"demo", "house", "--size", "240x136", "--frames", "0", "--out", "demo", "--quiet"},
        *shotDir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  static void TearDownTestSuite() {
    removeTree(*shotDir);
    delete shotDir;
  }
  void SetUp() override {
    dir = *shotDir;
    std::system(("rm -rf '" + dir + "/cache' '" + dir + "/out'; mkdir '" + dir + "/out'").c_str());
  }

  std::vector<std::string> shot(std::vector<std::string> extra) const {
    const std::string in = "demo/house/inputs/";
    std::vector<std::string> args = {"--clip",   "Source=" + in + "plate.exr",
                                     "--clip",   "FrontMatte=" + in + "fh.exr",
                                     "--clip",   "BackMatte=" + in + "bh.exr",
                                     "--params", in + "params.json",
                                     "--fps",    "24"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }
  RunResult crackfx(const std::string& command, std::vector<std::string> extra) const {
    std::vector<std::string> args = shot(extra);
    args.insert(args.begin(), command);
    return runCrackfx(args, dir);
  }

  static std::string* shotDir;
  std::string dir;
};

std::string* BakeCliTest::shotDir = nullptr;

TEST_F(BakeCliTest, BakesOnceAndARenderThatFindsTheCacheNeverSimulates) {
  RunResult r = crackfx("bake", {"--set", "cacheFolder=cache"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("Bake Simulation: wrote cache/crackfx-sim-"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pieces to rest at"), std::string::npos) << r.err;
  const std::vector<std::string> files = listDir(dir + "/cache");
  ASSERT_EQ(files.size(), 1u);
  const std::string key = files[0].substr(12, 16);  // crackfx-sim-KEY.bin
  EXPECT_NE(r.err.find("(key " + key + ")"), std::string::npos) << r.err;

  r = crackfx("bake", {"--set", "cacheFolder=cache"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("already holds this shot's simulation (key " + key + "): nothing to do"),
            std::string::npos)
      << r.err;

  // Frame 60 is mid-fall: the render reads the baked run.
  r = crackfx("render", {"--set", "cacheFolder=cache", "--frames", "60", "--out",
                         "out/baked.####.exr", "--verbose"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err.find(kSimulatedLog), std::string::npos) << r.err;
  // Without the bake the same render simulates, and says so: the check above can fail.
  r = crackfx("render", {"--set", "cacheFolder=other", "--frames", "60", "--out",
                         "out/unbaked.####.exr", "--verbose"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find(kSimulatedLog), std::string::npos) << r.err;
}

TEST_F(BakeCliTest, ABakeWithoutACacheFolderFailsAndSaysWhatToSet) {
  RunResult r = crackfx("bake", {});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("set Cache Folder to a folder every render node sees"), std::string::npos)
      << r.err;
  r = runCrackfx({"bake", "--frames", "x"}, dir);
  EXPECT_EQ(r.exitCode, 1) << r.err;
}

TEST_F(BakeCliTest, FarmChunksGivesTheBakeAndEachFrameOnce) {
  std::vector<std::string> args = {"farm",  "chunks", "--chunk", "4",     "--cache",
                                   "cache", "--json", "--",      "render"};
  for (const auto& word : shot({"--frames", "10-19", "--out", "out/h.####.exr"})) {
    args.push_back(word);
  }
  RunResult r = runCrackfx(args, dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json plan = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_FALSE(plan.is_discarded()) << r.out;
  ASSERT_TRUE(plan.contains("chunks") && plan.contains("bake")) << r.out;
  std::vector<std::string> frames;
  for (const auto& chunk : plan["chunks"]) frames.push_back(chunk.value("frames", ""));
  EXPECT_EQ(frames, (std::vector<std::string>{"10-13", "14-17", "18-19"}));
  EXPECT_NE(r.out.find("\"--resume\""), std::string::npos);
  EXPECT_NE(r.out.find("cacheFolder=" + dir + "/cache"), std::string::npos) << r.out;

  // The commands run as printed: the bake, then the chunks, give the shot.
  {
    const auto& words = plan["bake"]["argv"];
    std::vector<std::string> argv;
    for (std::size_t i = 1; i < words.size(); ++i) argv.push_back(words[i].get<std::string>());
    RunResult baked = runCrackfx(argv, dir);
    ASSERT_EQ(baked.exitCode, 0) << baked.err;
  }
  args[6] = "--quiet";  // text form
  r = runCrackfx(args, dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("# 10 frames of out/h.####.exr in 3 chunks of up to 4 frames"),
            std::string::npos)
      << r.out;
}

TEST_F(BakeCliTest, FarmRefusesAShotWithoutASharedCacheOrWithMisplacedOptions) {
  RunResult r =
      runCrackfx({"farm", "chunks", "--", "--clip", "Source=x.exr", "--out", "o.exr"}, dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("give --cache DIR"), std::string::npos) << r.err;
  r = runCrackfx({"farm", "slurm", "--json", "--cache", "c", "--", "--out", "o.exr"}, dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--json is an option of farm chunks"), std::string::npos) << r.err;
  r = runCrackfx({"farm", "chunks", "--cache", "c"}, dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("no render options"), std::string::npos) << r.err;
  r = runCrackfx({"farm", "pbs"}, dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("farm needs slurm or chunks"), std::string::npos) << r.err;
  // An output that cannot hold the shot's frames: refused here, not by every chunk on its node.
  r = runCrackfx({"farm", "chunks", "--cache", "c", "--", "--clip", "Source=x.exr", "--frames",
                  "1-20", "--out", "o.exr"},
                 dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("render options: output 'o.exr' has no frame number but 20 frames were "
                       "asked; put #### or %04d in the file name"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  r = runCrackfx({"farm", "chunks", "--cache", "c", "--", "--frames", "1-20", "--out", "o.png"},
                 dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("not an .exr file"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace crackfx::test
