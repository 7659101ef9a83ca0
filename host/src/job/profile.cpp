#include "job/profile.h"

#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace crackfx::job::profile {
namespace {

double seconds(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

void print(const std::string& name, double wall, double cpu) {
  // One fprintf per line: lines of concurrent scopes do not interleave.
  std::fprintf(stderr, "crackfx-profile: host: %-22s wall %8.1f ms  cpu %8.1f ms\n", name.c_str(),
               1e3 * wall, 1e3 * cpu);
}

// Seconds since boot at which this process started (/proc/self/stat field 22, in clock ticks);
// negative when unknown.
double processStart() {
  std::ifstream file("/proc/self/stat");
  std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');  // the command name may hold spaces
  if (close == std::string::npos) return -1;
  std::istringstream fields(text.substr(close + 2));
  std::string field;
  for (int i = 3; i <= 22 && fields >> field; ++i) {
    if (i == 22) return std::strtod(field.c_str(), nullptr) / double(sysconf(_SC_CLK_TCK));
  }
  return -1;
}

}  // namespace

bool enabled() {
  static const bool on = [] {
    const char* v = std::getenv("CRACKFX_PROFILE");
    return v != nullptr && *v != '\0' && std::strcmp(v, "0") != 0;
  }();
  return on;
}

Scope::Scope(std::string name) {
  if (!enabled()) return;
  name_ = std::move(name);
  wall_ = seconds(CLOCK_MONOTONIC);
  cpu_ = seconds(CLOCK_PROCESS_CPUTIME_ID);
}

Scope::~Scope() {
  if (!enabled()) return;
  print(name_, seconds(CLOCK_MONOTONIC) - wall_, seconds(CLOCK_PROCESS_CPUTIME_ID) - cpu_);
}

void reportSinceProcessStart(const char* name) {
  if (!enabled()) return;
  const double start = processStart();
  if (start < 0) return;
  // The start time is in clock ticks (10 ms) of CLOCK_BOOTTIME.
  print(name, seconds(CLOCK_BOOTTIME) - start, seconds(CLOCK_PROCESS_CPUTIME_ID));
}

}  // namespace crackfx::job::profile
