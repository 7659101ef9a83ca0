// What the art tools share on the command line: their two kinds of message, and whole numbers.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace crackfx::art {

// A bad command line: the message and the usage on stderr; exit status 2.
inline int usageError(const char* tool, const char* usage, const std::string& message) {
  std::fprintf(stderr, "%s: %s\n%s", tool, message.c_str(), usage);
  return 2;
}

// Bad input: one line naming the problem and the fix; exit status 1.
inline int inputError(const char* tool, const std::string& message) {
  std::fprintf(stderr, "%s: error: %s\n", tool, message.c_str());
  return 1;
}

// A whole number in lo..hi, the whole text.
inline bool parseWhole(const std::string& text, int lo, int hi, int* out) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < lo || v > hi) return false;
  *out = int(v);
  return true;
}

}  // namespace crackfx::art
