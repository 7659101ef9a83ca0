// Stage timings for performance work: with CRACKFX_PROFILE=1 in the environment, each stage
// measured with a Scope prints one line to stderr ("crackfx-profile: AREA: NAME wall W ms cpu C
// ms at A-B ms thread T (its own O ms)"): C is the whole process's CPU time (all threads), O the
// thread's own, A-B the scope's span since the process started and T the kernel's id of the
// thread that ran it, so that the lines make a timeline. The effect's stages are in area "core",
// the plug-in's in "plug-in"; a host may time its own ("host") so that a frame's whole run is
// accounted for. Without the variable a scope costs one load; no output, pixel or cache depends
// on it.
#pragma once

#include <string>

namespace crackfx::profile {

bool enabled();

// Seconds of the process's CPU time (all threads).
double cpuSeconds();

// Seconds since the process started (to the kernel's clock tick, 10 ms).
double sinceProcessStart();

// One line, when enabled; with `threadCpuSeconds` (>= 0) also the CPU time of the calling thread.
void report(const char* area, const std::string& name, double wallSeconds, double cpuSeconds);
void report(const char* area, const std::string& name, double wallSeconds, double cpuSeconds,
            double threadCpuSeconds);

// Times its own lifetime. `area` must outlive the scope (a literal).
class Scope {
 public:
  explicit Scope(const char* name, const char* area = "core");
  explicit Scope(std::string name, const char* area = "core");
  ~Scope();
  Scope(const Scope&) = delete;
  Scope& operator=(const Scope&) = delete;

 private:
  void start();

  std::string name_;
  const char* area_;
  double wall_ = 0, cpu_ = 0, threadCpu_ = 0;  // seconds at the start (only when enabled)
};

}  // namespace crackfx::profile
