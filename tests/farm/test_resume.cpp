// crackfx render --resume and the temporary files of dead renders, end to end on the GainInvert
// test plug-in: finished frames are recognised by their content (a whole EXR carrying this
// render's shot key), anything else is rendered again, and a render removes the temporary files
// that renders killed outright left in its folder.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "io/temp_files.h"

namespace crackfx::test {
namespace {

const std::string kGain = std::string(CRACKFX_TEST_PLUGIN_DIR) + "/GainInvert.ofx.bundle";

class ResumeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = makeTempDir();
    ASSERT_FALSE(dir.empty());
    writePlate("plate.png", 0);
    ::mkdir((dir + "/out").c_str(), 0755);
  }
  void TearDown() override { removeTree(dir); }

  void writePlate(const std::string& name, int shift) {
    std::vector<int> plate;
    for (int y = 0; y < 4; ++y) {
      for (int x = 0; x < 6; ++x) plate.insert(plate.end(), {40 * x + shift, 60 * y, 200});
    }
    writePng(dir + "/" + name, 6, 4, 3, plate);
  }

  // The shot: GainInvert on the plate, its gain keyed so that every frame differs.
  RunResult render(const std::string& frames, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"render",           "--plugin", kGain,        "--clip",
                                     "Source=plate.png", "--set",    "gain@1=0.5", "--set",
                                     "gain@9=2",         "--frames", frames,       "--out",
                                     "out/g.####.exr"};
    args.insert(args.end(), extra.begin(), extra.end());
    return runCrackfx(args, dir);
  }
  RunResult resume(const std::string& frames, std::vector<std::string> extra = {}) {
    extra.push_back("--resume");
    return render(frames, extra);
  }

  std::string frame(int n) const {
    char name[32];
    std::snprintf(name, sizeof name, "/out/g.%04d.exr", n);
    return dir + name;
  }
  // A file replaced by a rename gets a new inode: the inode says whether a frame was rewritten.
  ino_t inode(int n) const {
    struct stat st;
    return ::stat(frame(n).c_str(), &st) == 0 ? st.st_ino : 0;
  }

  std::string dir;
};

TEST_F(ResumeTest, FinishedFramesAreLeftAndTheRestRendered) {
  ASSERT_EQ(render("1-3").exitCode, 0);
  const ino_t before[3] = {inode(1), inode(2), inode(3)};
  RunResult r = resume("1-5");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("--resume: 3 of 5 frames already finished; rendering 2 frames"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("wrote 2 frames"), std::string::npos) << r.err;
  for (int n = 1; n <= 3; ++n) EXPECT_EQ(inode(n), before[n - 1]) << "frame " << n;
  // The frames rendered on resuming are the frames a whole render gives.
  const std::string four = readFile(frame(4)), five = readFile(frame(5));
  ASSERT_EQ(render("1-5").exitCode, 0);
  EXPECT_EQ(readFile(frame(4)), four);
  EXPECT_EQ(readFile(frame(5)), five);

  r = resume("1-5");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("all 5 frames of out/g.####.exr were already finished"), std::string::npos)
      << r.err;
}

TEST_F(ResumeTest, AHalfWrittenFrameIsRenderedAgain) {
  ASSERT_EQ(render("1-3").exitCode, 0);
  const std::string whole = readFile(frame(2));
  // The header (with this frame's shot key) survives; the last pixels do not.
  std::ofstream(frame(2), std::ios::binary) << whole.substr(0, whole.size() - 40);
  const ino_t one = inode(1), three = inode(3);
  RunResult r = resume("1-3");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("2 of 3 frames already finished; rendering 1 frame"), std::string::npos)
      << r.err;
  EXPECT_EQ(readFile(frame(2)), whole);
  EXPECT_EQ(inode(1), one);
  EXPECT_EQ(inode(3), three);
}

TEST_F(ResumeTest, ForeignAndStaleFilesAreRenderedAgain) {
  ASSERT_EQ(render("1-4").exitCode, 0);
  const std::string two = readFile(frame(2)), three = readFile(frame(3));
  std::ofstream(frame(1), std::ios::binary) << "not an EXR";
  ASSERT_EQ(render("2", {"--set", "invert=true"}).exitCode, 0);  // other parameters
  ASSERT_EQ(::rename(frame(4).c_str(), frame(3).c_str()), 0);    // another frame's file
  RunResult r = resume("1-4");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("wrote 4 frames"), std::string::npos) << r.err;
  EXPECT_EQ(readFile(frame(2)), two);
  EXPECT_EQ(readFile(frame(3)), three);
}

TEST_F(ResumeTest, FramesOfOtherInputsOrFormatsAreRenderedAgain) {
  ASSERT_EQ(render("1-2").exitCode, 0);
  writePlate("plate.png", 1);  // the same name, other content
  RunResult r = resume("1-2");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("wrote 2 frames"), std::string::npos) << r.err;
  r = resume("1-2", {"--float"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("wrote 2 frames"), std::string::npos) << r.err;
  r = resume("1-2", {"--fps", "25", "--float"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("wrote 2 frames"), std::string::npos) << r.err;
  r = resume("1-2", {"--fps", "25", "--float", "--threads", "1", "--tiles", "2"});
  ASSERT_EQ(r.exitCode, 0) << r.err;  // threads and tiles never change a bit
  EXPECT_NE(r.err.find("all 2 frames"), std::string::npos) << r.err;
}

TEST_F(ResumeTest, ARenderRemovesTheTemporaryFilesOfDeadRendersOnly) {
  // A render killed outright: its temporary file names a process that is gone.
  pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    for (;;) ::pause();
  }
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  io::TempFileOwner mine;
  ASSERT_TRUE(io::parseTempFileName(io::tempPathFor("g.0001.exr"), &mine));
  const std::string gone = std::to_string(child) + "-" + std::to_string(mine.start);
  const std::string dead = ".g.0001.exr.tmp-" + gone + "@" + mine.host;
  const std::string otherHost = ".g.0003.exr.tmp-" + gone + "@elsewhere";
  const std::string live = io::tempPathFor("g.0002.exr");  // this test process's
  for (const auto& name : {dead, live, otherHost}) std::ofstream(dir + "/out/" + name) << "x";

  RunResult r = render("1");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("removed " + dead + ", the temporary file of a render that no longer runs"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(listDir(dir + "/out"), (std::vector<std::string>{live, otherHost, "g.0001.exr"}));
}

}  // namespace
}  // namespace crackfx::test
