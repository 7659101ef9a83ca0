#include "crackfx/image.h"

#include <algorithm>
#include <cstring>

#include "crackfx/rng.h"

namespace crackfx {

PixelRect PixelRect::intersect(const PixelRect& o) const {
  PixelRect r{std::max(x1, o.x1), std::max(y1, o.y1), std::min(x2, o.x2), std::min(y2, o.y2)};
  if (r.x2 < r.x1) r.x2 = r.x1;
  if (r.y2 < r.y1) r.y2 = r.y1;
  return r;
}

Image::Image(const Image& other)
    : width(other.width),
      height(other.height),
      channels(other.channels),
      x0(other.x0),
      y0(other.y0),
      pixels(other.pixels) {
  if (other.borrowed_ != nullptr) {
    pixels.assign(other.borrowed_, other.borrowed_ + other.sampleCount());
  }
}

Image& Image::operator=(const Image& other) {
  if (this != &other) *this = Image(other);
  return *this;
}

Image Image::borrow(const float* samples, int w, int h, int c) {
  Image image;
  image.width = w;
  image.height = h;
  image.channels = c;
  image.borrowed_ = samples;
  return image;
}

void Image::refill(int w, int h, int c, float fill) {
  borrowed_ = nullptr;
  width = w;
  height = h;
  channels = c;
  x0 = y0 = 0;
  pixels.assign(sampleCount(), fill);
}

Image matteFrom(const Image& image) {
  Image matte(image.rect(), 1);
  const int channel = matteChannel(image);
  const std::size_t count = std::size_t(image.width) * std::size_t(image.height);
  for (std::size_t i = 0; i < count; ++i) {
    matte.pixels[i] = image.data()[i * image.channels + channel];
  }
  return matte;
}

std::uint64_t hashImage(const Image& image) {
  std::uint64_t h = hashKey(std::uint64_t(image.width), std::uint64_t(image.height),
                            std::uint64_t(image.channels));
  // An image at the frame's origin (every input) hashes by its size and samples alone.
  if (image.x0 != 0 || image.y0 != 0) {
    h = hashKey(h, std::uint64_t(std::uint32_t(image.x0)), std::uint64_t(std::uint32_t(image.y0)));
  }
  // Two floats per step; the mix is a bijection so no bit of any pixel is lost.
  const std::size_t n = image.sampleCount();
  const float* samples = image.data();
  std::size_t i = 0;
  for (; i + 1 < n; i += 2) {
    std::uint64_t word;
    std::memcpy(&word, samples + i, sizeof(word));
    h = mix64(h ^ word);
  }
  if (i < n) {
    std::uint32_t last;
    std::memcpy(&last, samples + i, sizeof(last));
    h = mix64(h ^ last);
  }
  return h;
}

}  // namespace crackfx
