// Images of crackfx::core: plain float buffers, rows bottom to top (y up, as OFX canonical
// coordinates), channels interleaved. RGBA images are premultiplied scene-linear.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace crackfx {

// A rectangle of pixels, x2 and y2 exclusive (as an OFX render window).
struct PixelRect {
  int x1 = 0, y1 = 0, x2 = 0, y2 = 0;

  int width() const { return x2 > x1 ? x2 - x1 : 0; }
  int height() const { return y2 > y1 ? y2 - y1 : 0; }
  bool empty() const { return width() == 0 || height() == 0; }
  bool contains(int x, int y) const { return x >= x1 && x < x2 && y >= y1 && y < y2; }
  PixelRect intersect(const PixelRect& o) const;
  bool operator==(const PixelRect& o) const {
    return x1 == o.x1 && y1 == o.y1 && x2 == o.x2 && y2 == o.y2;
  }
};

// An image and the rectangle of frame pixels it covers (rect()): its own pixel (0, 0) is the
// frame pixel (x0, y0), by default the bottom-left pixel of the frame. A layer's texture covers
// the box of its matte, a fill the box of its hole; outside it the image says nothing, and
// whoever reads it decides what is there. It owns its samples, or borrows someone else's
// read-only (Image::borrow: an OFX host's input, used in place); a copy always owns its samples.
struct Image {
  int width = 0;              // pixels
  int height = 0;             // pixels
  int channels = 0;           // 1 (a matte) or 4 (RGBA)
  int x0 = 0, y0 = 0;         // the frame pixel of the image's pixel (0, 0)
  std::vector<float> pixels;  // the samples of an owning image (empty when borrowing)

  Image() = default;
  Image(int w, int h, int c, float fill = 0.0f)
      : width(w), height(h), channels(c), pixels(std::size_t(w) * std::size_t(h) * c, fill) {}
  // An image covering `covers` of the frame.
  Image(const PixelRect& covers, int c, float fill = 0.0f)
      : Image(covers.width(), covers.height(), c, fill) {
    x0 = covers.x1;
    y0 = covers.y1;
  }
  Image(const Image& other);
  Image& operator=(const Image& other);
  Image(Image&&) noexcept = default;
  Image& operator=(Image&&) noexcept = default;

  // `samples`: w x h pixels of c channels, rows bottom to top, no padding; they must outlive
  // the image and every image moved from it. Only ever read.
  static Image borrow(const float* samples, int w, int h, int c);
  // Makes this an owning w x h image of c channels at the frame's origin with every sample
  // `fill`, in the memory it owns already when that is big enough: an image handed from frame to
  // frame is filled in place, without fresh pages for the kernel to fault in and zero.
  void refill(int w, int h, int c, float fill = 0.0f);
  bool borrowed() const { return borrowed_ != nullptr; }

  // Every sample, w x h x c floats (read-only for a borrowed image).
  const float* data() const { return borrowed_ != nullptr ? borrowed_ : pixels.data(); }
  std::size_t sampleCount() const {
    return std::size_t(width) * std::size_t(height) * std::size_t(channels);
  }

  bool empty() const { return width <= 0 || height <= 0 || channels <= 0; }
  // The frame pixels the image covers.
  PixelRect rect() const { return {x0, y0, x0 + width, y0 + height}; }
  bool covers(int x, int y) const { return rect().contains(x, y); }
  // Rows and pixels by the image's own indices (0 to width - 1, 0 to height - 1); the writable
  // ones for owning images only (a borrowed image is read through const access; these would
  // address its empty `pixels`).
  float* row(int y) {
    assert(borrowed_ == nullptr);
    return pixels.data() + std::size_t(y) * std::size_t(width) * channels;
  }
  const float* row(int y) const { return data() + std::size_t(y) * std::size_t(width) * channels; }
  float* at(int x, int y) { return row(y) + std::size_t(x) * channels; }
  const float* at(int x, int y) const { return row(y) + std::size_t(x) * channels; }
  // The pixel at frame pixel (x, y), which the image must cover.
  float* atFrame(int x, int y) { return at(x - x0, y - y0); }
  const float* atFrame(int x, int y) const { return at(x - x0, y - y0); }

 private:
  const float* borrowed_ = nullptr;
};

// A non-owning window onto pixels someone else holds (an OFX image): `bounds` in frame pixels,
// `rowBytes` may be negative (top-first storage). Used for render outputs; ImageView::of views
// an image where it lies in the frame.
struct ImageView {
  float* data = nullptr;  // address of pixel (bounds.x1, bounds.y1)
  PixelRect bounds;
  std::ptrdiff_t rowBytes = 0;
  int channels = 4;

  float* at(int x, int y) const {
    auto* base = reinterpret_cast<unsigned char*>(data) + std::ptrdiff_t(y - bounds.y1) * rowBytes;
    return reinterpret_cast<float*>(base) + std::ptrdiff_t(x - bounds.x1) * channels;
  }
  static ImageView of(Image& image) {
    return {image.pixels.data(), image.rect(),
            std::ptrdiff_t(image.width) * image.channels * std::ptrdiff_t(sizeof(float)),
            image.channels};
  }
};

// A matte (1 channel) from any image, over the same rectangle: alpha when there are 4
// channels, else the first channel.
Image matteFrom(const Image& image);
// The channel a matte is read from: alpha (3) of 4 channels, else the first (0).
inline int matteChannel(const Image& image) {
  return image.channels == 4 ? 3 : 0;
}

// 64-bit content hash of an image (dimensions, channels, its place when not at the frame's
// origin, and every bit of every pixel). Stable across processes and builds; used to key caches.
std::uint64_t hashImage(const Image& image);

}  // namespace crackfx
