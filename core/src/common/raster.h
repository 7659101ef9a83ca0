// Small raster helpers for the crack frame and the art-direction views: tiles, antialiased
// strokes and dots, polygon fills. Every pixel's value is a function of its own position only
// (strokes combine by max coverage, ties to the later stroke), so tiles and threads never change a
// bit.
#pragma once

#include <functional>
#include <vector>

#include "crackfx/geometry.h"
#include "crackfx/image.h"

namespace crackfx::detail {

constexpr int kTileSize = 64;  // pixels: small buffers that stay in cache

// Calls fn(tile) for 64x64 tiles covering `window` (row-major order of tiles) on up to `threads`.
void forTiles(const PixelRect& window, int threads,
              const std::function<void(const PixelRect&)>& fn);

// A premultiplied RGBA buffer over one tile (or any rectangle) of frame pixels.
struct TileBuffer {
  PixelRect rect;
  std::vector<float> rgba;
  explicit TileBuffer(const PixelRect& r)
      : rect(r), rgba(std::size_t(r.width()) * r.height() * 4, 0.0f) {}
  float* at(int x, int y) { return rgba.data() + offset(x, y); }
  const float* at(int x, int y) const { return rgba.data() + offset(x, y); }
  std::size_t offset(int x, int y) const {
    return (std::size_t(y - rect.y1) * rect.width() + (x - rect.x1)) * 4;
  }
};

// `c` premultiplied by coverage `a` over `px`: rgb = c*a + rgb*(1-a), alpha = a + alpha*(1-a).
inline void over(float* px, const float c[3], float a) {
  if (!(a > 0)) return;
  for (int k = 0; k < 3; ++k) px[k] = c[k] * a + px[k] * (1 - a);
  px[3] = a + px[3] * (1 - a);
}

// Coverage of a pixel by a line of width w (pixels) at distance d from its centre line.
inline double boxCoverage(double d, double w) {
  const double lo = d - 0.5 > -0.5 * w ? d - 0.5 : -0.5 * w;
  const double hi = d + 0.5 < 0.5 * w ? d + 0.5 : 0.5 * w;
  return hi > lo ? (hi - lo > 1.0 ? 1.0 : hi - lo) : 0.0;
}

// A straight antialiased stroke with round ends, its colour varying linearly from a to b; a dot is
// a stroke with a == b. Image pixels.
struct Stroke {
  Vec2 a, b;
  float colourA[3] = {1, 1, 1}, colourB[3] = {1, 1, 1};
  float opacity = 1;
  double width = 1;
};

// Composites `strokes` over the tile: per pixel the stroke of largest coverage wins, the later
// one on a tie (so a dot drawn after another sits on top).
void paintStrokes(const std::vector<Stroke>& strokes, TileBuffer& tile);

// Calls fn(x, y) for every pixel of `rect` whose centre is inside `shape` (even-odd over the
// rings; shape in canonical pixels, scaled by `scale` to image pixels).
void fillPolygon(const Polygon& shape, double scale, const PixelRect& rect,
                 const std::function<void(int, int)>& fn);

// Image-pixel bounds of a canonical polygon.
PixelRect pixelBounds(const Polygon& shape, double scale);

}  // namespace crackfx::detail
