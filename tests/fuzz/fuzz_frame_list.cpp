// --frames as people type it: parseFrameList either gives frames (each once, at most a
// million) or a message naming the bad part; never a crash, a hang or a huge allocation.
#include <set>
#include <vector>

#include "fuzz_check.h"
#include "job/frame_range.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return -1;  // a command-line argument, not a file
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<int> frames = {7};
  const crackfx::Status status = crackfx::job::parseFrameList(text, &frames);
  if (!status.ok()) {
    FUZZ_CHECK(status.message().find("bad frame range") == 0, status.message());
    FUZZ_CHECK(frames.empty(), "frames left after a failure");
    return 0;
  }
  FUZZ_CHECK(!frames.empty(), "success without frames for '" + text + "'");
  FUZZ_CHECK(frames.size() <= 1000000, std::to_string(frames.size()) + " frames");
  const std::set<int> unique(frames.begin(), frames.end());
  FUZZ_CHECK(unique.size() == frames.size(), "a frame twice in '" + text + "'");
  return 0;
}
