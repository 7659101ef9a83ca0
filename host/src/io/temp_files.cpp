#include "io/temp_files.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>
#include <mutex>

namespace crackfx::io {
namespace {

// Fixed storage: a signal handler may only touch memory that is never reallocated.
constexpr int kSlots = 32;
constexpr std::size_t kPathMax = 4096;
char gPaths[kSlots][kPathMax];
std::atomic<bool> gUsed[kSlots];
std::mutex gRegisterMutex;

// One line on stderr (write(2) is async-signal-safe), so a farm log says why the render ended.
void sayWhy(int signal) {
  static const char kTerm[] =
      "crackfx: stopped by SIGTERM; the frame in progress was not "
      "written (frames already written are complete)\n";
  static const char kInt[] =
      "crackfx: stopped by SIGINT; the frame in progress was not "
      "written (frames already written are complete)\n";
  static const char kHup[] =
      "crackfx: stopped by SIGHUP; the frame in progress was not "
      "written (frames already written are complete)\n";
  const char* text = signal == SIGTERM ? kTerm : signal == SIGINT ? kInt : kHup;
  const std::size_t size = signal == SIGTERM  ? sizeof kTerm
                           : signal == SIGINT ? sizeof kInt
                                              : sizeof kHup;
  [[maybe_unused]] ssize_t ignored = ::write(2, text, size - 1);
}

extern "C" void removeTempFilesAndDie(int signal) {
  for (int i = 0; i < kSlots; ++i) {
    if (gUsed[i].load()) ::unlink(gPaths[i]);
  }
  sayWhy(signal);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

}  // namespace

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

}  // namespace crackfx::io
