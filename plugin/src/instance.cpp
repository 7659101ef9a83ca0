#include "instance.h"

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "messages.h"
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
  std::map<OfxImageEffectHandle, std::unique_ptr<Instance>> instances;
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

Instance* instanceOf(OfxImageEffectHandle handle) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  auto it = r.instances.find(handle);
  return it == r.instances.end() ? nullptr : it->second.get();
}

void destroyAllInstances() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.instances.clear();
}

// CreateInstance may answer only OK, Failed, ErrFatal or ErrMemory: anything else the host's
// suites report becomes Failed, with a message saying what was missing.
OfxStatus createInstance(OfxImageEffectHandle handle) {
  auto instance = std::make_unique<Instance>();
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
  std::unique_ptr<Instance> instance;
  {
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    auto it = r.instances.find(handle);
    if (it != r.instances.end()) {
      instance = std::move(it->second);
      r.instances.erase(it);
    }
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

OfxStatus getRegionOfDefinition(Instance& instance, const Properties& inArgs,
                                const Properties& outArgs) {
  if (!instance.connected(ClipId::Source)) return kOfxStatReplyDefault;
  OfxRectD rod{0, 0, 0, 0};
  const OfxTime time = inArgs.getDouble(kOfxPropTime);
  // Without the Source's region the host's default (the Source's, or the inputs' union) holds.
  if (suites().imageEffect->clipGetRegionOfDefinition(instance.clip(ClipId::Source), time, &rod) !=
      kOfxStatOK) {
    return kOfxStatReplyDefault;
  }
  const double values[4] = {rod.x1, rod.y1, rod.x2, rod.y2};
  outArgs.setDoubles(kOfxImageEffectPropRegionOfDefinition, values, 4);
  return kOfxStatOK;
}

// The whole of every input: the mattes' outlines, the cells and the simulation depend on all of
// the object, whatever part of the frame is rendered.
OfxStatus getRegionsOfInterest(Instance& instance, const Properties& inArgs,
                               const Properties& outArgs) {
  const OfxTime time = inArgs.getDouble(kOfxPropTime);
  for (const ClipSpec& spec : clipSpecs()) {
    if (!isInput(spec) || !instance.connected(spec.id)) continue;
    OfxRectD rod{0, 0, 0, 0};
    if (suites().imageEffect->clipGetRegionOfDefinition(instance.clip(spec.id), time, &rod) !=
        kOfxStatOK) {
      continue;
    }
    const double values[4] = {rod.x1, rod.y1, rod.x2, rod.y2};
    outArgs.setDoubles((kOfxImageClipPropRoIPrefix + std::string(spec.name)).c_str(), values, 4);
  }
  return kOfxStatOK;
}

}  // namespace crackfx::ofx
