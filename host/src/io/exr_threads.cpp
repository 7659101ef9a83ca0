#include "io/exr_threads.h"

#include <OpenEXR/ImfThreading.h>

#include <algorithm>
#include <mutex>
#include <thread>

namespace crackfx::io {

void useEveryCoreForExr() {
  static std::once_flag once;
  std::call_once(once, [] {
    Imf::setGlobalThreadCount(int(std::max(1u, std::thread::hardware_concurrency())));
  });
}

}  // namespace crackfx::io
