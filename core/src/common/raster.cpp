#include "common/raster.h"

#include <algorithm>
#include <cmath>

#include "crackfx/parallel.h"

namespace crackfx::detail {

void forTiles(const PixelRect& window, int threads,
              const std::function<void(const PixelRect&)>& fn) {
  if (window.empty()) return;
  const int nx = (window.width() + kTileSize - 1) / kTileSize;
  const int ny = (window.height() + kTileSize - 1) / kTileSize;
  parallelFor(nx * ny, threads, [&](int i) {
    const int tx = i % nx, ty = i / nx;
    const PixelRect tile{window.x1 + tx * kTileSize, window.y1 + ty * kTileSize,
                         std::min(window.x2, window.x1 + (tx + 1) * kTileSize),
                         std::min(window.y2, window.y1 + (ty + 1) * kTileSize)};
    fn(tile);
  });
}

void paintStrokes(const std::vector<Stroke>& strokes, TileBuffer& tile) {
  const PixelRect& rect = tile.rect;
  std::vector<float> best(std::size_t(rect.width()) * rect.height(), 0.0f);
  std::vector<int> winner(best.size(), -1);
  std::vector<float> lambda(best.size(), 0.0f);
  for (std::size_t s = 0; s < strokes.size(); ++s) {
    const Stroke& st = strokes[s];
    const double r = 0.5 * st.width + 1.0;
    const PixelRect box = PixelRect{int(std::floor(std::min(st.a.x, st.b.x) - r)),
                                    int(std::floor(std::min(st.a.y, st.b.y) - r)),
                                    int(std::ceil(std::max(st.a.x, st.b.x) + r)) + 1,
                                    int(std::ceil(std::max(st.a.y, st.b.y) + r)) + 1}
                              .intersect(rect);
    if (box.empty()) continue;
    const Vec2 d = st.b - st.a;
    const double len2 = dot(d, d);
    for (int y = box.y1; y < box.y2; ++y) {
      for (int x = box.x1; x < box.x2; ++x) {
        const Vec2 c{x + 0.5, y + 0.5};
        const double l = len2 > 0 ? std::clamp(dot(c - st.a, d) / len2, 0.0, 1.0) : 0.0;
        const float cov = float(boxCoverage(distance(c, st.a + d * l), st.width)) * st.opacity;
        const std::size_t i = std::size_t(y - rect.y1) * rect.width() + (x - rect.x1);
        if (cov > 0 && cov >= best[i]) {  // visited by index: on a tie the later stroke is on top
          best[i] = cov;
          winner[i] = int(s);
          lambda[i] = float(l);
        }
      }
    }
  }
  for (int y = rect.y1; y < rect.y2; ++y) {
    for (int x = rect.x1; x < rect.x2; ++x) {
      const std::size_t i = std::size_t(y - rect.y1) * rect.width() + (x - rect.x1);
      if (winner[i] < 0) continue;
      const Stroke& st = strokes[winner[i]];
      float c[3];
      for (int k = 0; k < 3; ++k)
        c[k] = st.colourA[k] + (st.colourB[k] - st.colourA[k]) * lambda[i];
      over(tile.at(x, y), c, best[i]);
    }
  }
}

PixelRect pixelBounds(const Polygon& shape, double scale) {
  const Box2 b = bounds(shape);
  return {int(std::floor(b.min.x * scale)), int(std::floor(b.min.y * scale)),
          int(std::ceil(b.max.x * scale)) + 1, int(std::ceil(b.max.y * scale)) + 1};
}

void fillPolygon(const Polygon& shape, double scale, const PixelRect& rect,
                 const std::function<void(int, int)>& fn) {
  const PixelRect r = pixelBounds(shape, scale).intersect(rect);
  std::vector<double> xs;
  for (int y = r.y1; y < r.y2; ++y) {
    const double cy = (y + 0.5) / scale;
    xs.clear();
    auto crossings = [&](const Ring& ring) {
      for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
        const Vec2 a = ring[j], b = ring[i];
        if ((a.y > cy) != (b.y > cy)) xs.push_back(a.x + (cy - a.y) * (b.x - a.x) / (b.y - a.y));
      }
    };
    crossings(shape.outer);
    for (const Ring& hole : shape.holes) crossings(hole);
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Pixels whose centre (x + 0.5) / scale lies in [xs[k], xs[k+1]).
      const int x0 = std::max(r.x1, int(std::ceil(xs[k] * scale - 0.5)));
      const int x1 = std::min(r.x2, int(std::ceil(xs[k + 1] * scale - 0.5)));
      for (int x = x0; x < x1; ++x) fn(x, y);
    }
  }
}

}  // namespace crackfx::detail
