// Temporary files of killed renders: their names say who wrote them, and the next render into the
// folder removes those of processes that no longer run on this host, and only those.
#include <gtest/gtest.h>
#include <pwd.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "io/temp_files.h"

namespace crackfx::io {
namespace {

class TempFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/crackfx_temp_XXXXXX";
    ASSERT_NE(::mkdtemp(pattern), nullptr);
    dir = pattern;
  }
  void TearDown() override { std::system(("rm -rf '" + dir + "'").c_str()); }

  std::string touch(const std::string& name) {
    std::ofstream(dir + "/" + name) << "x";
    return name;
  }
  bool exists(const std::string& name) const {
    struct stat st;
    return ::stat((dir + "/" + name).c_str(), &st) == 0;
  }
  static std::string nameOf(const std::string& path) { return path.substr(path.rfind('/') + 1); }

  // A temporary file name as `owner` would write it for NAME.
  static std::string nameFor(const std::string& name, const TempFileOwner& owner) {
    return "." + name + ".tmp-" + std::to_string(owner.pid) + "-" + std::to_string(owner.start) +
           "@" + owner.host;
  }

  TempFileOwner me() const {
    TempFileOwner owner;
    EXPECT_TRUE(parseTempFileName(nameOf(tempPathFor(dir + "/x.exr")), &owner));
    return owner;
  }

  std::string dir;
};

// A child process that sleeps until `release` kills and reaps it.
struct Child {
  pid_t pid = -1;
  void start(uid_t uid = ::getuid()) {
    pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      if (uid != ::getuid() && ::setuid(uid) != 0) ::_exit(2);
      for (;;) ::pause();
    }
  }
  void release() {
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
  }
};

// The start time /proc gives for `pid` (field 22).
unsigned long long startOf(pid_t pid) {
  std::ifstream file("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(file, line);
  std::string rest = line.substr(line.rfind(')') + 2);
  std::vector<std::string> fields;
  std::size_t at = 0;
  while (at < rest.size()) {
    std::size_t space = rest.find(' ', at);
    if (space == std::string::npos) space = rest.size();
    fields.push_back(rest.substr(at, space - at));
    at = space + 1;
  }
  return std::strtoull(fields.at(19).c_str(), nullptr, 10);  // field 22 = the 20th after ')'
}

TEST_F(TempFilesTest, TheNameSaysWhichProcessOnWhichHostWroteIt) {
  const std::string temp = tempPathFor(dir + "/f.0111.exr");
  EXPECT_EQ(temp.rfind(dir + "/.f.0111.exr.tmp-", 0), 0u) << temp;
  TempFileOwner owner;
  ASSERT_TRUE(parseTempFileName(nameOf(temp), &owner)) << temp;
  EXPECT_EQ(owner.pid, long(::getpid()));
  EXPECT_EQ(owner.start, startOf(::getpid()));
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  EXPECT_EQ(owner.host, host);
  EXPECT_TRUE(tempFileOwnerRuns(owner));
  EXPECT_EQ(tempPathFor("f.exr").rfind(".f.exr.tmp-", 0), 0u);  // no folder: the current one
}

TEST_F(TempFilesTest, OnlyNamesOfTheTemporaryFormAreTakenForTemporaryFiles) {
  TempFileOwner owner;
  for (const char* name : {"f.0001.exr", ".f.0001.exr.tmp1234", ".f.exr.tmp-12-34", ".tmp-12-34@h",
                           ".f.exr.tmp-x-34@h", ".f.exr.tmp-12-3y@h", ".f.exr.tmp-12-34@",
                           "f.exr.tmp-12-34@h", ".f.exr.tmp--34@h"}) {
    EXPECT_FALSE(parseTempFileName(name, &owner)) << name;
  }
  ASSERT_TRUE(parseTempFileName(".shot@v2.0001.exr.tmp-12-34@node-3.farm", &owner));
  EXPECT_EQ(owner.host, "node-3.farm");
  EXPECT_EQ(owner.pid, 12);
  EXPECT_EQ(owner.start, 34u);
}

TEST_F(TempFilesTest, FilesOfDeadProcessesAreRemovedAndAllOthersStay) {
  const TempFileOwner self = me();
  Child child;
  child.start();
  TempFileOwner dead = self;
  dead.pid = child.pid;
  dead.start = startOf(child.pid);
  Child running;
  running.start();
  TempFileOwner live = self;
  live.pid = running.pid;
  live.start = startOf(running.pid);
  child.release();  // now dead, its PID free

  TempFileOwner reused = self;  // this process's PID, but another process's start time
  reused.start = self.start + 1;
  TempFileOwner elsewhere = dead;  // a dead PID here, but on another host: nothing to tell
  elsewhere.host = "another-host";

  const std::string deadFile = touch(nameFor("f.0001.exr", dead));
  const std::string reusedFile = touch(nameFor("f.0002.exr", reused));
  const std::string liveFile = touch(nameFor("f.0003.exr", live));
  const std::string ownFile = touch(nameOf(tempPathFor(dir + "/f.0004.exr")));
  const std::string otherHostFile = touch(nameFor("f.0005.exr", elsewhere));
  const std::string frame = touch("f.0001.exr");
  const std::string oldForm = touch(".f.0006.exr.tmp" + std::to_string(child.pid));

  EXPECT_FALSE(tempFileOwnerRuns(dead));
  EXPECT_FALSE(tempFileOwnerRuns(reused));
  EXPECT_TRUE(tempFileOwnerRuns(live));
  EXPECT_TRUE(tempFileOwnerRuns(elsewhere));

  std::vector<std::string> removed;
  removeDeadTempFiles(dir, &removed);
  std::sort(removed.begin(), removed.end());
  std::vector<std::string> expected = {deadFile, reusedFile};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(removed, expected);
  EXPECT_FALSE(exists(deadFile));
  EXPECT_FALSE(exists(reusedFile));
  for (const auto& kept : {liveFile, ownFile, otherHostFile, frame, oldForm}) {
    EXPECT_TRUE(exists(kept)) << kept;
  }
  running.release();
  removed.clear();
  removeDeadTempFiles(dir, &removed);
  EXPECT_EQ(removed, std::vector<std::string>{liveFile});
}

TEST_F(TempFilesTest, ALiveProcessOfAnotherUserKeepsItsFile) {
  if (::getuid() != 0) GTEST_SKIP() << "needs root to start a process as another user";
  const passwd* nobody = ::getpwnam("nobody");
  ASSERT_NE(nobody, nullptr);
  Child other;
  other.start(nobody->pw_uid);
  TempFileOwner owner = me();
  owner.pid = other.pid;
  owner.start = startOf(other.pid);
  const std::string file = touch(nameFor("f.0001.exr", owner));
  std::vector<std::string> removed;
  removeDeadTempFiles(dir, &removed);
  EXPECT_TRUE(removed.empty());
  EXPECT_TRUE(exists(file));
  other.release();
  removeDeadTempFiles(dir, &removed);
  EXPECT_EQ(removed, std::vector<std::string>{file});
}

}  // namespace
}  // namespace crackfx::io
