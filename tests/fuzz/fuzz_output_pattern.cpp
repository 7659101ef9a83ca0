// --out and clip sequence paths: parseOutputPattern / parseFramePattern either give a pattern
// whose frames have distinct names that round-trip, or a message; never a crash.
#include <climits>

#include "fuzz_check.h"
#include "job/output_pattern.h"

namespace {

using crackfx::job::OutputPattern;

void checkFrames(const OutputPattern& pattern, const std::string& path) {
  FUZZ_CHECK(pattern.padding >= 0 && pattern.padding <= 12,
             "padding " + std::to_string(pattern.padding) + " for '" + path + "'");
  if (!pattern.hasFrame) {
    FUZZ_CHECK(pattern.pathFor(12) == path, "a path without a pattern changed");
    return;
  }
  for (int frame : {0, 1, -1, 12, 99999, INT_MAX, INT_MIN}) {
    const std::string name = pattern.pathFor(frame);
    const std::string number = name.substr(
        pattern.prefix.size(), name.size() - pattern.prefix.size() - pattern.suffix.size());
    FUZZ_CHECK(name.compare(0, pattern.prefix.size(), pattern.prefix) == 0, name);
    FUZZ_CHECK(std::stoll(number) == frame, name + " for frame " + std::to_string(frame));
    FUZZ_CHECK(pattern.pathFor(frame) != pattern.pathFor(frame == 0 ? 1 : 0), name);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 8192) return -1;  // a path
  const std::string path(reinterpret_cast<const char*>(data), size);
  for (bool output : {true, false}) {
    OutputPattern pattern;
    const crackfx::Status status = output ? crackfx::job::parseOutputPattern(path, &pattern)
                                          : crackfx::job::parseFramePattern(path, &pattern);
    if (!status.ok()) {
      FUZZ_CHECK(!status.message().empty(), path);
      continue;
    }
    checkFrames(pattern, path);
  }
  return 0;
}
