// The plug-in's simulation store: whole runs as files in the Cache Folder, written atomically,
// shared by processes (a farm's nodes): a second process reads the run the first one wrote and
// gets the same bits as one that simulates; two processes writing the same run at once are
// harmless. Processes are sim_store_child, a program of its own.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "crackfx/key.h"
#include "sim_fixtures.h"
#include "sim_store.h"
#include "simulation/sim_internal.h"

namespace crackfx::ofx {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("crackfx-simstore-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

TEST(SimStore, SavedBytesLoadBackAndNoTemporaryFileStays) {
  const TempDir dir;
  FolderStore store((dir.path / "new" / "folder").string());
  const std::vector<unsigned char> bytes = {1, 2, 3, 250, 0, 7};
  ASSERT_TRUE(store.save("run.bin", bytes).ok());
  std::vector<unsigned char> back;
  ASSERT_TRUE(store.load("run.bin", back));
  EXPECT_EQ(back, bytes);
  for (const auto& entry : fs::directory_iterator(dir.path / "new" / "folder")) {
    EXPECT_EQ(entry.path().filename(), "run.bin") << "no temporary file is left behind";
  }
  EXPECT_FALSE(store.load("other.bin", back));
  EXPECT_EQ(folderStore(""), nullptr);
}

// A save killed outright leaves its temporary file: the next save into the folder removes it
// once it is a day old, and leaves a live writer's (fresh) file and every file not of its form.
TEST(SimStore, ASaveRemovesTemporaryFilesADayOldAndNothingElse) {
  const TempDir dir;
  fs::create_directories(dir.path);
  const auto dayAndHourAgo = fs::file_time_type::clock::now() - std::chrono::hours(25);
  auto make = [&](const std::string& name, bool old) {
    std::ofstream(dir.path / name) << "partial";
    if (old) fs::last_write_time(dir.path / name, dayAndHourAgo);
  };
  make("killed.bin.tmp-0123456789abcdef", true);
  make("writing.bin.tmp-fedcba9876543210", false);
  make("notes.tmp-0123456789abcdef0", true);  // not 16 digits: not the store's
  make("notes.tmp-keep", true);
  make(".tmp-0123456789abcdef", true);  // no run's name before the mark
  make("kept.bin", true);
  FolderStore store(dir.path.string());
  ASSERT_TRUE(store.save("run.bin", {1, 2, 3}).ok());
  EXPECT_FALSE(fs::exists(dir.path / "killed.bin.tmp-0123456789abcdef"));
  for (const char* kept : {"writing.bin.tmp-fedcba9876543210", "notes.tmp-0123456789abcdef0",
                           "notes.tmp-keep", ".tmp-0123456789abcdef", "kept.bin", "run.bin"}) {
    EXPECT_TRUE(fs::exists(dir.path / kept)) << kept;
  }
}

TEST(SimStore, AFolderThatCannotBeMadeFailsNamingItAndWhy) {
  const TempDir dir;
  fs::create_directories(dir.path.parent_path());
  { std::ofstream(dir.path) << "a file where the folder should be"; }
  FolderStore store((dir.path / "sub").string());
  const Status s = store.save("run.bin", {1, 2, 3});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find((dir.path / "sub").string()), std::string::npos) << s.message();
  EXPECT_NE(s.message().find(std::strerror(ENOTDIR)), std::string::npos)
      << "the reason: " << s.message();
  fs::remove(dir.path);
}

TEST(SimStore, AFolderToKeepSimulationsInIsCheckedBeforeUse) {
  const TempDir dir;
  EXPECT_TRUE(checkCacheFolderWritable("").ok());
  EXPECT_TRUE(checkCacheFolderWritable((dir.path / "not" / "made" / "yet").string()).ok());
  fs::create_directories(dir.path);
  { std::ofstream(dir.path / "file") << "x"; }
  const Status s = checkCacheFolderWritable((dir.path / "file" / "cache").string());
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("'" + (dir.path / "file").string() + "' is a file, not a folder"),
            std::string::npos)
      << s.message();
}

struct ChildResult {
  std::uint64_t hash = 0;
  int runs = -1;
};

ChildResult runChild(const std::string& folder) {
  const std::string command = std::string(CRACKFX_SIM_STORE_CHILD) + " '" + folder + "' 2>&1";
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

TEST(SimStore, AnotherProcessGetsTheSameBitsSimulatingOrReadingTheFile) {
  const TempDir dir;
  const fixtures::FallingScene scene = fixtures::fallingScene(6, 5, 0.3);
  std::vector<Pose> poses;
  ASSERT_TRUE(acquireTimeline(scene.fragments, scene.schedule, defaultSimParams())
                  ->posesAt(3.0, poses)
                  .ok());
  KeyBuilder mine;
  mine.addBytes(poses.data(), poses.size() * sizeof(Pose));
  const ChildResult fresh = runChild("");
  EXPECT_EQ(fresh.runs, 1);
  EXPECT_EQ(fresh.hash, mine.value());
  // Two processes writing the same file at once, then one reading it.
  ChildResult a, b;
  std::thread ta([&] { a = runChild(dir.path.string()); });
  std::thread tb([&] { b = runChild(dir.path.string()); });
  ta.join();
  tb.join();
  EXPECT_EQ(a.hash, mine.value());
  EXPECT_EQ(b.hash, mine.value());
  const ChildResult reader = runChild(dir.path.string());
  EXPECT_EQ(reader.runs, 0);
  EXPECT_EQ(reader.hash, mine.value());
}

}  // namespace
}  // namespace crackfx::ofx
