#include "io/file_problem.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace crackfx::io {

Status fileProblem(const std::string& what, const std::string& path, const std::string& kind) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) {
    return Status::error("cannot read " + what + " '" + path + "': " + std::strerror(errno) +
                         "; check the path");
  }
  if (S_ISDIR(st.st_mode)) {
    return Status::error(what + " '" + path + "' is a folder; give " + kind);
  }
  if (::access(path.c_str(), R_OK) != 0) {
    return Status::error("cannot read " + what + " '" + path + "': " + std::strerror(errno) +
                         "; check its permissions");
  }
  return Status::success();
}

}  // namespace crackfx::io
