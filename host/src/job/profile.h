// Host stage timings, the counterpart of the effect's (core/src/profile.h): with CRACKFX_PROFILE=1
// in the environment each measured stage prints one line to stderr ("crackfx-profile: host: NAME
// wall W ms cpu C ms"), CPU time being the whole process's (all threads), so that a frame's whole
// run is accounted for. Without the variable a scope costs one load; nothing else depends on it.
#pragma once

#include <string>

namespace crackfx::job::profile {

bool enabled();

// Times its own lifetime.
class Scope {
 public:
  explicit Scope(std::string name);
  ~Scope();
  Scope(const Scope&) = delete;
  Scope& operator=(const Scope&) = delete;

 private:
  std::string name_;
  double wall_ = 0, cpu_ = 0;  // seconds at the start (only when enabled)
};

// The time from the start of the process to now (loading the program and its shared libraries),
// as one line named `name`.
void reportSinceProcessStart(const char* name);

}  // namespace crackfx::job::profile
