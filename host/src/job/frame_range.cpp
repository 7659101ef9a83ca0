#include "job/frame_range.h"

#include <cerrno>
#include <cstdlib>
#include <set>

namespace crackfx::job {
namespace {

// Far more frames than any shot; a typo such as 1-1000000000 fails instead of eating memory.
constexpr long kMaxFrames = 1000000;

Status badPart(const std::string& part, const std::string& why) {
  return Status::error("bad frame range '" + part + "': " + why +
                       "; write frames as 1-96, 1-96x2, 1,5,9 or a mix such as 1-10,20");
}

// Reads an optionally signed integer at text[*pos]; advances *pos.
bool readInt(const std::string& text, std::size_t* pos, long* value) {
  const char* begin = text.c_str() + *pos;
  if (*begin != '-' && *begin != '+' && (*begin < '0' || *begin > '9')) return false;
  char* end = nullptr;
  errno = 0;
  long v = std::strtol(begin, &end, 10);
  if (end == begin || errno == ERANGE || v < -1000000000L || v > 1000000000L) return false;
  *pos += std::size_t(end - begin);
  *value = v;
  return true;
}

Status parsePart(const std::string& part, std::vector<long>* out) {
  if (part.empty()) return badPart(part, "an empty entry (two commas in a row?)");
  std::size_t pos = 0;
  long first = 0, last = 0, step = 1;
  if (!readInt(part, &pos, &first)) return badPart(part, "it does not start with a frame number");
  last = first;
  if (pos < part.size() && part[pos] == '-') {
    ++pos;
    if (!readInt(part, &pos, &last)) return badPart(part, "no frame number after '-'");
    if (pos < part.size() && (part[pos] == 'x' || part[pos] == 'X')) {
      ++pos;
      if (!readInt(part, &pos, &step) || step <= 0) {
        return badPart(part, "the step after 'x' must be a whole number of at least 1");
      }
    }
  }
  if (pos != part.size()) return badPart(part, "unexpected '" + part.substr(pos) + "'");
  if (last < first) {
    return badPart(part, "it ends before it starts (write " + std::to_string(last) + "-" +
                             std::to_string(first) + ")");
  }
  if ((last - first) / step + 1 + long(out->size()) > kMaxFrames) {
    return badPart(part, "more than " + std::to_string(kMaxFrames) + " frames");
  }
  for (long f = first; f <= last; f += step) out->push_back(f);
  return Status::success();
}

}  // namespace

Status parseFrameList(const std::string& text, std::vector<int>* frames) {
  frames->clear();
  std::string cleaned;
  for (char c : text) {
    if (c != ' ' && c != '\t') cleaned += c;
  }
  if (cleaned.empty()) return badPart(text, "it is empty");
  std::vector<long> all;
  std::size_t start = 0;
  while (true) {
    std::size_t comma = cleaned.find(',', start);
    std::string part =
        cleaned.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    Status status = parsePart(part, &all);
    if (!status.ok()) return status;
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  std::set<long> seen;
  for (long f : all) {
    if (seen.insert(f).second) frames->push_back(int(f));
  }
  return Status::success();
}

}  // namespace crackfx::job
