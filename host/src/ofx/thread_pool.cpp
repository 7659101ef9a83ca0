#include "ofx/thread_pool.h"

namespace crackfx::host {
namespace {
thread_local bool tInItem = false;
thread_local unsigned tIndex = 0;
}  // namespace

ThreadPool::ThreadPool(int threads) {
  if (threads < 1) threads = 1;
  for (int i = 0; i < threads; ++i) workers_.emplace_back([this] { workerLoop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& worker : workers_) worker.join();
}

bool ThreadPool::currentIndex(unsigned* index) {
  if (!tInItem) return false;
  *index = tIndex;
  return true;
}

void ThreadPool::run(const std::function<void(unsigned)>& fn, unsigned count) {
  if (count == 0) return;
  std::unique_lock<std::mutex> lock(mutex_);
  job_ = &fn;
  count_ = count;
  next_ = 0;
  finished_ = 0;
  ++generation_;
  wake_.notify_all();
  done_.wait(lock, [&] { return finished_ == count_; });
  job_ = nullptr;
}

void ThreadPool::workerLoop() {
  unsigned long seen = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] { return stopping_ || (generation_ != seen && job_ && next_ < count_); });
    if (stopping_) return;
    // Take items until none are left in this run.
    while (job_ && next_ < count_) {
      unsigned index = next_++;
      const auto* job = job_;
      lock.unlock();
      tInItem = true;
      tIndex = index;
      (*job)(index);
      tInItem = false;
      lock.lock();
      if (++finished_ == count_) done_.notify_all();
    }
    seen = generation_;
  }
}

}  // namespace crackfx::host
