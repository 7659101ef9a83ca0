#include "job/shot_key.h"

#include <sys/stat.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <mutex>
#include <tuple>

#include "crackfx/rng.h"
#include "job/output_pattern.h"

#ifndef CRACKFX_VERSION
#define CRACKFX_VERSION "0.0.0"
#endif

namespace crackfx::job {
namespace {

class Hash {
 public:
  void add(std::uint64_t v) { h_ = mix64(h_ ^ v); }
  void add(const std::string& text) {
    add(std::uint64_t(text.size()));
    addBytes(text.data(), text.size());
  }
  void addBytes(const char* data, std::size_t n) {
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      std::uint64_t word;
      std::memcpy(&word, data + i, 8);
      add(word);
    }
    std::uint64_t tail = 0;
    std::memcpy(&tail, data + i, n - i);
    add(tail ^ (std::uint64_t(n - i) << 56));
  }
  std::string hex() const {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h_));
    return text;
  }

 private:
  std::uint64_t h_ = 0x63726b6678736874ull;
};

// A file's content hash, remembered while its size and modification time stay the same (a still
// plate is hashed once per render, not once per frame).
Status fileHash(const std::string& path, std::string* hex) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) {
    return Status::error("cannot read input '" + path + "'; check the path");
  }
  using Stamp = std::tuple<long long, long long, long long>;
  const Stamp stamp{st.st_size, st.st_mtim.tv_sec, st.st_mtim.tv_nsec};
  static std::mutex mutex;
  static std::map<std::string, std::pair<Stamp, std::string>> known;
  std::lock_guard<std::mutex> lock(mutex);
  auto found = known.find(path);
  if (found != known.end() && found->second.first == stamp) {
    *hex = found->second.second;
    return Status::success();
  }
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return Status::error("cannot read input '" + path + "'; check the path");
  Hash hash;
  std::vector<char> buffer(std::size_t(1) << 20);
  std::size_t total = 0;
  for (;;) {
    const std::size_t n = std::fread(buffer.data(), 1, buffer.size(), file);
    if (n == 0) break;
    hash.addBytes(buffer.data(), n);
    total += n;
  }
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed) return Status::error("cannot read input '" + path + "' to the end");
  hash.add(std::uint64_t(total));
  *hex = hash.hex();
  known[path] = {stamp, *hex};
  return Status::success();
}

}  // namespace

Status inputAttributes(const std::vector<InputFile>& inputs, int frame, Attributes* out) {
  for (const InputFile& input : inputs) {
    OutputPattern pattern;
    Status status = parseFramePattern(input.path, &pattern);
    if (!status.ok()) return Status::error("clip " + input.clip + ": " + status.message());
    std::string hex;
    status = fileHash(pattern.hasFrame ? pattern.pathFor(frame) : input.path, &hex);
    if (!status.ok()) return Status::error("clip " + input.clip + ": " + status.message());
    std::string value = hex;
    if (!input.colourSpace.empty()) value += " colorspace " + input.colourSpace;
    out->emplace_back("crackfx:input:" + input.clip, value);
  }
  return Status::success();
}

std::string shotKey(const Attributes& attributes, int frame, double framesPerSecond,
                    bool floatPixels) {
  Hash hash;
  hash.add(std::string("crackfx " CRACKFX_VERSION));
  hash.add(std::uint64_t(attributes.size()));
  for (const auto& [name, value] : attributes) {
    hash.add(name);
    hash.add(value);
  }
  hash.add(std::uint64_t(std::int64_t(frame)));
  hash.add(bitsOf(framesPerSecond));
  hash.add(std::uint64_t(floatPixels ? 1 : 0));
  return hash.hex();
}

}  // namespace crackfx::job
