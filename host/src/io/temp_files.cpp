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

extern "C" void removeTempFilesAndDie(int signal) {
  for (int i = 0; i < kSlots; ++i) {
    if (gUsed[i].load()) ::unlink(gPaths[i]);
  }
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
