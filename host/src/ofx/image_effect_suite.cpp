// The image effect suite: effect and clip handles, images, abort, image memory.
#include <cstdlib>
#include <new>

#include "ofx/effect.h"
#include "ofx/host.h"
#include "ofx/instance.h"
#include "ofx/suites.h"

struct OfxImageMemoryStruct {
  static constexpr unsigned kMagic = 0x0f5e1a9e;
  unsigned magic = kMagic;
  void* data = nullptr;
  int locks = 0;
};

namespace crackfx::host {
namespace {

OfxStatus getPropertySet(OfxImageEffectHandle handle, OfxPropertySetHandle* props) {
  Effect* effect = Effect::fromHandle(handle);
  if (!effect || !props) return kOfxStatErrBadHandle;
  *props = effect->props().handle();
  return kOfxStatOK;
}

OfxStatus getParamSet(OfxImageEffectHandle handle, OfxParamSetHandle* params) {
  Effect* effect = Effect::fromHandle(handle);
  if (!effect || !params) return kOfxStatErrBadHandle;
  *params = effect->params().handle();
  return kOfxStatOK;
}

OfxStatus clipDefine(OfxImageEffectHandle handle, const char* name, OfxPropertySetHandle* props) {
  Effect* effect = Effect::fromHandle(handle);
  if (!effect || !name || effect->asInstance()) return kOfxStatErrBadHandle;
  Clip* clip = nullptr;
  OfxStatus status = effect->defineClip(name, &clip);
  if (status != kOfxStatOK) return status;
  if (props) *props = clip->props().handle();
  return kOfxStatOK;
}

OfxStatus clipGetHandle(OfxImageEffectHandle handle, const char* name, OfxImageClipHandle* clip,
                        OfxPropertySetHandle* props) {
  Effect* effect = Effect::fromHandle(handle);
  if (!effect || !name || !clip) return kOfxStatErrBadHandle;
  Clip* found = effect->clip(name);
  if (!found) return kOfxStatErrUnknown;
  *clip = found->handle();
  if (props) *props = found->props().handle();
  return kOfxStatOK;
}

OfxStatus clipGetPropertySet(OfxImageClipHandle handle, OfxPropertySetHandle* props) {
  Clip* clip = Clip::fromHandle(handle);
  if (!clip || !props) return kOfxStatErrBadHandle;
  *props = clip->props().handle();
  return kOfxStatOK;
}

OfxStatus clipGetImage(OfxImageClipHandle handle, OfxTime time, const OfxRectD*,
                       OfxPropertySetHandle* image) {
  Clip* clip = Clip::fromHandle(handle);
  if (!clip || !image || !clip->owner() || !clip->owner()->asInstance())
    return kOfxStatErrBadHandle;
  PropertySet* set = nullptr;
  OfxStatus status = clip->owner()->asInstance()->getImage(clip, time, &set);
  *image = status == kOfxStatOK ? set->handle() : nullptr;
  return status;
}

OfxStatus clipReleaseImage(OfxPropertySetHandle handle) {
  return Instance::releaseImage(PropertySet::fromHandle(handle));
}

OfxStatus clipGetRegionOfDefinition(OfxImageClipHandle handle, OfxTime time, OfxRectD* bounds) {
  Clip* clip = Clip::fromHandle(handle);
  if (!clip || !bounds || !clip->owner() || !clip->owner()->asInstance())
    return kOfxStatErrBadHandle;
  return clip->owner()->asInstance()->clipRegionOfDefinition(clip, time, bounds);
}

int abortRender(OfxImageEffectHandle) {
  HostRuntime* host = HostRuntime::current();
  return host && host->ui().aborted() ? 1 : 0;
}

OfxImageMemoryStruct* memoryOf(OfxImageMemoryHandle handle) {
  return handle && handle->magic == OfxImageMemoryStruct::kMagic ? handle : nullptr;
}

OfxStatus imageMemoryAlloc(OfxImageEffectHandle, size_t bytes, OfxImageMemoryHandle* handle) {
  if (!handle) return kOfxStatErrBadHandle;
  auto* memory = new (std::nothrow) OfxImageMemoryStruct();
  if (!memory || ::posix_memalign(&memory->data, 64, bytes ? bytes : 1) != 0) {
    delete memory;
    *handle = nullptr;
    return kOfxStatErrMemory;
  }
  *handle = memory;
  return kOfxStatOK;
}

OfxStatus imageMemoryFree(OfxImageMemoryHandle handle) {
  OfxImageMemoryStruct* memory = memoryOf(handle);
  if (!memory) return kOfxStatErrBadHandle;
  std::free(memory->data);
  memory->magic = 0;
  delete memory;
  return kOfxStatOK;
}

// Memory never moves here, so locking only counts.
OfxStatus imageMemoryLock(OfxImageMemoryHandle handle, void** data) {
  OfxImageMemoryStruct* memory = memoryOf(handle);
  if (!memory || !data) return kOfxStatErrBadHandle;
  ++memory->locks;
  *data = memory->data;
  return kOfxStatOK;
}

OfxStatus imageMemoryUnlock(OfxImageMemoryHandle handle) {
  OfxImageMemoryStruct* memory = memoryOf(handle);
  if (!memory) return kOfxStatErrBadHandle;
  if (memory->locks > 0) --memory->locks;
  return kOfxStatOK;
}

const OfxImageEffectSuiteV1 kSuite = {
    getPropertySet,     getParamSet,      clipDefine,       clipGetHandle,
    clipGetPropertySet, clipGetImage,     clipReleaseImage, clipGetRegionOfDefinition,
    abortRender,        imageMemoryAlloc, imageMemoryFree,  imageMemoryLock,
    imageMemoryUnlock,
};

}  // namespace

const OfxImageEffectSuiteV1* imageEffectSuiteV1() {
  return &kSuite;
}

}  // namespace crackfx::host
