// The public entry points of the fracture render: inputs and outputs checked, then per pose set
// traceCentres (render_trace.cpp) and shadeWindow (render_pixels.cpp); motion blur is the mean
// of the shutter samples' renders, summed in their order.
#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <string>

#include "render/render_passes.h"

namespace crackfx {
namespace {

// Images must be at image pixels for this scale (one pixel of rounding either way).
Status checkImageSize(const Image& image, const Camera& camera, double scale, const char* what) {
  const double w = camera.frameWidth * scale, h = camera.frameHeight * scale;
  if (std::fabs(image.width - w) <= 1.0 && std::fabs(image.height - h) <= 1.0) return {};
  return Status::error("fracture render: the " + std::string(what) + " is " +
                       std::to_string(image.width) + "x" + std::to_string(image.height) +
                       " pixels, not the frame at render scale " + std::to_string(scale));
}

// A layer's texture (the frame or a window of it, one pixel of rounding beyond), if given.
Status checkTexture(const Image* texture, const render::PosedScene& frame, double scale,
                    const std::string& what) {
  if (texture == nullptr) return {};
  const int x0 = texture->x0, y0 = texture->y0;
  const double w = frame.camera.frameWidth * scale, h = frame.camera.frameHeight * scale;
  if (x0 < 0 || y0 < 0 || x0 + texture->width > w + 1.0 || y0 + texture->height > h + 1.0) {
    return Status::error("fracture render: the " + what + " (" + std::to_string(texture->width) +
                         "x" + std::to_string(texture->height) + " pixels at " +
                         std::to_string(x0) + ", " + std::to_string(y0) +
                         ") is not inside the frame at render scale " + std::to_string(scale));
  }
  return {};
}

Status checkImages(const render::PosedScene& frame, double scale) {
  if (Status s = checkImageSize(*frame.background, frame.camera, scale, "background"); !s) {
    return s;
  }
  for (int l = 0; l < kLayerCount; ++l) {
    const std::string layer = layerName(l);
    if (Status s = checkTexture(frame.texture[l], frame, scale, layer + " texture"); !s) return s;
    if (Status s =
            checkTexture(frame.coverageTexture[l], frame, scale, layer + " coverage texture");
        !s) {
      return s;
    }
    if (Status s = checkTexture(frame.sideTexture[l], frame, scale, layer + " side texture"); !s) {
      return s;
    }
  }
  return {};
}

// The Coverage output needs a coverage texture for every layer a fragment is of.
Status checkCoverageTextures(const render::PosedScene& frame) {
  for (const render::FragmentState& f : frame.fragments) {
    if (frame.coverageTexture[f.layer] == nullptr) {
      return Status::error("fracture render: the Coverage output needs the " +
                           std::string(layerName(f.layer)) +
                           " coverage texture (RGBA): give FractureScene::coverageTexture");
    }
  }
  return {};
}

Status checkTarget(const ImageView& view, const PixelRect& window, const char* name,
                   std::initializer_list<int> channels) {
  if (view.data == nullptr) return {};
  bool known = false;
  for (int c : channels) known = known || view.channels == c;
  if (!known) {
    std::string allowed;
    for (int c : channels) allowed += (allowed.empty() ? "" : " or ") + std::to_string(c);
    return Status::error("fracture render: the " + std::string(name) + " output has " +
                         std::to_string(view.channels) + " channels: give it " + allowed);
  }
  if (!(view.bounds.intersect(window) == window)) {
    return Status::error("fracture render: the " + std::string(name) +
                         " output image does not cover the render window");
  }
  return {};
}

Status checkTargets(const FractureFrame& frame, const PixelRect& window, const RenderTargets& t) {
  const struct {
    const ImageView& view;
    const char* name;
    std::initializer_list<int> channels;
  } all[] = {{t.beauty, "Beauty", {4}},
             {t.fragments, "Fragments", {4}},
             {t.shadow, "Shadow", {1, 4}},
             {t.idColour, "Id colour", {4}},
             {t.id, "Id", {1}},
             {t.depth, "Depth", {1}},
             {t.motion, "Motion", {2}},
             {t.coverage, "Coverage", {4}}};
  for (const auto& target : all) {
    if (Status s = checkTarget(target.view, window, target.name, target.channels); !s) return s;
  }
  if (t.motion.data != nullptr && frame.motion.empty()) {
    return Status::error(
        "fracture render: the Motion output needs the poses a moment later: prepare the frame "
        "with FramePoses::motionEndPoses");
  }
  if (t.coverage.data != nullptr) return checkCoverageTextures(frame.atFrameTime);
  return {};
}

// Rows of one strip of a window, on the image pixel grid (a multiple of the packet block).
constexpr int kStripRows = 128;
static_assert(kStripRows % render::kBlock == 0, "strips of whole blocks");

// The window in strips of kStripRows rows, each traced and shaded as a tile of its own (which
// gives the same bits as the whole window): the centre samples of a strip, not of the frame,
// are held (at 3840x2160, 3 MB instead of 50 MB), and they are still in the cache when shaded.
// Their buffers are the calling thread's, kept from strip to strip and frame to frame (fresh
// memory costs more to touch than to fill).
void renderPoseSet(const render::PosedScene& scene, const PixelRect& window, double scale,
                   int threads, const render::Outputs& outputs) {
  thread_local render::CentreSamples centres;
  for (int y = window.y1; y < window.y2;) {
    const int next = std::min(window.y2, (render::floorDiv(y, kStripRows) + 1) * kStripRows);
    const PixelRect strip{window.x1, y, window.x2, next};
    render::traceCentres(scene, strip, scale, threads, outputs.shaded(), centres);
    render::shadeWindow(scene, centres, strip, scale, threads, outputs);
    y = next;
  }
}

// The outputs that motion blur averages, and those taken from the frame's own poses.
RenderTargets averagedTargets(const RenderTargets& t) {
  RenderTargets a;
  a.beauty = t.beauty, a.fragments = t.fragments, a.shadow = t.shadow, a.idColour = t.idColour;
  a.coverage = t.coverage;
  return a;
}
RenderTargets instantTargets(const RenderTargets& t) {
  RenderTargets a;
  a.id = t.id, a.depth = t.depth, a.motion = t.motion;
  return a;
}

constexpr int kAveragedTargets = 5;

ImageView* targetList(RenderTargets& t, int i) {
  ImageView* all[kAveragedTargets] = {&t.beauty, &t.fragments, &t.shadow, &t.idColour, &t.coverage};
  return i < kAveragedTargets ? all[i] : nullptr;
}

// Window-sized images like the averaged targets, for the second and later shutter samples.
struct ShutterSampleTargets {
  Image images[kAveragedTargets];
  RenderTargets targets;

  ShutterSampleTargets(RenderTargets like, const PixelRect& window) {
    for (int i = 0; i < kAveragedTargets; ++i) {
      const ImageView* v = targetList(like, i);
      if (v->data == nullptr) continue;
      images[i] = Image(window.width(), window.height(), v->channels);
      ImageView view = ImageView::of(images[i]);
      view.bounds = window;
      *targetList(targets, i) = view;
    }
  }
};

void forEachValue(const ImageView& view, const PixelRect& window,
                  const std::function<void(float*, int, int, int)>& fn) {
  for (int y = window.y1; y < window.y2; ++y) {
    for (int x = window.x1; x < window.x2; ++x) fn(view.at(x, y), view.channels, x, y);
  }
}

Status renderBlurred(const FractureFrame& frame, const PixelRect& window, double scale, int threads,
                     const RenderTargets& targets) {
  RenderTargets mean = averagedTargets(targets);
  const int n = int(frame.shutter.size());
  renderPoseSet(*frame.shutter[0], window, scale, threads, {mean, nullptr, 1.0});
  if (n > 1) {
    ShutterSampleTargets sample(mean, window);
    for (int s = 1; s < n; ++s) {
      renderPoseSet(*frame.shutter[s], window, scale, threads, {sample.targets, nullptr, 1.0});
      for (int i = 0; i < kAveragedTargets; ++i) {
        const ImageView* sum = targetList(mean, i);
        const ImageView* add = targetList(sample.targets, i);
        if (sum->data == nullptr) continue;
        forEachValue(*sum, window, [&](float* v, int channels, int x, int y) {
          const float* a = add->at(x, y);
          for (int c = 0; c < channels; ++c) v[c] += a[c];
        });
      }
    }
  }
  for (int i = 0; i < kAveragedTargets; ++i) {
    const ImageView* sum = targetList(mean, i);
    if (sum->data == nullptr) continue;
    forEachValue(*sum, window, [&](float* v, int channels, int, int) {
      for (int c = 0; c < channels; ++c) v[c] /= float(n);
    });
  }
  const RenderTargets instant = instantTargets(targets);
  if (instant.id.data != nullptr || instant.depth.data != nullptr ||
      instant.motion.data != nullptr) {
    renderPoseSet(frame.atFrameTime, window, scale, threads,
                  {instant, &frame.motion, frame.motionFrames});
  }
  return Status::success();
}

}  // namespace

Status renderFractureFrame(const FractureFrame& frame, const PixelRect& window, double scale,
                           int threads, const RenderTargets& targets) {
  if (!(scale > 0.0 && scale <= 64.0)) {
    return Status::error("fracture render: the render scale must be above 0 (at most 64)");
  }
  if (Status s = checkTargets(frame, window, targets); !s) return s;
  if (Status s = checkImages(frame.atFrameTime, scale); !s) return s;
  if (window.empty()) return Status::success();
  if (!frame.shutter.empty()) return renderBlurred(frame, window, scale, threads, targets);
  renderPoseSet(frame.atFrameTime, window, scale, threads,
                {targets, &frame.motion, frame.motionFrames});
  return Status::success();
}

Status renderFractureFrame(const FractureFrame& frame, const PixelRect& window, double scale,
                           int threads, const ImageView& out) {
  if (out.data == nullptr || out.channels != 4 || !(out.bounds.intersect(window) == window)) {
    return Status::error("fracture render: the output image does not cover the render window");
  }
  RenderTargets targets;
  targets.beauty = out;
  return renderFractureFrame(frame, window, scale, threads, targets);
}

Status renderFracture(const FractureScene& scene, const FramePoses& poses,
                      const RenderParams& settings, const PixelRect& window, double scale,
                      int threads, const RenderTargets& targets) {
  std::shared_ptr<const FractureFrame> frame;
  if (Status s = prepareFractureFrame(scene, poses, settings, frame); !s) return s;
  return renderFractureFrame(*frame, window, scale, threads, targets);
}

Status renderFracture(const FractureScene& scene, const std::vector<Pose>& poses,
                      const RenderParams& settings, const PixelRect& window, double scale,
                      int threads, const ImageView& out) {
  std::shared_ptr<const FractureFrame> frame;
  if (Status s = prepareFractureFrame(scene, poses, settings, frame); !s) return s;
  return renderFractureFrame(*frame, window, scale, threads, out);
}

}  // namespace crackfx
