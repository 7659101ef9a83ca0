#include "crackfx/profile.h"

#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>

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

double cpuSeconds() {
  return seconds(CLOCK_PROCESS_CPUTIME_ID);
}

void report(const char* area, const std::string& name, double wallSeconds, double cpu) {
  if (!enabled()) return;
  // One fprintf per line: lines of concurrent scopes do not interleave.
  std::fprintf(stderr, "crackfx-profile: %s: %-22s wall %8.1f ms  cpu %8.1f ms\n", area,
               name.c_str(), 1e3 * wallSeconds, 1e3 * cpu);
}

Scope::Scope(const char* name, const char* area) : area_(area) {
  if (!enabled()) return;
  name_ = name;
  start();
}

Scope::Scope(std::string name, const char* area) : area_(area) {
  if (!enabled()) return;
  name_ = std::move(name);
  start();
}

void Scope::start() {
  wall_ = seconds(CLOCK_MONOTONIC);
  cpu_ = cpuSeconds();
}

Scope::~Scope() {
  if (!enabled()) return;
  report(area_, name_, seconds(CLOCK_MONOTONIC) - wall_, cpuSeconds() - cpu_);
}

}  // namespace crackfx::profile
