#include "io/executable_dir.h"

#include <unistd.h>

#include <climits>

namespace crackfx::io {

std::string executablePath() {
  char buffer[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  return n <= 0 ? "" : std::string(buffer, std::size_t(n));
}

std::string executableDir() {
  const std::string path = executablePath();
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash);
}

}  // namespace crackfx::io
