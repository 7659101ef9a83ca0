// Creating and destroying an instance, clip preferences, parameter changes, render sequences
// and the plug-in's messages.
#include "ofx/instance.h"

#include <cfloat>
#include <cmath>
#include <cstring>

#include "ofx/debug.h"
#include "ofx/host.h"
#include "ofx/instance_util.h"
#include "ofx/plugin.h"
#include "ofx/standard_props.h"
#include "ofxOpenGLRender.h"

namespace crackfx::host {
using namespace detail;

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
  if (!(project.pixelAspectRatio >= 0.01 && project.pixelAspectRatio <= 100.0)) {
    return Status::error("the project's pixel aspect ratio must be a number from 0.01 to 100");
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
  // Images still out (fetched outside a render and never released) go with the instance.
  releaseLeakedImages(time_);
}

void Instance::setupProject() {
  PropertySet& p = props();
  defineEffectInstanceProps(p);
  p.set(kOfxImageEffectPropContext, context());
  // Project size and extent are canonical: the width in pixels times the pixel aspect ratio.
  OfxRectD extent = canonicalOf({0, 0, project_.width, project_.height}, project_.pixelAspectRatio);
  p.setDoubles(kOfxImageEffectPropProjectSize, {extent.x2, extent.y2});
  p.setDoubles(kOfxImageEffectPropProjectExtent, {extent.x2, extent.y2});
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
// (kOfxParamCoordinatesNormalised); the host turns them into canonical coordinates (fractions
// of the project's canonical size).
void Instance::convertNormalisedDefaults() {
  for (const auto& param : params().params()) {
    PropertySet& p = param->props();
    if (p.stringAt(kOfxParamPropDefaultCoordinateSystem) != kOfxParamCoordinatesNormalised)
      continue;
    std::string type = p.stringAt(kOfxParamPropDoubleType);
    double w = project_.width * project_.pixelAspectRatio, h = project_.height;  // canonical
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
    // What the clip's frames hold, when the plug-in takes it; else the best it takes.
    const bool alphaFrames = clip->source && clip->source->channels() == 1;
    std::string components = bestComponents(
        clip->supportedComponents(), alphaFrames ? kOfxImageComponentAlpha : sourceComponents);
    c.set(kOfxImageEffectPropComponents, components);
    c.set(kOfxImageEffectPropPixelDepth, depth);
    c.set(kOfxImageClipPropUnmappedComponents,
          std::string(alphaFrames ? kOfxImageComponentAlpha : kOfxImageComponentRGBA));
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
    in.defineDouble(kOfxImageEffectPropRenderScale, 2, {scale_, scale_});
    result = callAction(kOfxActionInstanceChanged, &in, nullptr);
    const Param* changed = param(name);
    const bool button = changed && changed->type() == kOfxParamTypePushButton;
    if (!succeeded(result)) {
      return actionFailed((button ? "carry out " : "accept the value of parameter ") + name,
                          result);
    }
  }
  result = callAction(kOfxActionEndInstanceChanged, &bracket, nullptr);
  if (!succeeded(result)) return actionFailed("end a parameter change", result);
  return clipPreferences();
}

void Instance::defineSequenceArgs(PropertySet& args, double first, double last, double step) const {
  args.defineDouble(kOfxImageEffectPropFrameRange, 2, {first, last});
  args.defineDouble(kOfxImageEffectPropFrameStep, 1, {step});
  args.defineInt(kOfxPropIsInteractive, 1, {0});
  args.defineDouble(kOfxImageEffectPropRenderScale, 2, {scale_, scale_});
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

OfxStatus Instance::callAction(const char* action, PropertySet* in, PropertySet* out) {
  {
    std::lock_guard<std::mutex> lock(messageMutex_);
    hostError_.clear();
  }
  OfxStatus result = plugin()->call(action, handle(), in, out);
  // A render that did without an image the host could not give fails by it (renderWindow):
  // that error is kept for it, not shown here as well.
  if (succeeded(result)) flushMessages(std::strcmp(action, kOfxImageEffectActionRender) != 0);
  return result;
}

std::string Instance::takeHostError() {
  std::lock_guard<std::mutex> lock(messageMutex_);
  std::string text;
  text.swap(hostError_);
  return text;
}

// Errors a plug-in posts during an action are held until the action's result is known: a
// failure reports them in its one error line; a success shows them as they came.
void Instance::flushMessages(bool withHostError) {
  std::vector<std::string> errors;
  {
    std::lock_guard<std::mutex> lock(messageMutex_);
    errors.swap(pendingErrors_);
    // A clip image the host could not give, which the plug-in then did without.
    if (withHostError && !hostError_.empty()) {
      errors.push_back(hostError_);
      hostError_.clear();
    }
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
  bool show = false;
  {
    std::lock_guard<std::mutex> lock(messageMutex_);
    persistentType_ = type;
    persistent_ = text;
    // Warnings and notes show at once, each once per instance; errors wait for the action's
    // result (flushMessages).
    persistentShown_ = type != kOfxMessageError;
    show = type != kOfxMessageError && shownPersistent_.emplace(type, text).second;
  }
  if (show) plugin()->host().ui().message(plugin()->id(), type, text);
}

void Instance::clearPersistentMessage() {
  std::lock_guard<std::mutex> lock(messageMutex_);
  persistentType_.clear();
  persistent_.clear();
  persistentShown_ = true;
}

void Instance::noteHostError(const std::string& text) {
  std::lock_guard<std::mutex> lock(messageMutex_);
  if (hostError_.empty()) hostError_ = text;
}

// One line: what failed, the host's own reason first (a clip image it could not give), then
// what the plug-in said (its persistent message, else its last error).
Status Instance::actionFailed(const std::string& what, OfxStatus status) {
  std::string said, hostSaid;
  {
    std::lock_guard<std::mutex> lock(messageMutex_);
    if (!persistent_.empty() && persistentType_ != kOfxMessageMessage) {
      said = persistent_;
    } else if (!pendingErrors_.empty()) {
      said = pendingErrors_.back();
    }
    pendingErrors_.clear();
    persistentShown_ = true;
    hostSaid.swap(hostError_);
  }
  if (said.empty()) said = plugin()->host().takeLastError();
  std::string message = "plug-in " + plugin()->id() + " failed to " + what;
  if (!hostSaid.empty()) {
    message += ": " + hostSaid + (said.empty() ? "" : " (the plug-in said: " + said + ")");
  } else if (!said.empty()) {
    message += ": " + said;
  } else if (status == kOfxStatErrMemory) {
    message +=
        ": it ran out of memory; give the render more (ulimit -v and -d, the cgroup's "
        "limit), or run fewer renders at once on this machine";
  } else {
    message += std::string(" (") + statusName(status) + ", no message)";
  }
  return Status::error(message);
}

}  // namespace crackfx::host
