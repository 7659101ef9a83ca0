#include "job/shot_key.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "crackfx/key.h"
#include "crackfx/rng.h"

#ifndef CRACKFX_VERSION
#define CRACKFX_VERSION "0.0.0"
#endif

namespace crackfx::job {
namespace {

// The shot's hashes: crackfx's one key builder, from the state these keys have always started at.
KeyBuilder shotHash() {
  return KeyBuilder::fromState(0x63726b6678736874ull);
}

std::string hex(const KeyBuilder& key) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(key.value()));
  return text;
}

// True for an RGBA image whose every pixel is (m, m, m, m): the host expands a one-channel matte
// so for a clip that takes RGBA, and both give the plug-in the same matte, so both hash as the
// one-channel matte.
bool expandedMatte(const Image& image) {
  const std::vector<float>& p = image.pixels;
  if (image.channels != 4 || p.empty()) return false;
  for (std::size_t i = 0; i < p.size(); i += 4) {
    const float* px = &p[i];
    if (std::memcmp(px, px + 1, sizeof(float)) != 0 ||
        std::memcmp(px, px + 2, sizeof(float)) != 0 ||
        std::memcmp(px, px + 3, sizeof(float)) != 0) {
      return false;
    }
  }
  return true;
}

std::vector<float> matteOf(const Image& image) {
  const std::vector<float>& p = image.pixels;
  std::vector<float> matte(p.size() / 4);
  for (std::size_t i = 0; i < matte.size(); ++i) matte[i] = p[4 * i];
  return matte;
}

std::string hashOf(const Image& image) {
  KeyBuilder hash = shotHash();
  // The image's own samples are hashed in place: a copy of a 4K plate would be 133 MB more at
  // the first frame's peak.
  const bool matte = expandedMatte(image);
  const std::vector<float> matteSamples = matte ? matteOf(image) : std::vector<float>();
  const std::vector<float>& samples = matte ? matteSamples : image.pixels;
  const int channels = matte ? 1 : image.channels;
  for (int v : {image.width, image.height, channels}) hash.add(std::uint64_t(v));
  hash.addBytes(reinterpret_cast<const char*>(samples.data()), samples.size() * sizeof(float));
  return hex(hash);
}

// The hash of an image's size and sample bits, remembered for as long as the image lives (a
// still is hashed once per render, not once per frame). Hashed outside the lock: a caller never
// waits for another one's hash (InputHashesAhead's, at the lowest priority), at worst both
// compute the same one.
std::string imageHash(const std::shared_ptr<const Image>& image) {
  static std::mutex mutex;
  static std::map<const Image*, std::pair<std::weak_ptr<const Image>, std::string>> known;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto found = known.find(image.get());
    if (found != known.end() && found->second.first.lock() == image) return found->second.second;
  }
  const std::string hash = hashOf(*image);
  std::lock_guard<std::mutex> lock(mutex);
  for (auto it = known.begin(); it != known.end();) {
    it = it->second.first.expired() ? known.erase(it) : std::next(it);
  }
  known[image.get()] = {image, hash};
  return hash;
}

}  // namespace

InputHashesAhead::InputHashesAhead(const host::Instance& instance, int frame) {
  thread_ = std::thread([this, &instance, frame] {
    // First the images themselves, at the render's priority, from the last clip back: the
    // render fetches them from the first on, so the two decode different files side by side
    // and meet in the middle (a render waiting for a file this thread decodes waits for a
    // thread of its own priority). A still is decoded once, by whichever asks first.
    std::vector<std::shared_ptr<const Image>> images;
    const auto& clips = instance.clips();
    for (auto it = clips.rbegin(); it != clips.rend(); ++it) {
      if (stop_) return;
      const auto& clip = *it;
      if (clip->isOutput() || !clip->source) continue;
      std::shared_ptr<const Image> image;
      if (clip->source->frame(frame, &image).ok()) images.push_back(std::move(image));
    }
    // Then the hashes at the lowest priority (nice 19, this thread alone): they wait for idle
    // cores.
    setpriority(PRIO_PROCESS, pid_t(syscall(SYS_gettid)), 19);
    for (const std::shared_ptr<const Image>& image : images) {
      if (stop_) return;
      imageHash(image);
    }
  });
}

InputHashesAhead::~InputHashesAhead() {
  stop_ = true;
  thread_.join();
}

Status inputAttributes(const host::Instance& instance, int frame, Attributes* out) {
  for (const auto& clip : instance.clips()) {
    if (clip->isOutput() || !clip->source) continue;
    std::shared_ptr<const Image> image;
    Status status = clip->source->frame(frame, &image);
    if (!status.ok()) return status;
    out->emplace_back("crackfx:input:" + clip->name(), imageHash(image));
  }
  return Status::success();
}

std::string shotKey(const Attributes& attributes, int frame, double framesPerSecond,
                    bool floatPixels) {
  KeyBuilder hash = shotHash();
  hash.add(std::string("crackfx " CRACKFX_VERSION));
  hash.add(std::uint64_t(attributes.size()));
  for (const auto& [name, value] : attributes) {
    hash.add(name);
    hash.add(value);
  }
  hash.add(std::uint64_t(std::int64_t(frame)));
  hash.add(bitsOf(framesPerSecond));
  hash.add(std::uint64_t(floatPixels ? 1 : 0));
  return hex(hash);
}

}  // namespace crackfx::job
