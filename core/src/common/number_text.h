// Numbers in error messages: six significant digits, as a compositor reads them ("0.3", "1e+06").
#pragma once

#include <cstdio>
#include <string>

namespace crackfx {

inline std::string numberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace crackfx
