#include "crackfx/memory_limit.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace crackfx {
namespace {

std::uint64_t physicalMemory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || pageSize <= 0) return UINT64_MAX;
  return std::uint64_t(pages) * std::uint64_t(pageSize);
}

// The address space this process has mapped already (libraries, every thread's stack and
// malloc arena, reserved whether used or not), from /proc/self/statm; 0 when unknown.
std::uint64_t addressSpaceInUse() {
  std::ifstream statm("/proc/self/statm");
  unsigned long long pages = 0;
  const long pageSize = ::sysconf(_SC_PAGESIZE);
  return statm >> pages && pageSize > 0 ? std::uint64_t(pages) * std::uint64_t(pageSize) : 0;
}

// What an address-space limit (ulimit -v) leaves: the limit less what is mapped already.
std::uint64_t addressSpaceLeft() {
  const std::uint64_t limit = resourceLimit(RLIMIT_AS);
  if (limit == UINT64_MAX) return UINT64_MAX;
  const std::uint64_t used = addressSpaceInUse();
  return used < limit ? limit - used : 0;
}

std::uint64_t bytesIn(const std::string& path) {
  std::ifstream file(path);
  unsigned long long bytes = 0;
  return file >> bytes && bytes > 0 ? std::uint64_t(bytes) : UINT64_MAX;  // "max": none
}

// The memory limit of this process's cgroup and the groups above it (a container's, a batch
// job's: Slurm's --mem), cgroup v2's memory.max or v1's memory.limit_in_bytes.
std::uint64_t cgroupLimit() {
  std::uint64_t least = bytesIn("/sys/fs/cgroup/memory.max");  // a container's own root
  std::ifstream self("/proc/self/cgroup");
  for (std::string line; std::getline(self, line);) {
    const std::size_t a = line.find(':'), b = line.find(':', a + 1);
    if (a == std::string::npos || b == std::string::npos) continue;
    const std::string controllers = line.substr(a + 1, b - a - 1);
    const bool v1 = (',' + controllers + ',').find(",memory,") != std::string::npos;
    if (!controllers.empty() && !v1) continue;
    const std::string root = v1 ? "/sys/fs/cgroup/" + controllers : "/sys/fs/cgroup";
    const std::string file = v1 ? "/memory.limit_in_bytes" : "/memory.max";
    for (std::string path = line.substr(b + 1); !path.empty() && path != "/";
         path = path.substr(0, path.rfind('/'))) {
      least = std::min(least, bytesIn(root + path + file));
    }
  }
  return least;
}

// "8G", "512M", "1000000": bytes; UINT64_MAX when unset or unreadable.
std::uint64_t environmentLimit() {
  const char* text = std::getenv("CRACKFX_MEMORY_LIMIT");
  if (text == nullptr || *text == '\0') return UINT64_MAX;
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  const char unit = *end;
  const double scale = unit == 'K' || unit == 'k'   ? 1024.0
                       : unit == 'M' || unit == 'm' ? 1048576.0
                       : unit == 'G' || unit == 'g' ? 1073741824.0
                       : unit == 'T' || unit == 't' ? 1099511627776.0
                                                    : 1.0;
  const double bytes = value * scale;
  if (end == text || !(bytes > 0) || bytes >= 1.8e19) return UINT64_MAX;
  return std::uint64_t(bytes);
}

}  // namespace

std::uint64_t resourceLimit(int resource) {
  struct rlimit limit;
  if (::getrlimit(resource, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return UINT64_MAX;
  return std::uint64_t(limit.rlim_cur);
}

std::uint64_t usableMemoryBytes() {
  return std::min({physicalMemory(), addressSpaceLeft(), resourceLimit(RLIMIT_DATA), cgroupLimit(),
                   environmentLimit()});
}

std::string memoryText(double bytes) {
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int unit = 0;
  while (bytes >= 1024.0 && unit < 6) {
    bytes /= 1024.0;
    ++unit;
  }
  char text[48];
  std::snprintf(text, sizeof text, unit == 0 ? "%.0f %s" : "%.1f %s", bytes, units[unit]);
  return text;
}

Status checkImageSize(const std::string& what, std::int64_t width, std::int64_t height,
                      double bytesPerPixel) {
  if (width <= 0 || height <= 0) {
    return Status::error(what + " has no pixels (" + std::to_string(width) + " x " +
                         std::to_string(height) + "); give an image with pixels in it");
  }
  const double pixels = double(width) * double(height);
  const double needed = pixels * bytesPerPixel;
  const std::string size = what + " is " + std::to_string(width) + " x " + std::to_string(height) +
                           " pixels and needs " + memoryText(needed) + " of memory";
  if (pixels > double(kMaxImagePixels)) {
    return Status::error(size + ", more than the " + std::to_string(kMaxImagePixels) +
                         " pixels crackfx takes; give a smaller image");
  }
  const std::uint64_t usable = usableMemoryBytes();
  if (needed > double(usable)) {
    return Status::error(size + ", more than the " + memoryText(double(usable)) +
                         " this process may use (physical memory, ulimit, cgroup or "
                         "CRACKFX_MEMORY_LIMIT); give a smaller image or render on a bigger "
                         "machine");
  }
  return Status::success();
}

}  // namespace crackfx
