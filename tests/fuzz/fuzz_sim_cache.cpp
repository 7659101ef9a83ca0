// Simulation cache files, which travel between farm nodes: decodeRecord on any bytes, as found
// on disk, or as a payload behind a valid header (magic, version, key, count, checksum made
// here, so the fuzzer explores the payload's checks rather than the checksum). A file it
// accepts gives every piece a finite pose with a unit rotation at every step, and encodes back
// to a file it accepts again; no input makes it allocate what the file merely declares.
#include <cmath>
#include <cstring>

#include "fuzz_check.h"
#include "simulation/sim_internal.h"

namespace {

using crackfx::SimRecord;

constexpr std::uint64_t kKey = 0x5eed5eed12345678ull;

template <class T>
void put(std::vector<unsigned char>& out, T v) {
  const auto* p = reinterpret_cast<const unsigned char*>(&v);
  out.insert(out.end(), p, p + sizeof v);
}

std::vector<unsigned char> framed(const std::uint8_t* payload, std::size_t size,
                                  std::uint64_t bodies) {
  const unsigned char magic[8] = {'C', 'F', 'X', 'S', 'I', 'M', '\r', '\n'};
  std::vector<unsigned char> out(magic, magic + 8);
  put(out, std::uint32_t(1));           // format version
  put(out, std::uint32_t(0x01020304));  // endian mark
  put(out, kKey);
  put(out, bodies);
  put(out, std::uint64_t(size));
  put(out, crackfx::payloadChecksum(payload, size));
  out.insert(out.end(), payload, payload + size);
  return out;
}

void checkPoses(const SimRecord& r, std::size_t bodies) {
  FUZZ_CHECK(r.finished, "an unfinished record accepted");
  FUZZ_CHECK(r.samples.size() == bodies && r.releaseStep.size() == bodies, "counts");
  const crackfx::Pose rest;
  for (std::size_t i = 0; i < bodies; ++i) {
    for (std::int64_t k : {std::int64_t(0), r.releaseStep[i], r.freezeStep[i], r.endStep,
                           r.endStep + 7, std::int64_t(1) << 40}) {
      const crackfx::Pose p = r.pose(int(i), k, rest);
      const crackfx::Quat& q = p.rotation;
      const double norm = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
      FUZZ_CHECK(std::isfinite(p.translation.x) && std::isfinite(p.translation.y) &&
                     std::isfinite(p.translation.z),
                 "a pose not finite");
      FUZZ_CHECK(std::fabs(norm - 1.0) < 1e-6, "a rotation not unit: " + std::to_string(norm));
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > 1 << 20) return -1;
  const std::size_t bodies = data[0] & 7;
  std::vector<unsigned char> bytes;
  std::uint64_t key = kKey;
  std::size_t count = bodies;
  if (data[0] & 0x80) {  // as found on disk: the caller's key and count are the file's
    bytes.assign(data + 1, data + size);
    if (bytes.size() >= 32) {
      std::memcpy(&key, bytes.data() + 16, 8);
      std::uint64_t fileCount = 0;
      std::memcpy(&fileCount, bytes.data() + 24, 8);
      if (fileCount < 64) count = std::size_t(fileCount);
    }
  } else {
    bytes = framed(data + 1, size - 1, bodies);
  }
  SimRecord record;
  if (!crackfx::decodeRecord(bytes, key, count, record)) return 0;
  checkPoses(record, count);
  SimRecord again;
  FUZZ_CHECK(crackfx::decodeRecord(crackfx::encodeRecord(record, key), key, count, again),
             "a record read does not read back once written");
  FUZZ_CHECK(again.samples == record.samples && again.endStep == record.endStep, "round trip");
  return 0;
}
