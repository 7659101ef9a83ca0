// The writer thread of a render: writes in order, a bounded queue, and a failure that stops it.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "job/frame_writer.h"

namespace crackfx::job {
namespace {

TEST(FrameWriterTest, WritesRunInTheOrderSubmittedAndAllHaveRunAfterFinish) {
  std::vector<int> order;  // touched by the writer thread only, read after finish()
  FrameWriter writer(3);
  for (int i = 0; i < 20; ++i) {
    ASSERT_TRUE(writer
                    .submit([&order, i] {
                      order.push_back(i);
                      return Status::success();
                    })
                    .ok());
  }
  ASSERT_TRUE(writer.finish().ok());
  std::vector<int> expected(20);
  for (int i = 0; i < 20; ++i) expected[std::size_t(i)] = i;
  EXPECT_EQ(order, expected);
}

TEST(FrameWriterTest, SubmitWaitsWhileTheQueueIsFull) {
  FrameWriter writer(1);
  std::atomic<bool> released{false};
  std::atomic<bool> open{false};
  ASSERT_TRUE(writer
                  .submit([&] {
                    while (!open.load()) std::this_thread::yield();
                    return Status::success();
                  })
                  .ok());
  std::thread opener([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    released.store(true);
    open.store(true);
  });
  // One write unfinished with room for one: this submit can only return once it is written.
  ASSERT_TRUE(writer.submit([] { return Status::success(); }).ok());
  EXPECT_TRUE(released.load());
  opener.join();
  EXPECT_TRUE(writer.finish().ok());
}

TEST(FrameWriterTest, AFailedWriteStopsTheWritesAfterItAndIsReturned) {
  FrameWriter writer(4);
  std::atomic<int> ran{0};
  std::atomic<bool> open{false};
  // The first write waits until the rest are queued, so that they are queued behind a failure.
  ASSERT_TRUE(writer
                  .submit([&] {
                    while (!open.load()) std::this_thread::yield();
                    ++ran;
                    return Status::error("cannot write 'f.0001.exr': disk full");
                  })
                  .ok());
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(writer
                    .submit([&] {
                      ++ran;
                      return Status::success();
                    })
                    .ok());
  }
  open.store(true);
  Status status = writer.finish();
  EXPECT_EQ(status.message(), "cannot write 'f.0001.exr': disk full");
  EXPECT_EQ(ran.load(), 1);
  status = writer.submit([&] {
    ++ran;
    return Status::success();
  });
  EXPECT_EQ(status.message(), "cannot write 'f.0001.exr': disk full");
  EXPECT_TRUE(writer.finish().message() == status.message());
  EXPECT_EQ(ran.load(), 1);
}

TEST(FrameWriterTest, TheDestructorFinishesTheQueuedWrites) {
  std::atomic<int> ran{0};
  {
    FrameWriter writer(2);
    for (int i = 0; i < 5; ++i) {
      ASSERT_TRUE(writer
                      .submit([&] {
                        std::this_thread::sleep_for(std::chrono::milliseconds(5));
                        ++ran;
                        return Status::success();
                      })
                      .ok());
    }
  }
  EXPECT_EQ(ran.load(), 5);
}

}  // namespace
}  // namespace crackfx::job
