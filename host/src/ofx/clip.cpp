#include "ofx/clip.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "ofx/standard_props.h"

namespace crackfx::host {

StillSource::StillSource(std::shared_ptr<const Image> image, std::string name,
                         double pixelAspectRatio)
    : image_(std::move(image)), name_(std::move(name)), pixelAspectRatio_(pixelAspectRatio) {}

Status StillSource::frame(double, std::shared_ptr<const Image>* image) {
  *image = image_;
  return Status::success();
}

Clip::Clip(Effect* owner, std::string name)
    : owner_(owner), name_(std::move(name)), props_("clip " + name_) {
  defineClipDescriptorProps(props_, name_);
}

Clip::Clip(Effect* owner, const Clip& descriptor)
    : owner_(owner), name_(descriptor.name_), props_(descriptor.props_) {
  defineClipInstanceProps(props_);
}

Clip* Clip::fromHandle(OfxImageClipHandle handle) {
  auto* clip = reinterpret_cast<Clip*>(handle);
  return clip && clip->magic_ == kMagic ? clip : nullptr;
}

int componentCount(const std::string& components) {
  if (components == kOfxImageComponentRGBA) return 4;
  if (components == kOfxImageComponentRGB) return 3;
  if (components == kOfxImageComponentAlpha) return 1;
  return 0;
}

int bytesPerComponent(const std::string& depth) {
  if (depth == kOfxBitDepthFloat) return 4;
  if (depth == kOfxBitDepthShort) return 2;
  if (depth == kOfxBitDepthByte) return 1;
  return 0;
}

namespace {

// Integer depths hold [0, 1] rounded to the nearest step.
template <typename T>
T quantise(float v, float scale) {
  float c = std::min(std::max(v, 0.0f), 1.0f);
  return T(std::lround(c * scale));
}

void storeComponent(float v, const std::string& depth, unsigned char* dst) {
  if (depth == kOfxBitDepthFloat) {
    std::memcpy(dst, &v, sizeof v);
  } else if (depth == kOfxBitDepthShort) {
    auto s = quantise<unsigned short>(v, 65535.0f);
    std::memcpy(dst, &s, sizeof s);
  } else {
    *dst = quantise<unsigned char>(v, 255.0f);
  }
}

float loadComponent(const unsigned char* src, const std::string& depth) {
  if (depth == kOfxBitDepthFloat) {
    float v;
    std::memcpy(&v, src, sizeof v);
    return v;
  }
  if (depth == kOfxBitDepthShort) {
    unsigned short s;
    std::memcpy(&s, src, sizeof s);
    return float(s) / 65535.0f;
  }
  return float(*src) / 255.0f;
}

}  // namespace

void packPixels(const Image& src, const PixelRect& rect, const std::string& components,
                const std::string& depth, std::vector<unsigned char>* dst) {
  int n = componentCount(components);
  int b = bytesPerComponent(depth);
  dst->assign(std::size_t(rect.width()) * std::size_t(rect.height()) * std::size_t(n * b), 0);
  unsigned char* out = dst->data();
  for (int y = rect.y1; y < rect.y2; ++y) {
    for (int x = rect.x1; x < rect.x2; ++x) {
      const float* p = src.at(x, y);
      if (src.channels == 1) {  // the alpha alone: in every component
        for (int c = 0; c < n; ++c) storeComponent(p[0], depth, out + c * b);
      } else if (n == 1) {
        storeComponent(p[3], depth, out);
      } else {
        for (int c = 0; c < n; ++c) storeComponent(p[c], depth, out + c * b);
      }
      out += n * b;
    }
  }
}

void unpackPixels(const unsigned char* src, const PixelRect& rect, const std::string& components,
                  const std::string& depth, Image* dst) {
  int n = componentCount(components);
  int b = bytesPerComponent(depth);
  for (int y = rect.y1; y < rect.y2; ++y) {
    for (int x = rect.x1; x < rect.x2; ++x) {
      float* p = dst->at(x, y);
      if (n == 1) {
        float a = loadComponent(src, depth);
        p[0] = p[1] = p[2] = p[3] = a;
      } else {
        for (int c = 0; c < n; ++c) p[c] = loadComponent(src + c * b, depth);
        if (n == 3) p[3] = 1.0f;
      }
      src += n * b;
    }
  }
}

}  // namespace crackfx::host
