#include "instance.h"

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "messages.h"
#include "render.h"
#include "suites.h"

namespace crackfx::ofx {

namespace {

Properties effectProperties(OfxImageEffectHandle handle) {
  OfxPropertySetHandle props = nullptr;
  suites().imageEffect->getPropertySet(handle, &props);
  return Properties(props);
}

Properties clipProperties(OfxImageClipHandle clip) {
  OfxPropertySetHandle props = nullptr;
  suites().imageEffect->clipGetPropertySet(clip, &props);
  return Properties(props);
}

bool isInput(const ClipSpec& spec) {
  return spec.id != ClipId::Output;
}

// Every live instance by its handle. The instance data property points at the same objects
// (hosts expect it), but a host whose property suite fails at DestroyInstance, or that hands
// back another pointer, must not make the plug-in leak or follow a pointer it never made.
struct Registry {
  std::mutex mutex;
  std::map<OfxImageEffectHandle, std::shared_ptr<Instance>> instances;
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

bool Instance::connected(ClipId id) const {
  OfxImageClipHandle c = clip(id);
  return c != nullptr && clipProperties(c).getInt(kOfxImageClipPropConnected, 0) != 0;
}

std::shared_ptr<Instance> instanceOf(OfxImageEffectHandle handle) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  auto it = r.instances.find(handle);
  return it == r.instances.end() ? nullptr : it->second;
}

void destroyAllInstances() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.instances.clear();
}

// CreateInstance may answer only OK, Failed, ErrFatal or ErrMemory: anything else the host's
// suites report becomes Failed, with a message saying what was missing.
OfxStatus createInstance(OfxImageEffectHandle handle) {
  auto instance = std::make_shared<Instance>();
  instance->handle = handle;
  const Properties props = effectProperties(handle);
  instance->general = props.getString(kOfxImageEffectPropContext) == kOfxImageEffectContextGeneral;
  for (const ClipSpec& spec : clipSpecs()) {
    if (!clipInContext(spec, instance->general)) continue;
    OfxImageClipHandle clip = nullptr;
    if (OfxStatus s = suites().imageEffect->clipGetHandle(handle, spec.name, &clip, nullptr);
        s != kOfxStatOK) {
      if (s == kOfxStatErrMemory) return s;
      postError(handle, std::string("the host did not create the ") + spec.name +
                            " clip; recreate the node");
      return kOfxStatFailed;
    }
    instance->clips[static_cast<std::size_t>(spec.id)] = clip;
  }
  if (OfxStatus s = fetchParamHandles(handle, instance->params); s != kOfxStatOK) {
    if (s == kOfxStatErrMemory) return s;
    postError(handle, "the host gave the effect no parameters; recreate the node");
    return kOfxStatFailed;
  }
  if (props.set(kOfxPropInstanceData, static_cast<void*>(instance.get())) != kOfxStatOK) {
    postError(handle, "the host cannot keep the effect's instance data; recreate the node");
    return kOfxStatFailed;
  }
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.instances[handle] = std::move(instance);  // freed in destroyInstance, or at Unload
  return kOfxStatOK;
}

OfxStatus destroyInstance(OfxImageEffectHandle handle) {
  std::shared_ptr<Instance> instance;
  {
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    auto it = r.instances.find(handle);
    if (it != r.instances.end()) {
      instance = std::move(it->second);
      r.instances.erase(it);
    }
  }
  // Its sequences end with it: a simulation running ahead for them would keep a core busy. A
  // render still running stops (Instance::destroyed); the last holder frees the instance.
  if (instance) {
    instance->destroyed = true;
    endSequences(*instance);
  }
  effectProperties(handle).set(kOfxPropInstanceData, static_cast<void*>(nullptr));
  return kOfxStatOK;
}

OfxStatus getClipPreferences(Instance& instance, const Properties& outArgs) {
  for (const ClipSpec& spec : clipSpecs()) {
    if (isInput(spec) && !instance.connected(spec.id)) continue;
    const std::string name = spec.name;
    const char* components = kOfxImageComponentRGBA;
    if (spec.acceptsAlpha &&
        clipProperties(instance.clip(spec.id)).getString(kOfxImageClipPropUnmappedComponents) ==
            kOfxImageComponentAlpha) {
      components = kOfxImageComponentAlpha;  // a single-channel matte stays single-channel
    }
    outArgs.set((kOfxImageClipPropComponentsPrefix + name).c_str(), components);
    outArgs.set((kOfxImageClipPropDepthPrefix + name).c_str(), kOfxBitDepthFloat);
  }
  outArgs.set(kOfxImageEffectPropPreMultiplication, kOfxImagePreMultiplied);
  // Cracks grow and pieces fall with time even when no input or parameter changes.
  outArgs.set(kOfxImageEffectFrameVarying, 1);
  return kOfxStatOK;
}

bool projectExtent(const Instance& instance, OfxPointD& extent) {
  double v[2] = {0, 0};
  if (!effectProperties(instance.handle).getDoubles(kOfxImageEffectPropProjectExtent, v, 2)) {
    return false;
  }
  if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && v[0] > 0 && v[1] > 0)) return false;
  extent = {v[0], v[1]};
  return true;
}

namespace {

// The effect's frame in canonical coordinates: the project's extent, or without one the
// Source's region (false: neither is known, the host's default holds).
bool canonicalFrame(const Instance& instance, OfxTime time, OfxRectD& frame) {
  OfxPointD extent{0, 0};
  if (projectExtent(instance, extent)) {
    frame = {0, 0, extent.x, extent.y};
    return true;
  }
  return suites().imageEffect->clipGetRegionOfDefinition(instance.clip(ClipId::Source), time,
                                                         &frame) == kOfxStatOK;
}

void setRect(const Properties& props, const std::string& name, const OfxRectD& r) {
  const double values[4] = {r.x1, r.y1, r.x2, r.y2};
  props.setDoubles(name.c_str(), values, 4);
}

}  // namespace

// The project's frame whatever the inputs' regions: the pieces fall anywhere in it.
OfxStatus getRegionOfDefinition(Instance& instance, const Properties& inArgs,
                                const Properties& outArgs) {
  if (!instance.connected(ClipId::Source)) return kOfxStatReplyDefault;
  OfxRectD frame{0, 0, 0, 0};
  if (!canonicalFrame(instance, inArgs.getDouble(kOfxPropTime), frame)) {
    return kOfxStatReplyDefault;
  }
  setRect(outArgs, kOfxImageEffectPropRegionOfDefinition, frame);
  return kOfxStatOK;
}

// The whole frame of every input: the mattes' outlines, the cells and the simulation depend on
// all of the object, whatever part of the frame is rendered; nothing outside the frame is used.
OfxStatus getRegionsOfInterest(Instance& instance, const Properties& inArgs,
                               const Properties& outArgs) {
  const OfxTime time = inArgs.getDouble(kOfxPropTime);
  OfxPointD extent{0, 0};
  const bool project = projectExtent(instance, extent);
  for (const ClipSpec& spec : clipSpecs()) {
    if (!isInput(spec) || !instance.connected(spec.id)) continue;
    OfxRectD roi{0, 0, extent.x, extent.y};
    if (!project && suites().imageEffect->clipGetRegionOfDefinition(instance.clip(spec.id), time,
                                                                    &roi) != kOfxStatOK) {
      continue;
    }
    setRect(outArgs, kOfxImageClipPropRoIPrefix + std::string(spec.name), roi);
  }
  return kOfxStatOK;
}

}  // namespace crackfx::ofx
