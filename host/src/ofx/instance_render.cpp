// One frame: region of definition, identity, regions of interest, and the Render calls (whole,
// tiled, or threaded by the host).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <thread>

#include "crackfx/memory_limit.h"
#include "ofx/debug.h"
#include "ofx/host.h"
#include "ofx/instance.h"
#include "ofx/instance_util.h"
#include "ofx/plugin.h"
#include "ofxOpenGLRender.h"

namespace crackfx::host {
using namespace detail;
OfxRectD Instance::inputRegion(const Clip& clip) const {
  if (!clip.source) return {0, 0, 0, 0};
  return canonicalOf({0, 0, clip.source->width(), clip.source->height()},
                     project_.pixelAspectRatio);
}

OfxRectD Instance::defaultRegionOfDefinition(double) {
  OfxRectD project =
      canonicalOf({0, 0, project_.width, project_.height}, project_.pixelAspectRatio);
  if (context() == kOfxImageEffectContextGenerator) return project;
  if (context() == kOfxImageEffectContextFilter) {
    Clip* source = clip(kOfxImageEffectSimpleSourceClipName);
    return source && source->source ? inputRegion(*source) : project;
  }
  bool any = false;
  OfxRectD all{0, 0, 0, 0};
  for (const auto& c : clips()) {
    if (c->isOutput() || !c->source) continue;
    all = any ? unite(all, inputRegion(*c)) : inputRegion(*c);
    any = true;
  }
  return any ? all : project;
}

Status Instance::setRenderScale(double scale, ImageResizer resize) {
  if (!(scale > 0.0 && scale <= 1.0)) {
    return Status::error("render scale " + frameName(scale) +
                         " is not in (0, 1]; give 1 for full size or e.g. 0.5 for a half proxy");
  }
  const int shortSide = std::min(project_.width, project_.height);
  if (double(shortSide) * scale < 1.0) {
    char least[32];
    std::snprintf(least, sizeof least, "%.6g", 1.0 / shortSide);
    return Status::error("render scale " + frameName(scale) + " makes the " +
                         std::to_string(project_.width) + "x" + std::to_string(project_.height) +
                         " frame smaller than a pixel; give at least " + least);
  }
  if (scale < 1.0 && !resize) return Status::error("a render scale below 1 needs a resizer");
  std::lock_guard<std::mutex> lock(scaledMutex_);
  scale_ = scale;
  resize_ = std::move(resize);
  scaled_.clear();
  return Status::success();
}

int Instance::scaledSize(int fullPixels) const {
  if (scale_ == 1.0) return fullPixels;
  // The small tolerance keeps exact products (960 x 0.25) from rounding up.
  return std::max(1, int(std::ceil(double(fullPixels) * scale_ - 1e-9)));
}

// The clip's frame at `time` as the plug-in gets it: at full size, or resized to the render
// scale (once per clip and source content).
Status Instance::inputFrame(Clip& c, double time, std::shared_ptr<const Image>* image) {
  std::shared_ptr<const Image> full;
  Status status = c.source->frame(time, &full);
  if (!status.ok() || scale_ == 1.0) {
    *image = full;
    return status;
  }
  const std::string identity = c.source->identity(time);
  std::lock_guard<std::mutex> lock(scaledMutex_);
  ScaledFrame& cached = scaled_[c.name()];
  if (!cached.image || cached.identity != identity) {
    auto small = std::make_shared<Image>();
    status = resize_(*full, scale_, scaledSize(full->width), scaledSize(full->height), small.get());
    if (!status.ok()) return status;
    cached = {identity, small};
  }
  *image = cached.image;
  return Status::success();
}

Status Instance::regionOfDefinition(double time, OfxRectD* rod) {
  OfxRectD fallback = defaultRegionOfDefinition(time);
  PropertySet in("region-of-definition arguments");
  in.defineDouble(kOfxPropTime, 1, {time});
  in.defineDouble(kOfxImageEffectPropRenderScale, 2, {scale_, scale_});
  PropertySet out("region-of-definition results");
  out.defineDouble(kOfxImageEffectPropRegionOfDefinition, 4, rectValues(fallback));
  OfxStatus result = callAction(kOfxImageEffectActionGetRegionOfDefinition, &in, &out);
  if (!succeeded(result))
    return actionFailed("give its region of definition at frame " + frameName(time), result);
  *rod = result == kOfxStatOK ? rectFrom(out.doubles(kOfxImageEffectPropRegionOfDefinition))
                              : fallback;
  if (!std::isfinite(rod->x1) || !std::isfinite(rod->y1) || !std::isfinite(rod->x2) ||
      !std::isfinite(rod->y2)) {
    return Status::error("plug-in " + plugin()->id() + " gave a region of definition that is not " +
                         "a number at frame " + frameName(time) + "; this is a bug of the plug-in");
  }
  return Status::success();
}

OfxStatus Instance::clipRegionOfDefinition(Clip* c, double time, OfxRectD* rod) {
  if (c->isOutput()) {
    // During a render the plug-in's own answer for this frame, without asking it again.
    if (target_ && time == renderTime_) {
      *rod = renderRod_;
      return kOfxStatOK;
    }
    Status status = regionOfDefinition(time, rod);
    return status.ok() ? kOfxStatOK : kOfxStatFailed;
  }
  if (!c->source) return kOfxStatFailed;
  *rod = inputRegion(*c);
  return kOfxStatOK;
}

Status Instance::renderFrame(double time, int tiles, Image* out) {
  time_ = time;
  lastIdentity_ = false;
  // The frame's RGBA float image, checked before it is made (and zero-filled, in the memory
  // `out` holds when it is big enough): a frame too big for the memory is refused with its
  // size, not met by bad_alloc halfway through the fill.
  const int width = scaledSize(project_.width), height = scaledSize(project_.height);
  if (Status s = checkImageSize("frame " + frameName(time), width, height, 4 * sizeof(float)); !s) {
    return s;
  }
  out->refill(width, height, 4, 0.0f);
  OfxRectD rod;
  Status status = regionOfDefinition(time, &rod);
  if (!status.ok()) return status;
  renderTime_ = time;
  renderRod_ = rod;
  PixelRect window = pixelsOf(rod, project_.pixelAspectRatio, scale_).intersect(out->rect());
  if (window.empty()) return Status::success();  // nothing defined inside the frame

  PropertySet identityIn("is-identity arguments");
  identityIn.defineDouble(kOfxPropTime, 1, {time});
  identityIn.defineString(kOfxImageEffectPropFieldToRender, 1, {kOfxImageFieldNone});
  identityIn.defineInt(kOfxImageEffectPropRenderWindow, 4, rectValues(window));
  identityIn.defineDouble(kOfxImageEffectPropRenderScale, 2, {scale_, scale_});
  PropertySet identityOut("is-identity results");
  identityOut.defineString(kOfxPropName, 1, {""});
  identityOut.defineDouble(kOfxPropTime, 1, {time});
  OfxStatus result = callAction(kOfxImageEffectActionIsIdentity, &identityIn, &identityOut);
  if (result == kOfxStatOK) {
    lastIdentity_ = true;
    return copyIdentity(identityOut.stringAt(kOfxPropName),
                        identityOut.doubleAt(kOfxPropTime, 0, time), window, out);
  }
  if (!succeeded(result))
    return actionFailed("say whether frame " + frameName(time) + " is an identity", result);

  PropertySet roiIn("regions-of-interest arguments");
  roiIn.defineDouble(kOfxPropTime, 1, {time});
  roiIn.defineDouble(kOfxImageEffectPropRenderScale, 2, {scale_, scale_});
  OfxRectD windowD = canonicalOf(window, project_.pixelAspectRatio, scale_);
  roiIn.defineDouble(kOfxImageEffectPropRegionOfInterest, 4, rectValues(windowD));
  PropertySet roiOut("regions-of-interest results");
  for (const auto& c : clips()) {
    if (!c->isOutput())
      roiOut.defineDouble(kOfxImageClipPropRoIPrefix + c->name(), 4, rectValues(windowD));
  }
  result = callAction(kOfxImageEffectActionGetRegionsOfInterest, &roiIn, &roiOut);
  if (!succeeded(result))
    return actionFailed("give its regions of interest at frame " + frameName(time), result);
  // Inputs are whole images in memory: every region of interest is inside them already.

  Clip* output = clip(kOfxImageEffectOutputClipName);
  target_ = std::make_unique<RenderTarget>();
  target_->bounds = window;
  target_->components = output->components();
  target_->depth = output->pixelDepth();
  target_->premultiplication = output->props().stringAt(kOfxImageEffectPropPreMultiplication);
  // RGBA float over the whole frame is the frame's own layout (rows bottom to top, no padding):
  // the plug-in renders straight into it, which saves a frame-sized buffer and a copy.
  const bool direct = window == out->rect() && target_->components == kOfxImageComponentRGBA &&
                      target_->depth == kOfxBitDepthFloat;
  if (direct) {
    target_->data = reinterpret_cast<unsigned char*>(out->pixels.data());
  } else {
    target_->pixels.assign(
        std::size_t(window.width()) * std::size_t(window.height()) *
            std::size_t(componentCount(target_->components) * bytesPerComponent(target_->depth)),
        0);
    target_->data = target_->pixels.data();
  }
  int strips = supportsTiles() ? std::max(1, std::min(tiles, window.height())) : 1;
  lastTiles_ = strips;
  for (int i = 0; i < strips && status.ok(); ++i) {
    status = renderStrip(time, stripOf(window, i, strips));
  }
  if (!status.ok() && direct) {  // as without: a failed frame leaves nothing
    std::fill(out->pixels.begin(), out->pixels.end(), 0.0f);
  }
  if (status.ok()) {
    if (!direct) unpackPixels(target_->data, window, target_->components, target_->depth, out);
    if (target_->premultiplication == kOfxImageUnPreMultiplied) {
      for (int y = window.y1; y < window.y2; ++y) {
        for (int x = window.x1; x < window.x2; ++x) {
          float* p = out->at(x, y);
          for (int c = 0; c < 3; ++c) p[c] *= p[3];
        }
      }
    }
  }
  target_.reset();
  releaseLeakedImages(time);
  return status;
}

PixelRect Instance::stripOf(const PixelRect& window, int index, int count) {
  PixelRect strip = window;
  strip.y1 = window.y1 + int(std::int64_t(window.height()) * index / count);
  strip.y2 = window.y1 + int(std::int64_t(window.height()) * (index + 1) / count);
  return strip;
}

// A fully thread-safe plug-in that asks the host to thread its frames
// (kOfxImageEffectPluginPropHostFrameThreading, default on) gets one Render per thread, each on
// its own rows, at once. Its threads are not the pool's, so the plug-in may still call
// multiThread from them.
Status Instance::renderStrip(double time, const PixelRect& strip) {
  bool hostThreads =
      props().intAt(kOfxImageEffectPluginPropHostFrameThreading, 0, 1) != 0 &&
      props().stringAt(kOfxImageEffectPluginRenderThreadSafety) == kOfxImageEffectRenderFullySafe &&
      supportsTiles();
  int count = hostThreads ? std::min(plugin()->host().threads(), strip.height()) : 1;
  if (count <= 1) return renderWindow(time, strip);
  std::vector<Status> results(static_cast<std::size_t>(count));
  std::vector<std::thread> threads;
  for (int i = 0; i < count; ++i) {
    threads.emplace_back(
        [&, i] { results[std::size_t(i)] = renderWindow(time, stripOf(strip, i, count)); });
  }
  for (auto& thread : threads) thread.join();
  for (const Status& result : results) {  // the first failing strip, bottom up
    if (!result.ok()) return result;
  }
  return Status::success();
}

Status Instance::renderWindow(double time, const PixelRect& strip) {
  PropertySet in("render arguments");
  in.defineDouble(kOfxPropTime, 1, {time});
  in.defineString(kOfxImageEffectPropFieldToRender, 1, {kOfxImageFieldNone});
  in.defineInt(kOfxImageEffectPropRenderWindow, 4, rectValues(strip));
  in.defineDouble(kOfxImageEffectPropRenderScale, 2, {scale_, scale_});
  in.defineInt(kOfxImageEffectPropSequentialRenderStatus, 1, {1});
  in.defineInt(kOfxImageEffectPropInteractiveRenderStatus, 1, {0});
  in.defineInt(kOfxImageEffectPropRenderQualityDraft, 1, {0});
  in.defineInt(kOfxImageEffectPropOpenGLEnabled, 1, {0});
  OfxStatus result = callAction(kOfxImageEffectActionRender, &in, nullptr);
  if (!succeeded(result)) return actionFailed("render frame " + frameName(time), result);
  // A connected clip whose image the host could not give (a file it cannot read) fails the
  // frame, even when the plug-in renders without it: that is not the frame asked for.
  if (std::string why = takeHostError(); !why.empty()) return Status::error(why);
  return Status::success();
}

Status Instance::copyIdentity(const std::string& clipName, double time, const PixelRect& window,
                              Image* out) {
  Clip* c = clip(clipName);
  if (!c || c->isOutput()) {
    return Status::error("plug-in " + plugin()->id() + " said frame " + frameName(time_) +
                         " is a copy of clip '" + clipName + "', which it does not have");
  }
  if (!c->source) return Status::success();  // a copy of an unconnected clip: nothing
  std::shared_ptr<const Image> image;
  Status status = inputFrame(*c, time, &image);
  if (!status.ok()) return status;
  PixelRect area = window.intersect(image->rect());
  for (int y = area.y1; y < area.y2; ++y) {
    if (image->channels == 4) {
      std::memcpy(out->at(area.x1, y), image->at(area.x1, y),
                  std::size_t(area.width()) * 4 * sizeof(float));
      continue;
    }
    for (int x = area.x1; x < area.x2; ++x) {  // the alpha alone, as an Alpha image reads
      std::fill(out->at(x, y), out->at(x, y) + 4, image->at(x, y)[0]);
    }
  }
  return Status::success();
}

}  // namespace crackfx::host
