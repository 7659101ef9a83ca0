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

bool OutputCache::serve(std::uint64_t key, OutputPass output, const PixelRect& window,
                        const ImageView& out, Diagnostics* diagnostics) {
  Frame& f = frame_;
  if (!f.valid || !f.combined || f.key != key || !(f.window == window)) return false;
  const auto i = static_cast<std::size_t>(output);
  copyWindow(windowView(f.passes[i], window), window, out);
  replay(f.warnings, diagnostics);
  f.served[i] = true;
  ++counts_.copied;
  if (std::all_of(f.served.begin(), f.served.end(), [](bool s) { return s; })) frame_ = Frame();
  return true;
}

Status OutputCache::renderCombined(std::uint64_t key, OutputPass alreadyServed,
                                   const EffectInputs& inputs, const EffectParams& params,
                                   const FrameRequest& request, const ImageView& out,
                                   Diagnostics* diagnostics) {
  const PixelRect window = request.window.intersect(out.bounds);
  Frame f;
  f.key = key;
  f.valid = f.combined = true;
  f.window = window;
  FrameOutputs views;
  for (int i = 0; i < kOutputPassCount; ++i) {
    f.passes[std::size_t(i)] = Image(window.width(), window.height(), 4);
    views.pass[i] = windowView(f.passes[std::size_t(i)], window);
  }
  FrameRequest combined = request;
  combined.window = window;
  Diagnostics warnings;
  if (Status s = renderFrameOutputs(inputs, params, combined, views, &warnings); !s) return s;
  const auto wanted = static_cast<std::size_t>(params.output);
  copyWindow(views.pass[wanted], window, out);
  replay(warnings.warnings, diagnostics);
  f.served[wanted] = true;
  f.served[static_cast<std::size_t>(alreadyServed)] = true;  // rendered alone before
  f.warnings = std::move(warnings.warnings);
  std::lock_guard<std::mutex> lock(mutex_);
  frame_ = std::move(f);
  ++counts_.combined;
  return Status::success();
}

Status OutputCache::render(std::uint64_t key, const EffectInputs& inputs,
                           const EffectParams& params, const FrameRequest& request,
                           const ImageView& out, Diagnostics* diagnostics) {
  const PixelRect window = request.window.intersect(out.bounds);
  if (params.view != ViewMode::Final || window.empty() || out.channels != 4) {
    return renderFrame(inputs, params, request, out, diagnostics);
  }
  bool combine = false;
  OutputPass alreadyServed = params.output;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (serve(key, params.output, window, out, diagnostics)) return Status::success();
    // The same frame again, with another output: the host is going through the outputs.
    combine = frame_.valid && !frame_.combined && frame_.key == key && frame_.last != params.output;
    alreadyServed = frame_.last;
    if (!combine) {
      frame_ = Frame();
      frame_.key = key;
      frame_.valid = true;
      frame_.last = params.output;
      ++counts_.single;
    }
  }
  if (combine) {
    return renderCombined(key, alreadyServed, inputs, params, request, out, diagnostics);
  }
  return renderFrame(inputs, params, request, out, diagnostics);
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
