// OFX clips (OfxImageClipHandle) and the images they hand out (clipGetImage). Input images come
// from a ClipSource that the program around the host provides; the host converts them to the
// components and depth the plug-in asked for.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "crackfx/image.h"
#include "crackfx/status.h"
#include "ofx/property_set.h"
#include "ofxImageEffect.h"

namespace crackfx::host {

class Effect;

// The frames of one input clip: RGBA float, premultiplied scene-linear, row 0 at the bottom,
// pixel (0, 0) at canonical (0, 0). Implementations must be safe to call from several threads.
class ClipSource {
 public:
  virtual ~ClipSource() = default;
  virtual Status frame(double time, std::shared_ptr<const Image>* image) = 0;
  // Names the content of frame(time): equal names mean equal pixels.
  virtual std::string identity(double time) const = 0;
  // Size in pixels of every frame (the clip's region of definition).
  virtual int width() const = 0;
  virtual int height() const = 0;
  // The pixel aspect ratio the frames were made for (pixel width / height; from the file).
  // The host gives clips the project's: this is what a program compares it with.
  virtual double pixelAspectRatio() const { return 1.0; }
  // Channels of every frame: 4 (RGBA), or 1 (a matte's alpha alone, given as Alpha to a clip
  // that supports it and expanded to R = G = B = A for one that does not).
  virtual int channels() const { return 4; }
};

// A still image (the same pixels at every time), held in memory.
class StillSource : public ClipSource {
 public:
  StillSource(std::shared_ptr<const Image> image, std::string name, double pixelAspectRatio = 1.0);
  Status frame(double time, std::shared_ptr<const Image>* image) override;
  std::string identity(double time) const override { return name_; }
  int width() const override { return image_->width; }
  int height() const override { return image_->height; }
  double pixelAspectRatio() const override { return pixelAspectRatio_; }
  int channels() const override { return image_->channels; }

 private:
  std::shared_ptr<const Image> image_;
  std::string name_;
  double pixelAspectRatio_;
};

class Clip {
 public:
  Clip(Effect* owner, std::string name);        // a descriptor
  Clip(Effect* owner, const Clip& descriptor);  // an instance of that descriptor
  ~Clip() { magic_ = 0; }

  OfxImageClipHandle handle() { return reinterpret_cast<OfxImageClipHandle>(this); }
  static Clip* fromHandle(OfxImageClipHandle handle);

  const std::string& name() const { return name_; }
  Effect* owner() const { return owner_; }
  PropertySet& props() { return props_; }
  const PropertySet& props() const { return props_; }
  bool isOutput() const { return name_ == kOfxImageEffectOutputClipName; }
  bool optional() const { return props_.intAt(kOfxImageClipPropOptional) != 0; }
  bool isMask() const { return props_.intAt(kOfxImageClipPropIsMask) != 0; }
  std::vector<std::string> supportedComponents() const {
    return props_.strings(kOfxImageEffectPropSupportedComponents);
  }
  bool connected() const { return props_.intAt(kOfxImageClipPropConnected) != 0; }
  std::string components() const { return props_.stringAt(kOfxImageEffectPropComponents); }
  std::string pixelDepth() const { return props_.stringAt(kOfxImageEffectPropPixelDepth); }

  // Inputs of an instance: where the pixels come from (null: not connected).
  std::shared_ptr<ClipSource> source;

 private:
  static constexpr unsigned kMagic = 0x0f5ec11b;
  unsigned magic_ = kMagic;
  Effect* owner_;
  std::string name_;
  PropertySet props_;
};

// Bytes per pixel of OFX components and depth; 0 for values the host does not handle.
int componentCount(const std::string& components);
int bytesPerComponent(const std::string& depth);

// Converts premultiplied RGBA float rows of `src` within `rect` to `components`/`depth` pixels
// in `dst` (rows bottom to top, tightly packed over `rect`).
void packPixels(const Image& src, const PixelRect& rect, const std::string& components,
                const std::string& depth, std::vector<unsigned char>* dst);
// The inverse: pixels over `rect` in `components`/`depth` into RGBA float `dst` (same size as
// the frame). Alpha-only becomes grey premultiplied (R = G = B = A); RGB becomes opaque.
void unpackPixels(const unsigned char* src, const PixelRect& rect, const std::string& components,
                  const std::string& depth, Image* dst);

}  // namespace crackfx::host
