// The memory suite and the image-memory calls of the image effect suite.
#include <cstdlib>
#include <new>

#include "ofx/suites.h"

namespace crackfx::host {
namespace {

// Cache-line alignment: enough for any SIMD type a plug-in may store.
constexpr std::size_t kAlignment = 64;

OfxStatus memoryAlloc(void*, size_t bytes, void** data) {
  if (!data) return kOfxStatErrBadHandle;
  *data = nullptr;
  if (::posix_memalign(data, kAlignment, bytes ? bytes : 1) != 0) {
    *data = nullptr;
    return kOfxStatErrMemory;
  }
  return kOfxStatOK;
}

OfxStatus memoryFree(void* data) {
  std::free(data);
  return kOfxStatOK;
}

const OfxMemorySuiteV1 kSuite = {memoryAlloc, memoryFree};

}  // namespace

const OfxMemorySuiteV1* memorySuiteV1() {
  return &kSuite;
}

}  // namespace crackfx::host
