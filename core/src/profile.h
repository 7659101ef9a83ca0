// Stage timings for performance work: with CRACKFX_PROFILE=1 in the environment, each stage
// measured with a ProfileScope prints one line to stderr ("crackfx-profile: core: NAME wall W ms
// cpu C ms"), CPU time being the whole process's (all threads). Without the variable a scope
// costs one relaxed load; no output, pixel or cache depends on it.
#pragma once

#include <string>

namespace crackfx::profile {

bool enabled();

// Times its own lifetime. `name` must outlive the scope (a literal).
class Scope {
 public:
  explicit Scope(const char* name);
  ~Scope();
  Scope(const Scope&) = delete;
  Scope& operator=(const Scope&) = delete;

 private:
  const char* name_;
  double wall_ = 0, cpu_ = 0;  // seconds at the start (only when enabled)
};

}  // namespace crackfx::profile
