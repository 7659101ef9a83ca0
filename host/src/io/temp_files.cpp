#include "io/temp_files.h"

#include <dirent.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>

namespace crackfx::io {
namespace {

// Fixed storage: a signal handler may only touch memory that is never reallocated.
constexpr int kSlots = 32;
constexpr std::size_t kPathMax = 4096;
char gPaths[kSlots][kPathMax];
std::atomic<bool> gUsed[kSlots];
std::mutex gRegisterMutex;

// What a stop leaves, said after the signal's name (setStopNote).
std::atomic<const char*> gStopNote{
    "the frame in progress was not written (frames already written are complete)"};

// Appends `text` to `line` at `*size`, as far as it fits.
void append(char* line, std::size_t capacity, std::size_t* size, const char* text) {
  while (*text != '\0' && *size + 1 < capacity) line[(*size)++] = *text++;
}

// One line on stderr (write(2) is async-signal-safe), so a farm log says why the process ended.
void sayWhy(int signal) {
  char line[512];
  std::size_t size = 0;
  append(line, sizeof line, &size, "crackfx: stopped by ");
  append(line, sizeof line, &size,
         signal == SIGTERM  ? "SIGTERM"
         : signal == SIGINT ? "SIGINT"
                            : "SIGHUP");
  append(line, sizeof line, &size, "; ");
  append(line, sizeof line, &size, gStopNote.load());
  line[size++] = '\n';
  [[maybe_unused]] ssize_t ignored = ::write(2, line, size);
}

extern "C" void removeTempFilesAndDie(int signal) {
  for (int i = 0; i < kSlots; ++i) {
    if (gUsed[i].load()) ::unlink(gPaths[i]);
  }
  sayWhy(signal);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

constexpr const char* kTempMark = ".tmp-";

// The host name as it goes into a file name: characters other than letters, digits, '.', '-'
// and '_' become '_' (so '@' and '/' never appear in it).
std::string thisHost() {
  char name[256] = {0};
  if (::gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "localhost";
  std::string host = name;
  for (char& c : host) {
    const bool plain =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_';
    if (!plain) c = '_';
  }
  return host;
}

// Field 22 of /proc/PID/stat (start time, clock ticks after boot); false when it cannot be read.
// The command name (field 2) is in parentheses and may hold spaces: fields count from the last ')'.
bool processStart(long pid, unsigned long long* start) {
  std::ifstream file("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!file || !std::getline(file, line)) return false;
  const auto close = line.rfind(')');
  if (close == std::string::npos) return false;
  std::istringstream fields(line.substr(close + 1));
  std::string field;
  for (int i = 3; i <= 22; ++i) {
    if (!(fields >> field)) return false;
  }
  char* end = nullptr;
  *start = std::strtoull(field.c_str(), &end, 10);
  return end != field.c_str() && *end == '\0';
}

unsigned long long thisProcessStart() {
  static const unsigned long long start = [] {
    unsigned long long value = 0;
    return processStart(long(::getpid()), &value) ? value : 0ull;
  }();
  return start;
}

bool allDigits(const std::string& text) {
  if (text.empty()) return false;
  for (char c : text) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

}  // namespace

void setStopNote(const char* note) {
  gStopNote.store(note);
}

void installTempFileCleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int signal : {SIGINT, SIGTERM, SIGHUP}) std::signal(signal, removeTempFilesAndDie);
  });
}

int registerTempFile(const std::string& path) {
  if (path.size() + 1 > kPathMax) return -1;
  std::lock_guard<std::mutex> lock(gRegisterMutex);
  for (int i = 0; i < kSlots; ++i) {
    if (!gUsed[i].load()) {
      std::memcpy(gPaths[i], path.c_str(), path.size() + 1);
      gUsed[i].store(true);
      return i;
    }
  }
  return -1;
}

void unregisterTempFile(int slot) {
  if (slot < 0 || slot >= kSlots) return;
  std::lock_guard<std::mutex> lock(gRegisterMutex);
  gUsed[slot].store(false);
}

std::string tempPathFor(const std::string& path) {
  static const std::string host = thisHost();
  const auto slash = path.rfind('/');
  const std::string folder = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return folder + "." + name + kTempMark + std::to_string(::getpid()) + "-" +
         std::to_string(thisProcessStart()) + "@" + host;
}

bool parseTempFileName(const std::string& name, TempFileOwner* owner) {
  // ".NAME.tmp-PID-START@HOST": the host is after the last '@' (a host name has none), the two
  // numbers before it, then the mark.
  if (name.size() < 2 || name[0] != '.') return false;
  const auto at = name.rfind('@');
  if (at == std::string::npos || at + 1 == name.size()) return false;
  const auto startDash = name.rfind('-', at);
  if (startDash == std::string::npos) return false;
  const auto pidDash = name.rfind('-', startDash - 1);
  const std::size_t markLength = std::strlen(kTempMark);
  // The mark ends at pidDash, after a NAME of at least one character (name[0] is the '.').
  if (pidDash == std::string::npos || pidDash + 1 < markLength + 2) return false;
  if (name.compare(pidDash + 1 - markLength, markLength, kTempMark) != 0) return false;
  const std::string pid = name.substr(pidDash + 1, startDash - pidDash - 1);
  const std::string start = name.substr(startDash + 1, at - startDash - 1);
  if (!allDigits(pid) || !allDigits(start) || pid.size() > 9 || start.size() > 19) return false;
  owner->host = name.substr(at + 1);
  owner->pid = std::strtol(pid.c_str(), nullptr, 10);
  owner->start = std::strtoull(start.c_str(), nullptr, 10);
  return owner->pid > 0;
}

bool tempFileOwnerRuns(const TempFileOwner& owner) {
  static const std::string host = thisHost();
  if (owner.host != host) return true;
  unsigned long long start = 0;
  if (processStart(owner.pid, &start)) return start == owner.start;
  // No readable /proc entry: ask the kernel whether the PID exists at all (EPERM: it does, as
  // another user's process that /proc hides).
  if (::kill(pid_t(owner.pid), 0) == 0) return true;
  return errno != ESRCH;
}

void removeDeadTempFiles(const std::string& folder, std::vector<std::string>* removed) {
  DIR* dir = ::opendir(folder.empty() ? "." : folder.c_str());
  if (dir == nullptr) return;
  std::vector<std::string> dead;
  while (const dirent* entry = ::readdir(dir)) {
    const std::string name = entry->d_name;
    TempFileOwner owner;
    if (parseTempFileName(name, &owner) && !tempFileOwnerRuns(owner)) dead.push_back(name);
  }
  ::closedir(dir);
  for (const std::string& name : dead) {
    const std::string path = (folder.empty() ? std::string(".") : folder) + "/" + name;
    if (::unlink(path.c_str()) == 0 && removed != nullptr) removed->push_back(name);
  }
}

}  // namespace crackfx::io
