// Farm faults, end to end on the crackfx executable: a render stopped with SIGTERM (a node's
// preemption) ends within a second, says so, and leaves no partial frame; a disk that fills
// during a write leaves no partial frame and names the cause. The full disk is a small tmpfs
// mounted and unmounted here: without root the test fails and says why, it never passes
// silently.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <thread>

#include "cli_runner.h"

namespace crackfx::test {
namespace {

const std::string kGain = std::string(CRACKFX_TEST_PLUGIN_DIR) + "/GainInvert.ofx.bundle";

class FaultTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = makeTempDir();
    ASSERT_FALSE(dir.empty());
    ::mkdir((dir + "/out").c_str(), 0755);
  }
  void TearDown() override {
    if (!mounted.empty()) ::umount2(mounted.c_str(), MNT_DETACH);
    removeTree(dir);
  }

  // A plate of `w` x `h` with an object (a disc) and its front and back halves as mattes.
  void writeShot(int w, int h) {
    std::vector<int> plate, front, back;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const double dx = x - 0.5 * w, dy = y - 0.55 * h, r = 0.3 * h;
        const bool inside = dx * dx + dy * dy < r * r;
        plate.insert(plate.end(), {inside ? 210 : 40, inside ? 150 : 90, inside ? 60 : 170});
        front.push_back(inside && dy > 0 ? 255 : 0);
        back.push_back(inside ? 255 : 0);
      }
    }
    writePng(dir + "/plate.png", w, h, 3, plate);
    writePng(dir + "/fh.png", w, h, 1, front);
    writePng(dir + "/bh.png", w, h, 1, back);
  }

  // Starts `crackfx ARGS` in `dir` with stderr to dir/stderr.txt.
  pid_t start(const std::vector<std::string>& args) {
    pid_t pid = ::fork();
    if (pid == 0) {
      if (::chdir(dir.c_str()) != 0) ::_exit(127);
      ::unsetenv("OFX_PLUGIN_PATH");
      std::freopen("stderr.txt", "w", stderr);
      std::vector<char*> argv = {const_cast<char*>(CRACKFX_EXE)};
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(CRACKFX_EXE, argv.data());
      ::_exit(127);
    }
    return pid;
  }

  // Sends SIGTERM `after` seconds into the render; returns the seconds it took to end.
  double terminate(pid_t pid, double after, int* status) {
    std::this_thread::sleep_for(std::chrono::duration<double>(after));
    const auto sent = std::chrono::steady_clock::now();
    ::kill(pid, SIGTERM);
    ::waitpid(pid, status, 0);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  }

  void expectOnlyCompleteFrames(const std::string& folder) {
    for (const std::string& name : listDir(folder)) {
      EXPECT_NE(name[0], '.') << "a temporary file was left: " << name;
      ExrImage image;
      EXPECT_TRUE(readExr(folder + "/" + name, &image)) << name << " is not a complete EXR";
    }
  }

  // A tmpfs of `kilobytes` at dir/disk; fails the test, saying why, when it cannot be made.
  std::string mountSmallDisk(int kilobytes) {
    const std::string disk = dir + "/disk";
    ::mkdir(disk.c_str(), 0755);
    const std::string options = "size=" + std::to_string(kilobytes) + "k";
    if (::mount("tmpfs", disk.c_str(), "tmpfs", 0, options.c_str()) != 0) {
      ADD_FAILURE() << "cannot mount a " << kilobytes << " KB tmpfs at " << disk << " ("
                    << std::strerror(errno)
                    << "): this test needs root (or CAP_SYS_ADMIN) to fill a disk";
      return "";
    }
    mounted = disk;
    return disk;
  }

  std::string dir;
  std::string mounted;
};

TEST_F(FaultTest, SigtermEndsARenderWithinASecondWithAMessageAndNoPartialFrame) {
  writeShot(64, 48);
  pid_t pid = start({"render", "--plugin", kGain, "--clip", "Source=plate.png", "--set",
                     "delay=0.3", "--frames", "1-100", "--out", "out/g.####.exr"});
  // Once a frame is written (start-up takes its time on a busy machine), mid-frame.
  for (int i = 0; i < 300 && listDir(dir + "/out").empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  int status = 0;
  const double seconds = terminate(pid, 0.1, &status);
  EXPECT_LT(seconds, 1.0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  const std::string err = readFile(dir + "/stderr.txt");
  EXPECT_NE(err.find("crackfx: stopped by SIGTERM; the frame in progress was not written"),
            std::string::npos)
      << err;
  const std::vector<std::string> frames = listDir(dir + "/out");
  EXPECT_GE(frames.size(), 1u);  // some frames were written before
  EXPECT_LT(frames.size(), 100u);
  expectOnlyCompleteFrames(dir + "/out");
}

TEST_F(FaultTest, SigtermDuringTheEffectsSimulationEndsItWithinASecond) {
  if (!exists(std::string(CRACKFX_BUNDLE_DIR) + "/CrackFX.ofx.bundle")) {
    FAIL() << "no CrackFX.ofx.bundle in " << CRACKFX_BUNDLE_DIR << ": build it first";
  }
  writeShot(480, 270);
  // Frame 240 is 10 s in: 1800 pieces simulated from the release take many seconds.
  pid_t pid = start({"render", "--clip", "Source=plate.png", "--clip", "FrontMatte=fh.png",
                     "--clip", "BackMatte=bh.png", "--set", "frontCellCount=900", "--set",
                     "backCellCount=900", "--frames", "240", "--out", "out/c.####.exr"});
  int status = 0;
  const double seconds = terminate(pid, 2.0, &status);
  EXPECT_LT(seconds, 1.0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  EXPECT_NE(readFile(dir + "/stderr.txt").find("stopped by SIGTERM"), std::string::npos)
      << readFile(dir + "/stderr.txt");
  EXPECT_TRUE(listDir(dir + "/out").empty());
}

// A bake stopped mid-simulation says so and leaves the Cache Folder without the shot's file.
TEST_F(FaultTest, SigtermEndsABakeWithAMessageAndNoSimulationFile) {
  if (!exists(std::string(CRACKFX_BUNDLE_DIR) + "/CrackFX.ofx.bundle")) {
    FAIL() << "no CrackFX.ofx.bundle in " << CRACKFX_BUNDLE_DIR << ": build it first";
  }
  writeShot(480, 270);
  pid_t pid = start({"bake", "--clip", "Source=plate.png", "--clip", "FrontMatte=fh.png", "--clip",
                     "BackMatte=bh.png", "--set", "frontCellCount=900", "--set",
                     "backCellCount=900", "--set", "cacheFolder=cache"});
  int status = 0;
  const double seconds = terminate(pid, 2.0, &status);
  EXPECT_LT(seconds, 1.0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  EXPECT_NE(readFile(dir + "/stderr.txt")
                .find("crackfx: stopped by SIGTERM; the bake did not finish (its simulation file "
                      "is there whole or not at all)"),
            std::string::npos)
      << readFile(dir + "/stderr.txt");
  for (const std::string& name : listDir(dir + "/cache")) {
    EXPECT_EQ(name.find(".bin"), std::string::npos) << "a simulation file was left: " << name;
  }
}

// A plate whose frame needs more than the process may use is refused by the effect before its
// buffers are made, naming the frame's size and the memory (the limit here is set small).
TEST_F(FaultTest, AFrameTooBigForTheMemoryIsRefusedWithItsSize) {
  writeShot(2000, 1000);
  RunResult r = runCrackfx({"render", "--clip", "Source=plate.png", "--clip", "FrontMatte=fh.png",
                            "--clip", "BackMatte=bh.png", "--out", "out/big.exr"},
                           dir, {"CRACKFX_MEMORY_LIMIT=100M"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("the frame is 2000 x 1000 pixels and needs 122.1 MiB of memory, more than "
                       "the 100.0 MiB this process may use"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(listDir(dir + "/out").empty());
  r = runCrackfx({"render", "--clip", "Source=plate.png", "--clip", "FrontMatte=fh.png", "--clip",
                  "BackMatte=bh.png", "--set", "impact1Start=100", "--out", "out/big.exr"},
                 dir, {"CRACKFX_MEMORY_LIMIT=2G"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
}

// The refusal comes from the frame's size alone, before the host reads the plate's pixels: an
// EXR plate cut short after its header is never read (reading it fails, naming the cut).
TEST_F(FaultTest, AFrameTooBigForTheMemoryIsRefusedBeforeThePlateIsRead) {
  writeShot(2000, 1000);
  RunResult exr = runCrackfx(
      {"render", "--plugin", kGain, "--clip", "Source=plate.png", "--float", "--out", "whole.exr"},
      dir);
  ASSERT_EQ(exr.exitCode, 0) << exr.err;
  const std::string whole = readFile(dir + "/whole.exr");
  ASSERT_GT(whole.size(), 4000u);
  std::ofstream(dir + "/cut.exr", std::ios::binary) << whole.substr(0, 2000);
  const std::vector<std::string> render = {
      "render", "--clip",           "Source=cut.exr", "--clip",     "FrontMatte=fh.png",
      "--clip", "BackMatte=bh.png", "--out",          "out/big.exr"};
  RunResult r = runCrackfx(render, dir, {"CRACKFX_MEMORY_LIMIT=100M"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("the frame is 2000 x 1000 pixels and needs 122.1 MiB of memory"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("cut.exr"), std::string::npos) << r.err;
  r = runCrackfx(render, dir);
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("cannot read clip Source image 'cut.exr'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the file is corrupt or truncated"), std::string::npos) << r.err;
  EXPECT_TRUE(listDir(dir + "/out").empty());
}

// The frame is written into a disk with less room than it needs, at many fill levels: the
// write fails in the header, among the pixels, in the offset table or when the file closes.
TEST_F(FaultTest, AFullDiskLeavesNoPartialFrameAndNamesTheCause) {
  writeShot(256, 160);
  const std::string disk = mountSmallDisk(1024);
  ASSERT_FALSE(disk.empty());
  // The frame's size on a disk with room: float pixels of noise-free RGBA, ZIP compressed.
  RunResult whole = runCrackfx({"render", "--plugin", kGain, "--clip", "Source=plate.png",
                                "--float", "--out", disk + "/whole.exr"},
                               dir);
  ASSERT_EQ(whole.exitCode, 0) << whole.err;
  const std::size_t frameBytes = readFile(disk + "/whole.exr").size();
  ASSERT_GT(frameBytes, 1000u);
  std::remove((disk + "/whole.exr").c_str());
  int failures = 0;
  for (int step = 0; step < 12; ++step) {
    // Leave room for a share of the frame: from nothing to a few bytes short of it.
    const std::size_t room = step == 11 ? frameBytes - 16 : frameBytes * std::size_t(step) / 11;
    std::remove((disk + "/filler").c_str());
    {
      std::ofstream filler(disk + "/filler", std::ios::binary);
      std::vector<char> block(4096, 'x');
      struct statvfs info;
      ::statvfs(disk.c_str(), &info);
      std::size_t free = std::size_t(info.f_bavail) * info.f_frsize;
      while (free > room + 4096) {
        filler.write(block.data(), 4096);
        free -= 4096;
      }
      filler.write(block.data(), std::streamsize(free > room ? free - room : 0));
    }
    RunResult r = runCrackfx({"render", "--plugin", kGain, "--clip", "Source=plate.png", "--float",
                              "--out", disk + "/f.exr"},
                             dir);
    if (r.exitCode == 0) {  // it fitted after all (block rounding): it must be whole
      ExrImage image;
      EXPECT_TRUE(readExr(disk + "/f.exr", &image)) << "room " << room;
      std::remove((disk + "/f.exr").c_str());
      continue;
    }
    ++failures;
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("No space left on device; the disk is full: free space on it or write "
                         "elsewhere"),
              std::string::npos)
        << "room " << room << ": " << r.err;
    EXPECT_EQ(listDir(disk), std::vector<std::string>{"filler"}) << "room " << room;
  }
  EXPECT_GE(failures, 10);
}

}  // namespace
}  // namespace crackfx::test
