// Frames written on a thread of their own while the next frame renders: a render loop hands
// each rendered frame's write to `submit` and goes on rendering, so a sequence takes about the
// longer of its render and write times instead of their sum. Writes run one at a time, in the
// order submitted; after a failed one nothing more is written.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

#include "crackfx/status.h"

namespace crackfx::job {

class FrameWriter {
 public:
  // What writes one frame; it owns (or shares) the pixels it writes.
  using Write = std::function<Status()>;

  // `maxPending`: how many submitted writes may be unfinished, the one being written included
  // (at least 1). A render loop then holds `maxPending` frames besides the one it renders.
  explicit FrameWriter(int maxPending = 1);
  ~FrameWriter();  // finishes the queued writes
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Queues `write`, waiting while `maxPending` writes are unfinished. Returns the failure of an
  // earlier write, if one failed (then `write` is dropped), else success.
  Status submit(Write write);

  // Waits until every queued write has run; returns the first failure, or success.
  Status finish();

 private:
  void run();

  const std::size_t maxPending_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Write> queue_;  // front() is the one being written: it leaves when written
  bool stopping_ = false;
  Status failure_;
  std::thread thread_;
};

}  // namespace crackfx::job
