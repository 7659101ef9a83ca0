#include "effect/still_frame.h"

#include <atomic>
#include <cstring>

#include "crackfx/key.h"
#include "crackfx/parallel.h"

namespace crackfx::fracture {
namespace {

constexpr std::int64_t kMaxKeptPixels = 2048 * 1080;

void addPoses(KeyBuilder& key, const std::vector<Pose>& poses) {
  key.add(poses.size());
  for (const Pose& p : poses) {
    const Quat& q = p.rotation;
    key.add(q.w).add(q.x).add(q.y).add(q.z).add(p.translation);
  }
}

// The last frame this thread rendered, and the outputs of the last one it kept.
struct Kept {
  std::uint64_t renderedKey = 0;
  std::uint64_t key = 0;
  std::weak_ptr<const FractureModel> model;  // identity only: an expired one never matches
  PixelRect window;
  Image pass[kOutputPassCount];  // over the window, for each output asked for
};

Kept& kept() {
  thread_local Kept k;
  return k;
}

std::atomic<std::uint64_t> served{0};

void forget(Kept& k) {
  k.key = 0;
  k.model.reset();
  for (Image& image : k.pass) image = Image();
}

// Copies the window's rows between an output and a kept image over the window.
void copyRows(const PixelRect& window, int threads, const ImageView& view, Image& image,
              bool toImage) {
  const std::size_t bytes = std::size_t(window.width()) * 4 * sizeof(float);
  parallelFor(window.height(), threads, [&](int row) {
    const int y = window.y1 + row;
    float* kept = image.row(row);
    float* out = view.at(window.x1, y);
    std::memcpy(toImage ? kept : out, toImage ? out : kept, bytes);
  });
}

}  // namespace

std::uint64_t stillFrameKey(const StillFrameInputs& in) {
  KeyBuilder key(0x7374696c6c);
  key.add(in.scene->key).add(*in.params).add(in.inkTime);
  addPoses(key, in.poses->poses);
  addPoses(key, in.poses->motionEndPoses);
  key.add(in.poses->motionFrames).add(in.poses->shutter.size());
  for (const std::vector<Pose>& set : in.poses->shutter) addPoses(key, set);
  key.add(*in.render).add(in.fade).add(in.sideTexture).add(in.scene->scale);
  key.add(in.window.x1).add(in.window.y1).add(in.window.x2).add(in.window.y2);
  for (const ImageView& v : in.outputs->pass) key.add(v.data != nullptr);
  return key.value();
}

bool serveStillFrame(std::uint64_t key, const std::shared_ptr<const FractureModel>& model,
                     const PixelRect& window, const FrameOutputs& outputs, int threads) {
  Kept& k = kept();
  if (k.key != 0 && k.model.expired()) forget(k);  // its model is gone: it can never be served
  if (k.key == 0 || k.key != key || k.model.lock() != model || !(k.window == window)) return false;
  for (int i = 0; i < kOutputPassCount; ++i) {
    if ((outputs.pass[i].data != nullptr) == k.pass[i].empty()) return false;
  }
  for (int i = 0; i < kOutputPassCount; ++i) {
    if (outputs.pass[i].data != nullptr)
      copyRows(window, threads, outputs.pass[i], k.pass[i], false);
  }
  ++served;
  return true;
}

void rememberRenderedFrame(std::uint64_t key, const std::shared_ptr<const FractureModel>& model,
                           const PixelRect& window, const FrameOutputs& outputs, int threads) {
  Kept& k = kept();
  const bool repeats = key == k.renderedKey;
  k.renderedKey = key;
  if (!repeats || key == k.key) return;
  forget(k);
  if (window.empty() || std::int64_t(window.width()) * window.height() > kMaxKeptPixels) return;
  for (int i = 0; i < kOutputPassCount; ++i) {
    if (outputs.pass[i].data == nullptr) continue;
    k.pass[i] = Image(window.width(), window.height(), 4);
    copyRows(window, threads, outputs.pass[i], k.pass[i], true);
  }
  k.model = model;
  k.window = window;
  k.key = key;
}

std::uint64_t stillFramesServed() {
  return served.load();
}

}  // namespace crackfx::fracture
