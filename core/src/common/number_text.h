// Numbers in error messages: six significant digits, as a compositor reads them ("0.3", "1e+06"),
// and shares as percentages.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace crackfx {

inline std::string numberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// A share (0.123) as a percentage rounded to `decimals` (0 or 1) places: "12%", "12.3%".
inline std::string percentText(double share, int decimals) {
  const double scale = decimals > 0 ? 10.0 : 1.0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f%%", decimals > 0 ? 1 : 0,
                std::round(share * (100.0 * scale)) / scale);
  return buf;
}

}  // namespace crackfx
