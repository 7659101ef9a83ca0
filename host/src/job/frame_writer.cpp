#include "job/frame_writer.h"

#include <algorithm>

namespace crackfx::job {

FrameWriter::FrameWriter(int maxPending)
    : maxPending_(std::size_t(std::max(1, maxPending))), thread_([this] { run(); }) {}

FrameWriter::~FrameWriter() {
  finish();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

Status FrameWriter::submit(Write write) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return !failure_.ok() || queue_.size() < maxPending_; });
  if (!failure_.ok()) return failure_;
  queue_.push_back(std::move(write));
  lock.unlock();
  changed_.notify_all();
  return Status::success();
}

Status FrameWriter::finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return queue_.empty(); });
  return failure_;
}

void FrameWriter::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping, and nothing left
    Write write = std::move(queue_.front());
    // After a failure the queued writes are dropped: the sequence stops at the failed frame.
    if (failure_.ok()) {
      lock.unlock();
      Status status = write();
      write = nullptr;  // the frame's pixels are freed before the next write is taken
      lock.lock();
      if (failure_.ok() && !status.ok()) failure_ = status;
    }
    queue_.pop_front();
    changed_.notify_all();
  }
}

}  // namespace crackfx::job
