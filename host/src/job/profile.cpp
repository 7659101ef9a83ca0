#include "job/profile.h"

namespace crackfx::job::profile {

void reportSinceProcessStart(const char* name) {
  if (!enabled()) return;
  crackfx::profile::report("host", name, crackfx::profile::sinceProcessStart(),
                           crackfx::profile::cpuSeconds());
}

}  // namespace crackfx::job::profile
