// How many entries a folder holds (besides . and ..): what the write tests count to show that a
// failed write leaves nothing behind.
#pragma once

#include <dirent.h>

#include <string>

namespace crackfx::test {

inline int filesIn(const std::string& dir) {
  int n = 0;
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) return 0;
  while (dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    if (name != "." && name != "..") ++n;
  }
  ::closedir(d);
  return n;
}

}  // namespace crackfx::test
