// The worker threads behind the OFX multithread suite. run(fn, n) calls fn(i) for every i in
// [0, n) on the pool's threads and waits; the calling thread only waits.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace crackfx::host {

class ThreadPool {
 public:
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return int(workers_.size()); }
  // Runs the items; returns when all are done. One run at a time (callers serialise).
  void run(const std::function<void(unsigned index)>& fn, unsigned count);

  // On a pool thread during run(): the item index being run; false elsewhere.
  static bool currentIndex(unsigned* index);

 private:
  void workerLoop();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(unsigned)>* job_ = nullptr;
  unsigned count_ = 0;
  unsigned next_ = 0;
  unsigned finished_ = 0;
  unsigned long generation_ = 0;
  bool stopping_ = false;
};

}  // namespace crackfx::host
