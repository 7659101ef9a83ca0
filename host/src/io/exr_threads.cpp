#include "io/exr_threads.h"

#include <OpenEXR/ImfThreading.h>

#include <algorithm>
#include <mutex>
#include <thread>

#include "io/cpus.h"

namespace crackfx::io {

void useEveryCoreForExr() {
  static std::once_flag once;
  std::call_once(once, [] { Imf::setGlobalThreadCount(usableCpus().cpus); });
}

}  // namespace crackfx::io
