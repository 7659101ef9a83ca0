#include "job/frame_range.h"

#include <cerrno>
#include <cstdlib>
#include <set>

namespace crackfx::job {
namespace {

// Over an hour at 24 fps, more than any shot: a range with a zero too many (1-1000000 for
// 1-100000... or for 1-1000) fails at once instead of rendering for days, or of submitting a
// hundred thousand farm tasks.
constexpr long kMaxFrames = 100000;

Status badPart(const std::string& part, const std::string& why) {
  return Status::error("bad frame range '" + part + "': " + why +
                       "; write frames as 1-96, 1-96x2, 1,5,9 or a mix such as 1-10,20");
}

// Frame numbers beyond these are typos (and would overflow an int in the file name).
constexpr long kFrameLimit = 1000000000L;

enum class IntRead { Ok, NotANumber, OutOfRange };

// Reads an optionally signed integer at text[*pos]; advances *pos.
IntRead readInt(const std::string& text, std::size_t* pos, long* value) {
  const char* begin = text.c_str() + *pos;
  if (*begin != '-' && *begin != '+' && (*begin < '0' || *begin > '9')) return IntRead::NotANumber;
  char* end = nullptr;
  errno = 0;
  long v = std::strtol(begin, &end, 10);
  if (end == begin) return IntRead::NotANumber;
  *pos += std::size_t(end - begin);
  if (errno == ERANGE || v < -kFrameLimit || v > kFrameLimit) return IntRead::OutOfRange;
  *value = v;
  return IntRead::Ok;
}

// The error for what readInt made of `number` in `part`, or success.
Status numberProblem(const std::string& part, const std::string& number, IntRead read,
                     const std::string& notANumber) {
  if (read == IntRead::Ok) return Status::success();
  if (read == IntRead::NotANumber) return badPart(part, notANumber);
  return badPart(part, "frame " + number + " is out of range: frames go from " +
                           std::to_string(-kFrameLimit) + " to " + std::to_string(kFrameLimit));
}

// Reads the frame number at part[*pos] (advancing *pos) into `value`; `notANumber` says what is
// wrong when there is none.
Status readFrame(const std::string& part, std::size_t* pos, long* value,
                 const std::string& notANumber) {
  const std::size_t start = *pos;
  const IntRead read = readInt(part, pos, value);
  return numberProblem(part, part.substr(start, *pos - start), read, notANumber);
}

Status parsePart(const std::string& part, std::vector<long>* out) {
  if (part.empty()) return badPart(part, "an empty entry (two commas in a row?)");
  std::size_t pos = 0;
  long first = 0, last = 0, step = 1;
  if (Status s = readFrame(part, &pos, &first, "it does not start with a frame number"); !s) {
    return s;
  }
  last = first;
  if (pos < part.size() && part[pos] == '-') {
    ++pos;
    if (Status s = readFrame(part, &pos, &last, "no frame number after '-'"); !s) return s;
    if (pos < part.size() && (part[pos] == 'x' || part[pos] == 'X')) {
      ++pos;
      if (readInt(part, &pos, &step) != IntRead::Ok || step <= 0) {
        return badPart(part, "the step after 'x' must be a whole number of at least 1");
      }
    }
  }
  if (pos != part.size()) return badPart(part, "unexpected '" + part.substr(pos) + "'");
  if (last < first) {
    return badPart(part, "it ends before it starts (write " + std::to_string(last) + "-" +
                             std::to_string(first) + ")");
  }
  const long count = (last - first) / step + 1 + long(out->size());
  if (count > kMaxFrames) {
    return Status::error("bad frame range '" + part + "': " +
                         (out->empty() ? std::to_string(count)
                                       : "with the frames before it " + std::to_string(count)) +
                         " frames, more than the " + std::to_string(kMaxFrames) +
                         " (over an hour at 24 fps) one command renders; check the range, or "
                         "split it across several commands");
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
