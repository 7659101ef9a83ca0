// The multithread suite: multiThread runs on the host's thread pool (--threads), mutexes are
// counting (recursive) locks.
#include <condition_variable>
#include <mutex>
#include <thread>

#include "ofx/host.h"
#include "ofx/suites.h"

struct OfxMutex {
  static constexpr unsigned kMagic = 0x0f5e3a7e;
  unsigned magic = kMagic;
  std::mutex mutex;
  std::condition_variable freed;
  std::thread::id owner;
  int count = 0;
};

namespace crackfx::host {
namespace {

OfxMutex* mutexOf(OfxMutexHandle handle) {
  return handle && handle->magic == OfxMutex::kMagic ? handle : nullptr;
}

OfxStatus multiThread(OfxThreadFunctionV1 func, unsigned int nThreads, void* customArg) {
  HostRuntime* host = HostRuntime::current();
  if (!func || !host) return kOfxStatFailed;
  unsigned index = 0;
  if (ThreadPool::currentIndex(&index)) return kOfxStatErrExists;  // not re-entrant (spec)
  if (nThreads == 0) return kOfxStatOK;
  std::lock_guard<std::mutex> lock(host->poolMutex());
  std::function<void(unsigned)> item = [&](unsigned i) { func(i, nThreads, customArg); };
  host->pool().run(item, nThreads);
  return kOfxStatOK;
}

OfxStatus multiThreadNumCPUs(unsigned int* nCPUs) {
  HostRuntime* host = HostRuntime::current();
  if (!nCPUs) return kOfxStatFailed;
  *nCPUs = host ? unsigned(host->threads()) : 1u;
  return kOfxStatOK;
}

OfxStatus multiThreadIndex(unsigned int* threadIndex) {
  if (!threadIndex) return kOfxStatFailed;
  if (!ThreadPool::currentIndex(threadIndex)) *threadIndex = 0;
  return kOfxStatOK;
}

int multiThreadIsSpawnedThread() {
  unsigned index = 0;
  return ThreadPool::currentIndex(&index) ? 1 : 0;
}

OfxStatus mutexCreate(OfxMutexHandle* mutex, int lockCount) {
  if (!mutex) return kOfxStatFailed;
  auto* m = new (std::nothrow) OfxMutex();
  if (!m) return kOfxStatErrMemory;
  if (lockCount > 0) {
    m->owner = std::this_thread::get_id();
    m->count = lockCount;
  }
  *mutex = m;
  return kOfxStatOK;
}

OfxStatus mutexDestroy(const OfxMutexHandle handle) {
  OfxMutex* m = mutexOf(handle);
  if (!m) return kOfxStatErrBadHandle;
  m->magic = 0;
  delete m;
  return kOfxStatOK;
}

OfxStatus mutexLock(const OfxMutexHandle handle) {
  OfxMutex* m = mutexOf(handle);
  if (!m) return kOfxStatErrBadHandle;
  std::unique_lock<std::mutex> lock(m->mutex);
  auto self = std::this_thread::get_id();
  m->freed.wait(lock, [&] { return m->count == 0 || m->owner == self; });
  m->owner = self;
  ++m->count;
  return kOfxStatOK;
}

OfxStatus mutexUnLock(const OfxMutexHandle handle) {
  OfxMutex* m = mutexOf(handle);
  if (!m) return kOfxStatErrBadHandle;
  std::unique_lock<std::mutex> lock(m->mutex);
  if (m->count == 0 || m->owner != std::this_thread::get_id()) return kOfxStatErrBadHandle;
  if (--m->count == 0) {
    m->owner = std::thread::id();
    lock.unlock();
    m->freed.notify_one();
  }
  return kOfxStatOK;
}

OfxStatus mutexTryLock(const OfxMutexHandle handle) {
  OfxMutex* m = mutexOf(handle);
  if (!m) return kOfxStatErrBadHandle;
  std::lock_guard<std::mutex> lock(m->mutex);
  auto self = std::this_thread::get_id();
  if (m->count != 0 && m->owner != self) return kOfxStatFailed;
  m->owner = self;
  ++m->count;
  return kOfxStatOK;
}

const OfxMultiThreadSuiteV1 kSuite = {
    multiThread,  multiThreadNumCPUs, multiThreadIndex, multiThreadIsSpawnedThread,
    mutexCreate,  mutexDestroy,       mutexLock,        mutexUnLock,
    mutexTryLock,
};

}  // namespace

const OfxMultiThreadSuiteV1* multiThreadSuiteV1() {
  return &kSuite;
}

}  // namespace crackfx::host
