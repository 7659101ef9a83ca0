// The multithread, memory, message and time line suites as plug-ins call them.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <mutex>
#include <set>
#include <thread>

#include "ofx/host.h"
#include "ofx/suites.h"

namespace crackfx::host {
namespace {

class RecordingUi : public HostUi {
 public:
  void message(const std::string& source, const std::string& type,
               const std::string& text) override {
    std::lock_guard<std::mutex> lock(mutex);
    messages.push_back(type + " " + text);
  }
  std::mutex mutex;
  std::vector<std::string> messages;
};

struct Seen {
  std::mutex mutex;
  std::set<unsigned> indices;
  std::set<std::thread::id> threads;
  std::atomic<int> spawned{0};
  std::atomic<int> nested{0};
  unsigned max = 0;
};

void record(unsigned index, unsigned max, void* arg) {
  auto* seen = static_cast<Seen*>(arg);
  const OfxMultiThreadSuiteV1* mt = multiThreadSuiteV1();
  unsigned reported = 99;
  mt->multiThreadIndex(&reported);
  seen->spawned += mt->multiThreadIsSpawnedThread();
  // Not re-entrant: a nested call fails (OFX: kOfxStatErrExists).
  if (mt->multiThread(record, 2, arg) == kOfxStatErrExists) ++seen->nested;
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // let every worker take a share
  std::lock_guard<std::mutex> lock(seen->mutex);
  EXPECT_EQ(reported, index);
  seen->indices.insert(index);
  seen->threads.insert(std::this_thread::get_id());
  seen->max = max;
}

TEST(MultiThreadSuite, RunsEveryIndexOnThePoolThreads) {
  RecordingUi ui;
  HostRuntime host(&ui, 3);
  const OfxMultiThreadSuiteV1* mt = multiThreadSuiteV1();
  unsigned cpus = 0;
  ASSERT_EQ(mt->multiThreadNumCPUs(&cpus), kOfxStatOK);
  EXPECT_EQ(cpus, 3u);
  EXPECT_EQ(mt->multiThreadIsSpawnedThread(), 0);
  unsigned index = 7;
  mt->multiThreadIndex(&index);
  EXPECT_EQ(index, 0u);
  Seen seen;
  ASSERT_EQ(mt->multiThread(record, 6, &seen), kOfxStatOK);
  EXPECT_EQ(seen.indices, (std::set<unsigned>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(seen.max, 6u);
  EXPECT_EQ(seen.spawned.load(), 6);
  EXPECT_EQ(seen.nested.load(), 6);
  // Items spread over the pool's threads (all three, unless the machine starves one).
  EXPECT_GE(seen.threads.size(), 2u);
  EXPECT_LE(seen.threads.size(), 3u);
  EXPECT_EQ(seen.threads.count(std::this_thread::get_id()), 0u);
}

TEST(MultiThreadSuite, MutexesCountLocksAndTryLockDoesNotWait) {
  RecordingUi ui;
  HostRuntime host(&ui, 2);
  const OfxMultiThreadSuiteV1* mt = multiThreadSuiteV1();
  OfxMutexHandle mutex = nullptr;
  ASSERT_EQ(mt->mutexCreate(&mutex, 0), kOfxStatOK);
  ASSERT_EQ(mt->mutexLock(mutex), kOfxStatOK);
  ASSERT_EQ(mt->mutexLock(mutex), kOfxStatOK);  // the owner may lock again
  std::atomic<int> other{-1};
  std::thread([&] { other = mt->mutexTryLock(mutex); }).join();
  EXPECT_EQ(other.load(), kOfxStatFailed);
  mt->mutexUnLock(mutex);
  std::thread([&] { other = mt->mutexTryLock(mutex); }).join();
  EXPECT_EQ(other.load(), kOfxStatFailed);  // still held once
  mt->mutexUnLock(mutex);
  std::thread([&] {
    other = mt->mutexTryLock(mutex);
    mt->mutexUnLock(mutex);
  }).join();
  EXPECT_EQ(other.load(), kOfxStatOK);
  EXPECT_EQ(mt->mutexUnLock(mutex), kOfxStatErrBadHandle);  // not held
  EXPECT_EQ(mt->mutexDestroy(mutex), kOfxStatOK);

  // Counting under contention: every increment happens under the lock.
  ASSERT_EQ(mt->mutexCreate(&mutex, 0), kOfxStatOK);
  int counter = 0;
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 1000; ++i) {
        mt->mutexLock(mutex);
        ++counter;
        mt->mutexUnLock(mutex);
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(counter, 4000);
  mt->mutexDestroy(mutex);
}

TEST(MemorySuite, AllocatesAlignedBlocks) {
  const OfxMemorySuiteV1* memory = memorySuiteV1();
  void* block = nullptr;
  ASSERT_EQ(memory->memoryAlloc(nullptr, 1000, &block), kOfxStatOK);
  ASSERT_NE(block, nullptr);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(block) % 16, 0u);
  static_cast<char*>(block)[999] = 1;
  EXPECT_EQ(memory->memoryFree(block), kOfxStatOK);
  const OfxImageEffectSuiteV1* effect = imageEffectSuiteV1();
  OfxImageMemoryHandle handle = nullptr;
  ASSERT_EQ(effect->imageMemoryAlloc(nullptr, 64, &handle), kOfxStatOK);
  void* data = nullptr;
  ASSERT_EQ(effect->imageMemoryLock(handle, &data), kOfxStatOK);
  EXPECT_NE(data, nullptr);
  EXPECT_EQ(effect->imageMemoryUnlock(handle), kOfxStatOK);
  EXPECT_EQ(effect->imageMemoryFree(handle), kOfxStatOK);
}

TEST(MessageSuite, ShowsMessagesAndAnswersQuestionsNo) {
  RecordingUi ui;
  HostRuntime host(&ui, 1);
  const OfxMessageSuiteV2* message = messageSuiteV2();
  EXPECT_EQ(message->message(nullptr, kOfxMessageWarning, "", "%d pieces %s", 3, "left"),
            kOfxStatOK);
  EXPECT_EQ(message->message(nullptr, kOfxMessageQuestion, "", "Continue?"), kOfxStatReplyNo);
  ASSERT_GE(ui.messages.size(), 1u);
  EXPECT_EQ(ui.messages[0], std::string(kOfxMessageWarning) + " 3 pieces left");
  // Errors without an instance are held for the action's result (load, describe).
  message->message(nullptr, kOfxMessageError, "", "broken %s", "thing");
  EXPECT_EQ(host.takeLastError(), "broken thing");
  // Persistent messages need an instance.
  EXPECT_EQ(message->setPersistentMessage(nullptr, kOfxMessageError, "", "x"),
            kOfxStatErrBadHandle);
  EXPECT_EQ(message->clearPersistentMessage(nullptr), kOfxStatErrBadHandle);
}

TEST(ProgressAndTimeLine, NeedAnInstance) {
  RecordingUi ui;
  HostRuntime host(&ui, 1);
  double t = 0;
  EXPECT_EQ(progressSuiteV1()->progressStart(nullptr, "x"), kOfxStatErrBadHandle);
  EXPECT_EQ(timeLineSuiteV1()->getTime(nullptr, &t), kOfxStatErrBadHandle);
}

}  // namespace
}  // namespace crackfx::host
