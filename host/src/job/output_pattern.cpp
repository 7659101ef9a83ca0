#include "job/output_pattern.h"

#include <algorithm>
#include <cctype>

namespace crackfx::job {
namespace {

bool endsWithExr(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".exr";
}

// Finds one frame token at `pos`: a run of '#' or a printf "%d" / "%0Nd". Returns its length.
std::size_t tokenAt(const std::string& s, std::size_t pos, int* padding) {
  if (s[pos] == '#') {
    std::size_t end = pos;
    while (end < s.size() && s[end] == '#') ++end;
    *padding = int(end - pos);
    return end - pos;
  }
  if (s[pos] == '%') {
    std::size_t end = pos + 1;
    while (end < s.size() && std::isdigit(static_cast<unsigned char>(s[end]))) ++end;
    if (end < s.size() && s[end] == 'd') {
      // Saturated, not atoi: "%99999999999d" is too many digits, never a wrapped-round count.
      int digits = 0;
      for (std::size_t i = pos + 1; i < end; ++i) {
        digits = std::min(digits * 10 + (s[i] - '0'), 1000);
      }
      *padding = digits;
      return end + 1 - pos;
    }
  }
  return 0;
}

}  // namespace

std::string OutputPattern::pathFor(int frame) const {
  if (!hasFrame) return prefix;
  std::string digits = std::to_string(frame < 0 ? -long(frame) : long(frame));
  if (int(digits.size()) < padding) digits.insert(0, std::size_t(padding) - digits.size(), '0');
  return prefix + (frame < 0 ? "-" : "") + digits + suffix;
}

Status parseOutputPattern(const std::string& path, OutputPattern* pattern) {
  *pattern = OutputPattern();
  if (path.empty()) return Status::error("no output path: give one with --out out/shot.####.exr");
  if (!endsWithExr(path)) {
    return Status::error("output '" + path +
                         "' is not an .exr file; crackfx writes OpenEXR: end the path in .exr");
  }
  return parseFramePattern(path, pattern);
}

Status parseFramePattern(const std::string& path, OutputPattern* pattern) {
  *pattern = OutputPattern();
  std::size_t slash = path.rfind('/');
  std::size_t nameStart = slash == std::string::npos ? 0 : slash + 1;
  for (std::size_t pos = nameStart; pos < path.size(); ++pos) {
    int padding = 0;
    std::size_t length = tokenAt(path, pos, &padding);
    if (length == 0) continue;
    if (pattern->hasFrame) {
      return Status::error("'" + path +
                           "' has two frame numbers; use one pattern such as #### or %04d");
    }
    if (padding > 12) {
      return Status::error("'" + path + "' asks for " +
                           (padding >= 1000 ? "over 999" : std::to_string(padding)) +
                           " digits; use at most 12, e.g. ####");
    }
    pattern->hasFrame = true;
    pattern->padding = padding;
    pattern->prefix = path.substr(0, pos);
    pattern->suffix = path.substr(pos + length);
    pos += length - 1;
  }
  if (!pattern->hasFrame) pattern->prefix = path;
  return Status::success();
}

}  // namespace crackfx::job
