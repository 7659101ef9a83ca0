// The images clipGetImage hands out and clipReleaseImage takes back.
#include <map>
#include <mutex>

#include "ofx/debug.h"
#include "ofx/instance.h"
#include "ofx/instance_util.h"
#include "ofx/plugin.h"

namespace crackfx::host {
using namespace detail;
namespace {

// Every image handed out and not yet released, with the instance that owns it: a released
// handle is only ever looked up here, never dereferenced.
std::mutex gOwnersMutex;
std::map<const PropertySet*, Instance*> gOwners;

}  // namespace
OfxStatus Instance::getImage(Clip* c, double time, PropertySet** imageOut) {
  auto image = std::make_unique<ImageObject>();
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
    data = target_->data;
    identity = "Output@" + frameName(time);
  } else {
    if (!c->source) return kOfxStatFailed;
    std::shared_ptr<const Image> frame;
    Status status = inputFrame(*c, time, &frame);
    if (!status.ok()) {
      noteHostError(status.message());
      return kOfxStatFailed;
    }
    bounds = rod = frame->rect();
    const bool same =
        components == (frame->channels == 1 ? kOfxImageComponentAlpha : kOfxImageComponentRGBA);
    if (same && depth == kOfxBitDepthFloat) {
      data = const_cast<float*>(frame->pixels.data());  // plug-ins only read inputs
      image->keepAlive = frame;
    } else {
      packPixels(*frame, bounds, components, depth, &image->pixels);
      data = image->pixels.data();
    }
    identity = c->name() + ":" + c->source->identity(time) + ":" + components + ":" + depth;
    if (scale_ != 1.0) identity += "@" + frameName(scale_);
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
  p.defineDouble(kOfxImageEffectPropRenderScale, 2, {scale_, scale_});
  p.defineDouble(kOfxImagePropPixelAspectRatio, 1, {project_.pixelAspectRatio});
  p.defineString(kOfxImagePropField, 1, {kOfxImageFieldNone});
  p.defineString(kOfxImagePropUniqueIdentifier, 1, {identity});
  PropertySet* raw = image.get();
  {
    std::lock_guard<std::mutex> lock(imagesMutex_);
    liveImages_[raw] = std::move(image);
  }
  {
    std::lock_guard<std::mutex> lock(gOwnersMutex);
    gOwners[raw] = this;
  }
  *imageOut = raw;
  return kOfxStatOK;
}

// Lock order: gOwnersMutex, then an instance's imagesMutex_.
OfxStatus Instance::releaseImage(PropertySet* image) {
  std::lock_guard<std::mutex> owners(gOwnersMutex);
  auto found = gOwners.find(image);
  if (!image || found == gOwners.end()) return kOfxStatErrBadHandle;
  Instance* owner = found->second;
  gOwners.erase(found);
  std::lock_guard<std::mutex> lock(owner->imagesMutex_);
  owner->liveImages_.erase(image);
  return kOfxStatOK;
}

void Instance::releaseLeakedImages(double time) {
  std::lock_guard<std::mutex> owners(gOwnersMutex);
  std::lock_guard<std::mutex> lock(imagesMutex_);
  // Output images point into the render target, which is gone: those must not outlive it.
  for (auto it = liveImages_.begin(); it != liveImages_.end();) {
    ++leaked_;
    debugLog("plug-in %s did not release an %s at frame %g", plugin()->id().c_str(),
             it->first->what().c_str(), time);
    gOwners.erase(it->first);
    it = liveImages_.erase(it);
  }
}

}  // namespace crackfx::host
