#include "ofx/debug.h"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace crackfx::host {

bool debugEnabled() {
  static const bool enabled = [] {
    const char* v = std::getenv("CRACKFX_OFX_DEBUG");
    return v && *v && std::strcmp(v, "0") != 0;
  }();
  return enabled;
}

void debugLog(const char* format, ...) {
  if (!debugEnabled()) return;
  std::va_list args;
  va_start(args, format);
  std::fputs("crackfx: ofx debug: ", stderr);
  std::vfprintf(stderr, format, args);
  std::fputc('\n', stderr);
  va_end(args);
}

}  // namespace crackfx::host
