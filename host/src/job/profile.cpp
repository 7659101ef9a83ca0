#include "job/profile.h"

#include <time.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace crackfx::job::profile {
namespace {

double seconds(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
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

void reportSinceProcessStart(const char* name) {
  if (!enabled()) return;
  const double start = processStart();
  if (start < 0) return;
  // The start time is in clock ticks (10 ms) of CLOCK_BOOTTIME.
  crackfx::profile::report("host", name, seconds(CLOCK_BOOTTIME) - start,
                           crackfx::profile::cpuSeconds());
}

}  // namespace crackfx::job::profile
