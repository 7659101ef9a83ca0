#include "output_cache.h"

#include <algorithm>
#include <cstring>

#include "crackfx/key.h"

namespace crackfx::ofx {

namespace {

void copyWindow(const ImageView& from, const PixelRect& window, const ImageView& to) {
  for (int y = window.y1; y < window.y2; ++y) {
    std::memcpy(to.at(window.x1, y), from.at(window.x1, y),
                std::size_t(window.width()) * 4 * sizeof(float));
  }
}

ImageView windowView(Image& image, const PixelRect& window) {
  ImageView v = ImageView::of(image);
  v.bounds = window;
  return v;
}

void replay(const std::vector<std::string>& warnings, Diagnostics* diagnostics) {
  if (diagnostics == nullptr) return;
  for (const std::string& w : warnings) diagnostics->warn(w);
}

}  // namespace

std::uint64_t frameKey(const FrameKeyParts& k) {
  KeyBuilder key(0x6672616d656b6579ull);
  key.add(k.settings).add(k.inputs).add(k.time).add(k.frameDuration);
  key.add(k.window.x1).add(k.window.y1).add(k.window.x2).add(k.window.y2);
  return key.add(k.renderScale).add(k.pixelAspect).add(k.general).value();
}

namespace {

constexpr unsigned bitOf(OutputPass output) {
  return 1u << static_cast<unsigned>(output);
}

int outputsIn(unsigned set) {
  int n = 0;
  for (; set != 0; set &= set - 1) ++n;
  return n;
}

constexpr unsigned kEveryOutput = (1u << kOutputPassCount) - 1;

// The bytes of the outputs of `set` over `window`.
double bytesOf(unsigned set, const PixelRect& window) {
  return outputsIn(set) * double(window.width()) * window.height() * 4 * sizeof(float);
}

}  // namespace

bool OutputCache::serve(OutputPass output, const PixelRect& window, const ImageView& out,
                        Diagnostics* diagnostics) {
  Frame& f = frame_;
  if ((f.computed & bitOf(output)) == 0) return false;
  Image& pass = f.passes[static_cast<std::size_t>(output)];
  copyWindow(windowView(pass, window), window, out);
  replay(f.warnings, diagnostics);
  // Freed at once: the host's image of the next output may take its place.
  pass = Image();
  f.computed &= ~bitOf(output);
  f.served |= bitOf(output);
  ++counts_.copied;
  return true;
}

OutputCache::Action OutputCache::plan(std::uint64_t key, OutputPass output, const PixelRect& window,
                                      const ImageView& out, Diagnostics* diagnostics,
                                      OutputSet* combine) {
  Frame& f = frame_;
  if (f.valid && f.key == key && f.window == window) {
    f.asked |= bitOf(output);
    if (serve(output, window, out, diagnostics)) return Action::Copied;
    // The same frame again with another output: the host is going through the outputs.
    if (!f.combined && outputsIn(f.asked) >= 2 &&
        bytesOf(kEveryOutput, window) <= maxCombinedBytes_) {
      *combine = kEveryOutput;
      return Action::Combine;
    }
    return Action::Single;  // asked again, or outside the set computed
  }
  // A new frame: asked for what the previous one was asked for, most likely.
  const OutputSet previous = f.valid ? f.asked : 0;
  f = Frame();
  f.key = key;
  f.valid = true;
  f.window = window;
  f.asked = bitOf(output);
  if (outputsIn(previous) >= 2 && bytesOf(previous | bitOf(output), window) <= maxCombinedBytes_) {
    *combine = previous | bitOf(output);
    return Action::Combine;
  }
  return Action::Single;
}

Status OutputCache::renderCombined(std::uint64_t key, OutputSet set, OutputSet served,
                                   const EffectInputs& inputs, const EffectParams& params,
                                   const FrameRequest& request, const ImageView& out,
                                   Diagnostics* diagnostics) {
  const PixelRect window = request.window.intersect(out.bounds);
  std::array<Image, kOutputPassCount> passes;
  FrameOutputs views;
  for (int i = 0; i < kOutputPassCount; ++i) {
    if ((set & bitOf(OutputPass(i))) == 0) continue;
    passes[std::size_t(i)] = Image(window.width(), window.height(), 4);
    views.pass[i] = windowView(passes[std::size_t(i)], window);
  }
  FrameRequest combined = request;
  combined.window = window;
  Diagnostics warnings;
  if (Status s = renderFrameOutputs(inputs, params, combined, views, &warnings); !s) return s;
  copyWindow(views[params.output], window, out);
  replay(warnings.warnings, diagnostics);
  std::lock_guard<std::mutex> lock(mutex_);
  ++counts_.combined;
  Frame& f = frame_;
  if (!f.valid || f.key != key) return Status::success();  // another frame came meanwhile
  f.combined = true;
  f.served |= served | bitOf(params.output);
  f.computed = set & ~f.served;
  for (int i = 0; i < kOutputPassCount; ++i) {
    if ((f.computed & bitOf(OutputPass(i))) != 0) f.passes[std::size_t(i)] = std::move(passes[i]);
  }
  f.warnings = std::move(warnings.warnings);
  return Status::success();
}

Status OutputCache::render(std::uint64_t key, const EffectInputs& inputs,
                           const EffectParams& params, const FrameRequest& request,
                           const ImageView& out, Diagnostics* diagnostics) {
  const PixelRect window = request.window.intersect(out.bounds);
  if (params.view != ViewMode::Final || window.empty() || out.channels != 4) {
    return renderFrame(inputs, params, request, out, diagnostics);
  }
  OutputSet combine = 0, served = 0;
  Action action;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    action = plan(key, params.output, window, out, diagnostics, &combine);
    if (action == Action::Copied) return Status::success();
    if (action == Action::Single) ++counts_.single;
    served = frame_.served;
  }
  if (action == Action::Combine) {
    // What the host has already it is not given again: not computed (the first frame's first
    // output, rendered alone, is then not rendered twice).
    combine = (combine & ~served) | bitOf(params.output);
    return renderCombined(key, combine, served, inputs, params, request, out, diagnostics);
  }
  Status status = renderFrame(inputs, params, request, out, diagnostics);
  if (status) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (frame_.valid && frame_.key == key) frame_.served |= bitOf(params.output);
  }
  return status;
}

std::uint64_t InputHashMemo::known(int clip, const std::string& identity) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (identity.empty() || clip < 0 || std::size_t(clip) >= entries_.size()) return 0;
  const Entry& e = entries_[std::size_t(clip)];
  return e.identity == identity ? e.hash : 0;
}

void InputHashMemo::remember(int clip, const std::string& identity, std::uint64_t hash) {
  if (identity.empty() || clip < 0) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (std::size_t(clip) >= entries_.size()) entries_.resize(std::size_t(clip) + 1);
  entries_[std::size_t(clip)] = {identity, hash};
}

void OutputCache::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  frame_ = Frame();
}

OutputCache::Counts OutputCache::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

}  // namespace crackfx::ofx
