#include "ofx/instance.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <thread>

#include "ofx/debug.h"
#include "ofx/host.h"
#include "ofx/plugin.h"
#include "ofx/standard_props.h"
#include "ofxOpenGLRender.h"

namespace crackfx::host {
namespace {

bool succeeded(OfxStatus status) {
  return status == kOfxStatOK || status == kOfxStatReplyDefault;
}

std::vector<double> rectValues(const OfxRectD& r) {
  return {r.x1, r.y1, r.x2, r.y2};
}
std::vector<int> rectValues(const PixelRect& r) {
  return {r.x1, r.y1, r.x2, r.y2};
}

OfxRectD rectFrom(const std::vector<double>& v) {
  if (v.size() < 4) return {0, 0, 0, 0};
  return {v[0], v[1], v[2], v[3]};
}

OfxRectD unite(const OfxRectD& a, const OfxRectD& b) {
  return {std::min(a.x1, b.x1), std::min(a.y1, b.y1), std::max(a.x2, b.x2), std::max(a.y2, b.y2)};
}

// Pixels touched by a canonical rectangle at render scale 1 and pixel aspect 1.
PixelRect pixelsOf(const OfxRectD& r) {
  auto lo = [](double v) { return int(std::max(-1e9, std::floor(v))); };
  auto hi = [](double v) { return int(std::min(1e9, std::ceil(v))); };
  return {lo(r.x1), lo(r.y1), hi(r.x2), hi(r.y2)};
}

// The first depth in the host's order of preference that the plug-in also lists.
std::string bestDepth(const std::vector<std::string>& supported) {
  for (const char* depth : {kOfxBitDepthFloat, kOfxBitDepthShort, kOfxBitDepthByte}) {
    if (supported.empty() ||
        std::find(supported.begin(), supported.end(), depth) != supported.end()) {
      return depth;
    }
  }
  return kOfxBitDepthFloat;
}

// The components a clip gets when `wanted` is what the pixels have.
std::string bestComponents(const std::vector<std::string>& supported, const std::string& wanted) {
  auto has = [&](const char* c) {
    return supported.empty() || std::find(supported.begin(), supported.end(), c) != supported.end();
  };
  if (has(wanted.c_str())) return wanted;
  for (const char* c : {kOfxImageComponentRGBA, kOfxImageComponentRGB, kOfxImageComponentAlpha}) {
    if (has(c)) return c;
  }
  return kOfxImageComponentRGBA;
}

std::string frameName(double time) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", time);
  return buf;
}

}  // namespace

Instance::Instance(Plugin& plugin, const Effect& descriptor, const ProjectSettings& project)
    : Effect(&plugin, descriptor, true), project_(project), time_(project.firstFrame) {
  for (const auto& clip : descriptor.clips()) {
    clips_.push_back(std::make_unique<Clip>(this, *clip));
  }
  for (const auto& param : params().params()) param->setClock(&time_);
}

Status Instance::create(Plugin& plugin, const std::string& context, const ProjectSettings& project,
                        const std::map<std::string, std::shared_ptr<ClipSource>>& inputs,
                        std::unique_ptr<Instance>* out) {
  Effect* descriptor = nullptr;
  Status status = plugin.describeInContext(context, &descriptor);
  if (!status.ok()) return status;
  if (project.width <= 0 || project.height <= 0) {
    return Status::error("the project has no size; give input images or a size");
  }
  std::unique_ptr<Instance> instance(new Instance(plugin, *descriptor, project));
  for (const auto& [name, source] : inputs) {
    Clip* clip = instance->clip(name);
    if (!clip || clip->isOutput()) {
      return Status::error("plug-in " + plugin.id() + " has no input clip '" + name + "'");
    }
    clip->source = source;
    clip->props().set(kOfxImageClipPropConnected, 1);
  }
  for (const auto& clip : instance->clips()) {
    if (!clip->isOutput() && !clip->source && !clip->optional()) {
      return Status::error("plug-in " + plugin.id() + " needs an image on clip '" + clip->name() +
                           "'; give one with --clip " + clip->name() + "=FILE");
    }
  }
  if (Clip* output = instance->clip(kOfxImageEffectOutputClipName)) {
    output->props().set(kOfxImageClipPropConnected, 1);
  } else {
    return Status::error("plug-in " + plugin.id() + " defined no Output clip in the " +
                         contextLabel(context) + " context");
  }
  instance->setupProject();
  instance->convertNormalisedDefaults();
  // Clip preferences before creation too, so that clip properties are valid in every action.
  status = instance->clipPreferencesDefaults();
  if (!status.ok()) return status;

  OfxStatus result = instance->callAction(kOfxActionCreateInstance, nullptr, nullptr);
  if (!succeeded(result)) return instance->actionFailed("create an instance", result);
  instance->created_ = true;
  status = instance->clipPreferences();
  if (!status.ok()) return status;
  *out = std::move(instance);
  return Status::success();
}

Instance::~Instance() {
  if (created_) callAction(kOfxActionDestroyInstance, nullptr, nullptr);
  std::lock_guard<std::mutex> lock(imagesMutex_);
  if (!liveImages_.empty()) {
    debugLog("%zu images were never released by %s", liveImages_.size(), plugin()->id().c_str());
  }
}

void Instance::setupProject() {
  PropertySet& p = props();
  defineEffectInstanceProps(p);
  p.set(kOfxImageEffectPropContext, context());
  p.setDoubles(kOfxImageEffectPropProjectSize, {double(project_.width), double(project_.height)});
  p.setDoubles(kOfxImageEffectPropProjectExtent, {double(project_.width), double(project_.height)});
  p.setDoubles(kOfxImageEffectPropProjectOffset, {0.0, 0.0});
  p.set(kOfxImageEffectPropProjectPixelAspectRatio, project_.pixelAspectRatio);
  p.set(kOfxImageEffectInstancePropEffectDuration, project_.lastFrame - project_.firstFrame + 1.0);
  p.set(kOfxImageEffectPropFrameRate, project_.frameRate);
  p.setPointerValue(kOfxImageEffectPropPluginHandle,
                    plugin()->descriptor() ? plugin()->descriptor()->handle() : nullptr);
  for (const auto& clip : clips()) {
    PropertySet& c = clip->props();
    c.set(kOfxImageEffectPropFrameRate, project_.frameRate);
    c.set(kOfxImageEffectPropUnmappedFrameRate, project_.frameRate);
    c.setDoubles(kOfxImageEffectPropFrameRange, {project_.firstFrame, project_.lastFrame});
    c.setDoubles(kOfxImageEffectPropUnmappedFrameRange, {project_.firstFrame, project_.lastFrame});
    c.set(kOfxImagePropPixelAspectRatio, project_.pixelAspectRatio);
  }
  time_ = project_.firstFrame;
}

// Spatial double parameters may give defaults as fractions of the project
// (kOfxParamCoordinatesNormalised); the host turns them into canonical coordinates.
void Instance::convertNormalisedDefaults() {
  for (const auto& param : params().params()) {
    PropertySet& p = param->props();
    if (p.stringAt(kOfxParamPropDefaultCoordinateSystem) != kOfxParamCoordinatesNormalised)
      continue;
    std::string type = p.stringAt(kOfxParamPropDoubleType);
    double w = project_.width, h = project_.height;
    std::vector<double> scale, offset;
    if (type == kOfxParamDoubleTypeX || type == kOfxParamDoubleTypeXAbsolute) {
      scale = {w};
    } else if (type == kOfxParamDoubleTypeY || type == kOfxParamDoubleTypeYAbsolute) {
      scale = {h};
    } else if (type == kOfxParamDoubleTypeXY || type == kOfxParamDoubleTypeXYAbsolute) {
      scale = {w, h};
    } else {
      continue;
    }
    for (const char* name : {kOfxParamPropDefault, kOfxParamPropMin, kOfxParamPropMax,
                             kOfxParamPropDisplayMin, kOfxParamPropDisplayMax}) {
      std::vector<double> v = p.doubles(name);
      for (std::size_t i = 0; i < v.size() && i < scale.size(); ++i) {
        if (std::fabs(v[i]) < DBL_MAX) v[i] *= scale[i];
      }
      if (!v.empty()) p.setDoubles(name, v);
    }
    param->setStaticValue(param->defaultValue());
  }
}

Status Instance::clipPreferencesDefaults() {
  std::string depth = bestDepth(supportedPixelDepths());
  std::string sourceComponents = kOfxImageComponentRGBA;
  for (const auto& clip : clips()) {
    PropertySet& c = clip->props();
    std::string components = bestComponents(clip->supportedComponents(), sourceComponents);
    c.set(kOfxImageEffectPropComponents, components);
    c.set(kOfxImageEffectPropPixelDepth, depth);
    c.set(kOfxImageClipPropUnmappedComponents, std::string(kOfxImageComponentRGBA));
    c.set(kOfxImageClipPropUnmappedPixelDepth, std::string(kOfxBitDepthFloat));
    c.set(kOfxImageEffectPropPreMultiplication, std::string(kOfxImagePreMultiplied));
  }
  return Status::success();
}

Status Instance::clipPreferences() {
  PropertySet out("clip preferences");
  for (const auto& clip : clips()) {
    const PropertySet& c = clip->props();
    out.defineString(kOfxImageClipPropComponentsPrefix + clip->name(), 1,
                     {c.stringAt(kOfxImageEffectPropComponents)});
    out.defineString(kOfxImageClipPropDepthPrefix + clip->name(), 1,
                     {c.stringAt(kOfxImageEffectPropPixelDepth)});
    out.defineDouble(kOfxImageClipPropPARPrefix + clip->name(), 1, {project_.pixelAspectRatio});
  }
  out.defineDouble(kOfxImageEffectPropFrameRate, 1, {project_.frameRate});
  out.defineString(kOfxImageEffectPropPreMultiplication, 1, {kOfxImagePreMultiplied});
  out.defineInt(kOfxImageClipPropContinuousSamples, 1, {0});
  out.defineInt(kOfxImageEffectFrameVarying, 1, {0});
  out.defineString(kOfxImageClipPropFieldOrder, 1, {kOfxImageFieldNone});

  OfxStatus result = callAction(kOfxImageEffectActionGetClipPreferences, nullptr, &out);
  if (!succeeded(result)) return actionFailed("give its clip preferences", result);

  std::string firstDepth;
  for (const auto& clip : clips()) {
    std::string components = out.stringAt(kOfxImageClipPropComponentsPrefix + clip->name());
    std::string depth = out.stringAt(kOfxImageClipPropDepthPrefix + clip->name());
    if (componentCount(components) == 0 || bytesPerComponent(depth) == 0) {
      return Status::error("plug-in " + plugin()->id() + " asked for " + components + " " + depth +
                           " images on clip " + clip->name() +
                           ", which this host does not provide (it provides RGBA, RGB and Alpha "
                           "in float, 16-bit and 8-bit)");
    }
    if (!supportsMultipleClipDepths() && clip->connected()) {
      if (firstDepth.empty()) firstDepth = depth;
      depth = firstDepth;
    }
    clip->props().set(kOfxImageEffectPropComponents, components);
    clip->props().set(kOfxImageEffectPropPixelDepth, depth);
  }
  if (Clip* output = clip(kOfxImageEffectOutputClipName)) {
    output->props().set(
        kOfxImageEffectPropPreMultiplication,
        out.stringAt(kOfxImageEffectPropPreMultiplication, 0, kOfxImagePreMultiplied));
  }
  return Status::success();
}

Status Instance::paramsChanged(const std::vector<std::string>& names, double time) {
  if (names.empty()) return Status::success();
  time_ = time;
  PropertySet bracket("instance-changed bracket arguments");
  bracket.defineString(kOfxPropChangeReason, 1, {kOfxChangeUserEdited});
  OfxStatus result = callAction(kOfxActionBeginInstanceChanged, &bracket, nullptr);
  if (!succeeded(result)) return actionFailed("begin a parameter change", result);
  for (const auto& name : names) {
    PropertySet in("instance-changed arguments");
    in.defineString(kOfxPropType, 1, {kOfxTypeParameter});
    in.defineString(kOfxPropName, 1, {name});
    in.defineString(kOfxPropChangeReason, 1, {kOfxChangeUserEdited});
    in.defineDouble(kOfxPropTime, 1, {time});
    in.defineDouble(kOfxImageEffectPropRenderScale, 2, {1.0, 1.0});
    result = callAction(kOfxActionInstanceChanged, &in, nullptr);
    if (!succeeded(result)) return actionFailed("accept the value of parameter " + name, result);
  }
  result = callAction(kOfxActionEndInstanceChanged, &bracket, nullptr);
  if (!succeeded(result)) return actionFailed("end a parameter change", result);
  return clipPreferences();
}

void Instance::defineSequenceArgs(PropertySet& args, double first, double last, double step) const {
  args.defineDouble(kOfxImageEffectPropFrameRange, 2, {first, last});
  args.defineDouble(kOfxImageEffectPropFrameStep, 1, {step});
  args.defineInt(kOfxPropIsInteractive, 1, {0});
  args.defineDouble(kOfxImageEffectPropRenderScale, 2, {1.0, 1.0});
  args.defineInt(kOfxImageEffectPropSequentialRenderStatus, 1, {1});
  args.defineInt(kOfxImageEffectPropInteractiveRenderStatus, 1, {0});
  args.defineInt(kOfxImageEffectPropRenderQualityDraft, 1, {0});
  args.defineInt(kOfxImageEffectPropOpenGLEnabled, 1, {0});
}

Status Instance::beginSequence(double first, double last, double step) {
  Status status = clipPreferences();
  if (!status.ok()) return status;
  PropertySet in("begin-sequence arguments");
  defineSequenceArgs(in, first, last, step);
  time_ = first;
  OfxStatus result = callAction(kOfxImageEffectActionBeginSequenceRender, &in, nullptr);
  if (!succeeded(result))
    return actionFailed("begin rendering frames " + frameName(first) + "-" + frameName(last),
                        result);
  return Status::success();
}

Status Instance::endSequence() {
  PropertySet in("end-sequence arguments");
  defineSequenceArgs(in, project_.firstFrame, project_.lastFrame, 1.0);
  OfxStatus result = callAction(kOfxImageEffectActionEndSequenceRender, &in, nullptr);
  if (!succeeded(result)) return actionFailed("end its render sequence", result);
  return Status::success();
}

OfxRectD Instance::inputRegion(const Clip& clip) const {
  if (!clip.source) return {0, 0, 0, 0};
  return {0.0, 0.0, double(clip.source->width()), double(clip.source->height())};
}

OfxRectD Instance::defaultRegionOfDefinition(double) {
  OfxRectD project{0.0, 0.0, double(project_.width), double(project_.height)};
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

Status Instance::regionOfDefinition(double time, OfxRectD* rod) {
  OfxRectD fallback = defaultRegionOfDefinition(time);
  PropertySet in("region-of-definition arguments");
  in.defineDouble(kOfxPropTime, 1, {time});
  in.defineDouble(kOfxImageEffectPropRenderScale, 2, {1.0, 1.0});
  PropertySet out("region-of-definition results");
  out.defineDouble(kOfxImageEffectPropRegionOfDefinition, 4, rectValues(fallback));
  OfxStatus result = callAction(kOfxImageEffectActionGetRegionOfDefinition, &in, &out);
  if (!succeeded(result))
    return actionFailed("give its region of definition at frame " + frameName(time), result);
  *rod = result == kOfxStatOK ? rectFrom(out.doubles(kOfxImageEffectPropRegionOfDefinition))
                              : fallback;
  return Status::success();
}

OfxStatus Instance::clipRegionOfDefinition(Clip* c, double time, OfxRectD* rod) {
  if (c->isOutput()) {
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
  *out = Image(project_.width, project_.height, 4, 0.0f);
  OfxRectD rod;
  Status status = regionOfDefinition(time, &rod);
  if (!status.ok()) return status;
  PixelRect window = pixelsOf(rod).intersect(out->rect());
  if (window.empty()) return Status::success();  // nothing defined inside the frame

  PropertySet identityIn("is-identity arguments");
  identityIn.defineDouble(kOfxPropTime, 1, {time});
  identityIn.defineString(kOfxImageEffectPropFieldToRender, 1, {kOfxImageFieldNone});
  identityIn.defineInt(kOfxImageEffectPropRenderWindow, 4, rectValues(window));
  identityIn.defineDouble(kOfxImageEffectPropRenderScale, 2, {1.0, 1.0});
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
  roiIn.defineDouble(kOfxImageEffectPropRenderScale, 2, {1.0, 1.0});
  OfxRectD windowD{double(window.x1), double(window.y1), double(window.x2), double(window.y2)};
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
  target_->pixels.assign(
      std::size_t(window.width()) * std::size_t(window.height()) *
          std::size_t(componentCount(target_->components) * bytesPerComponent(target_->depth)),
      0);
  int strips = supportsTiles() ? std::max(1, std::min(tiles, window.height())) : 1;
  lastTiles_ = strips;
  for (int i = 0; i < strips && status.ok(); ++i) {
    status = renderStrip(time, stripOf(window, i, strips));
  }
  if (status.ok()) {
    unpackPixels(target_->pixels.data(), window, target_->components, target_->depth, out);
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
  in.defineDouble(kOfxImageEffectPropRenderScale, 2, {1.0, 1.0});
  in.defineInt(kOfxImageEffectPropSequentialRenderStatus, 1, {1});
  in.defineInt(kOfxImageEffectPropInteractiveRenderStatus, 1, {0});
  in.defineInt(kOfxImageEffectPropRenderQualityDraft, 1, {0});
  in.defineInt(kOfxImageEffectPropOpenGLEnabled, 1, {0});
  OfxStatus result = callAction(kOfxImageEffectActionRender, &in, nullptr);
  if (!succeeded(result)) return actionFailed("render frame " + frameName(time), result);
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
  Status status = c->source->frame(time, &image);
  if (!status.ok()) return status;
  PixelRect area = window.intersect(image->rect());
  for (int y = area.y1; y < area.y2; ++y) {
    std::memcpy(out->at(area.x1, y), image->at(area.x1, y),
                std::size_t(area.width()) * 4 * sizeof(float));
  }
  return Status::success();
}

OfxStatus Instance::getImage(Clip* c, double time, PropertySet** imageOut) {
  auto image = std::make_unique<ImageObject>();
  image->owner = this;
  image->setWhat("image of clip " + c->name());
  PixelRect bounds, rod;
  std::string components = c->components(), depth = c->pixelDepth();
  void* data = nullptr;
  std::string identity;
  std::string premultiplication = kOfxImagePreMultiplied;
  if (c->isOutput()) {
    if (!target_) return kOfxStatFailed;  // outside a render
    bounds = rod = target_->bounds;
    components = target_->components;
    depth = target_->depth;
    premultiplication = target_->premultiplication;
    data = target_->pixels.data();
    identity = "Output@" + frameName(time);
  } else {
    if (!c->source) return kOfxStatFailed;
    std::shared_ptr<const Image> frame;
    Status status = c->source->frame(time, &frame);
    if (!status.ok()) {
      postMessage(kOfxMessageError, status.message());
      return kOfxStatFailed;
    }
    bounds = rod = frame->rect();
    if (components == kOfxImageComponentRGBA && depth == kOfxBitDepthFloat) {
      data = const_cast<float*>(frame->pixels.data());  // plug-ins only read inputs
      image->keepAlive = frame;
    } else {
      packPixels(*frame, bounds, components, depth, &image->pixels);
      data = image->pixels.data();
    }
    identity = c->name() + ":" + c->source->identity(time) + ":" + components + ":" + depth;
  }
  int rowBytes = bounds.width() * componentCount(components) * bytesPerComponent(depth);
  PropertySet& p = *image;
  p.defineString(kOfxPropType, 1, {kOfxTypeImage});
  p.definePointer(kOfxImagePropData);
  p.setPointerValue(kOfxImagePropData, data);
  p.defineInt(kOfxImagePropBounds, 4, rectValues(bounds));
  p.defineInt(kOfxImagePropRegionOfDefinition, 4, rectValues(rod));
  p.defineInt(kOfxImagePropRowBytes, 1, {rowBytes});
  p.defineString(kOfxImageEffectPropPixelDepth, 1, {depth});
  p.defineString(kOfxImageEffectPropComponents, 1, {components});
  p.defineString(kOfxImageEffectPropPreMultiplication, 1, {premultiplication});
  p.defineDouble(kOfxImageEffectPropRenderScale, 2, {1.0, 1.0});
  p.defineDouble(kOfxImagePropPixelAspectRatio, 1, {project_.pixelAspectRatio});
  p.defineString(kOfxImagePropField, 1, {kOfxImageFieldNone});
  p.defineString(kOfxImagePropUniqueIdentifier, 1, {identity});
  PropertySet* raw = image.get();
  {
    std::lock_guard<std::mutex> lock(imagesMutex_);
    liveImages_[raw] = std::move(image);
  }
  *imageOut = raw;
  return kOfxStatOK;
}

OfxStatus Instance::releaseImage(PropertySet* image) {
  std::lock_guard<std::mutex> lock(imagesMutex_);
  return liveImages_.erase(image) ? kOfxStatOK : kOfxStatErrBadHandle;
}

void Instance::releaseLeakedImages(double time) {
  std::lock_guard<std::mutex> lock(imagesMutex_);
  // Output images point into the render target, which is gone: those must not outlive it.
  for (auto it = liveImages_.begin(); it != liveImages_.end();) {
    ++leaked_;
    debugLog("plug-in %s did not release an %s at frame %g", plugin()->id().c_str(),
             it->first->what().c_str(), time);
    it = liveImages_.erase(it);
  }
}

OfxStatus Instance::callAction(const char* action, PropertySet* in, PropertySet* out) {
  OfxStatus result = plugin()->call(action, handle(), in, out);
  if (succeeded(result)) flushMessages();
  return result;
}

// Errors a plug-in posts during an action are held until the action's result is known: a
// failure reports them in its one error line; a success shows them as they came.
void Instance::flushMessages() {
  std::vector<std::string> errors;
  {
    std::lock_guard<std::mutex> lock(messageMutex_);
    errors.swap(pendingErrors_);
    if (!persistentShown_ && !persistent_.empty()) errors.push_back(persistent_);
    persistentShown_ = true;
  }
  for (const auto& text : errors)
    plugin()->host().ui().message(plugin()->id(), kOfxMessageError, text);
}

void Instance::postMessage(const std::string& type, const std::string& text) {
  std::lock_guard<std::mutex> lock(messageMutex_);
  if (type == kOfxMessageError || type == kOfxMessageFatal) pendingErrors_.push_back(text);
}

void Instance::setPersistentMessage(const std::string& type, const std::string& text) {
  {
    std::lock_guard<std::mutex> lock(messageMutex_);
    persistentType_ = type;
    persistent_ = text;
    // Warnings and notes show at once; errors wait for the action's result (flushMessages).
    persistentShown_ = type != kOfxMessageError;
  }
  if (type != kOfxMessageError) plugin()->host().ui().message(plugin()->id(), type, text);
}

void Instance::clearPersistentMessage() {
  std::lock_guard<std::mutex> lock(messageMutex_);
  persistentType_.clear();
  persistent_.clear();
  persistentShown_ = true;
}

Status Instance::actionFailed(const std::string& what, OfxStatus status) {
  std::string said;
  {
    std::lock_guard<std::mutex> lock(messageMutex_);
    if (!persistent_.empty() && persistentType_ != kOfxMessageMessage) {
      said = persistent_;
    } else if (!pendingErrors_.empty()) {
      said = pendingErrors_.back();
    }
    pendingErrors_.clear();
    persistentShown_ = true;
  }
  if (said.empty()) said = plugin()->host().takeLastError();
  std::string message = "plug-in " + plugin()->id() + " failed to " + what;
  message += said.empty() ? std::string(" (") + statusName(status) + ", no message)" : ": " + said;
  return Status::error(message);
}

}  // namespace crackfx::host
