#include "profile.h"

#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace crackfx::profile {
namespace {

double seconds(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

}  // namespace

bool enabled() {
  static const bool on = [] {
    const char* v = std::getenv("CRACKFX_PROFILE");
    return v != nullptr && *v != '\0' && std::strcmp(v, "0") != 0;
  }();
  return on;
}

Scope::Scope(const char* name) : name_(name) {
  if (!enabled()) return;
  wall_ = seconds(CLOCK_MONOTONIC);
  cpu_ = seconds(CLOCK_PROCESS_CPUTIME_ID);
}

Scope::~Scope() {
  if (!enabled()) return;
  const double wall = seconds(CLOCK_MONOTONIC) - wall_;
  const double cpu = seconds(CLOCK_PROCESS_CPUTIME_ID) - cpu_;
  // One fprintf per line: lines of concurrent scopes do not interleave.
  std::fprintf(stderr, "crackfx-profile: core: %-22s wall %8.1f ms  cpu %8.1f ms\n", name_,
               1e3 * wall, 1e3 * cpu);
}

}  // namespace crackfx::profile
