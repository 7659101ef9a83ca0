#include "crackfx/profile.h"

#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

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

double sinceProcessStart() {
  // The kernel's start time (/proc/self/stat field 22, clock ticks of CLOCK_BOOTTIME), read once
  // and turned into an offset of the monotonic clock.
  static const double startOnMonotonic = [] {
    unsigned long long ticks = 0;
    if (FILE* f = std::fopen("/proc/self/stat", "r")) {
      char buf[1024] = {};
      const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
      std::fclose(f);
      buf[n] = '\0';
      const char* p = std::strrchr(buf, ')');  // the command name may hold spaces
      for (int field = 2; p != nullptr && field < 22; ++field) p = std::strchr(p + 1, ' ');
      if (p != nullptr) ticks = std::strtoull(p + 1, nullptr, 10);
    }
    const double boot = seconds(CLOCK_BOOTTIME), mono = seconds(CLOCK_MONOTONIC);
    return mono - (boot - double(ticks) / double(sysconf(_SC_CLK_TCK)));
  }();
  return seconds(CLOCK_MONOTONIC) - startOnMonotonic;
}

void report(const char* area, const std::string& name, double wallSeconds, double cpu) {
  report(area, name, wallSeconds, cpu, -1.0);
}

void report(const char* area, const std::string& name, double wallSeconds, double cpu,
            double threadCpu) {
  if (!enabled()) return;
  const double end = sinceProcessStart();
  // One fprintf per line: lines of concurrent scopes do not interleave. "at A-B ms": the scope's
  // span since the process started; "thread": the kernel's thread id, to tell the cores apart.
  char own[40] = "";
  if (threadCpu >= 0) std::snprintf(own, sizeof own, " (its own %.1f ms)", 1e3 * threadCpu);
  std::fprintf(stderr,
               "crackfx-profile: %s: %-22s wall %8.1f ms  cpu %8.1f ms  at %7.1f-%7.1f ms  "
               "thread %ld%s\n",
               area, name.c_str(), 1e3 * wallSeconds, 1e3 * cpu, 1e3 * (end - wallSeconds),
               1e3 * end, long(syscall(SYS_gettid)), own);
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
  threadCpu_ = seconds(CLOCK_THREAD_CPUTIME_ID);
}

Scope::~Scope() {
  if (!enabled()) return;
  report(area_, name_, seconds(CLOCK_MONOTONIC) - wall_, cpuSeconds() - cpu_,
         seconds(CLOCK_THREAD_CPUTIME_ID) - threadCpu_);
}

}  // namespace crackfx::profile
