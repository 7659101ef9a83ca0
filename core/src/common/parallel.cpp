#include "crackfx/parallel.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <map>
#include <memory>
#include <mutex>

#include "common/task_arenas.h"

namespace crackfx {

tbb::task_arena& sharedArena(int concurrency) {
  static std::mutex mutex;
  // Never destroyed: renders may run while the process exits.
  static auto* arenas = new std::map<int, std::unique_ptr<tbb::task_arena>>();
  std::lock_guard<std::mutex> lock(mutex);
  std::unique_ptr<tbb::task_arena>& arena = (*arenas)[concurrency];
  if (!arena) arena = std::make_unique<tbb::task_arena>(concurrency);
  return *arena;
}

void parallelFor(int count, int threads, const std::function<void(int)>& fn) {
  if (count <= 0) return;
  if (threads <= 1 || count == 1) {
    for (int i = 0; i < count; ++i) fn(i);
    return;
  }
  sharedArena(threads).execute([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, count), [&](const tbb::blocked_range<int>& r) {
      for (int i = r.begin(); i != r.end(); ++i) fn(i);
    });
  });
}

}  // namespace crackfx
