// The host's stage timings, in the effect's format (crackfx/profile.h) and area "host", so that
// with CRACKFX_PROFILE=1 a frame's whole run is accounted for: start-up, plug-in load, each
// clip's decode and conversion, the render, the EXR write.
#pragma once

#include <string>
#include <utility>

#include "crackfx/profile.h"

namespace crackfx::job::profile {

using crackfx::profile::enabled;

// Times its own lifetime.
class Scope : public crackfx::profile::Scope {
 public:
  explicit Scope(std::string name) : crackfx::profile::Scope(std::move(name), "host") {}
};

// The time from the start of the process to now (loading the program and its shared libraries),
// as one line named `name`.
void reportSinceProcessStart(const char* name);

}  // namespace crackfx::job::profile
