#include "layers/pinholes.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "layers/push_pull.h"

namespace crackfx::detail {
namespace {

// The box of the pixels at `threshold` and over: outside it everything is under it and joins
// the frame's edge, so a region reaching the box's edge is no pinhole.
PixelRect coveredBox(const Image& m, float threshold) {
  return boxWhere(m, 1, [threshold](float v) { return v >= threshold; });
}

}  // namespace

int fillPinholes(Image& matte, float threshold, double maxPixels) {
  if (matte.empty() || matte.channels != 1 || !(maxPixels > 1)) return 0;
  const PixelRect box = coveredBox(matte, threshold);
  if (box.empty()) return 0;
  const int w = box.width(), h = box.height();
  auto under = [&](int x, int y) { return matte.at(box.x1 + x, box.y1 + y)[0] < threshold; };
  std::vector<char> seen(std::size_t(w) * std::size_t(h), 0);
  std::vector<std::int64_t> stack, region;
  int filled = 0;
  for (int sy = 0; sy < h; ++sy) {
    for (int sx = 0; sx < w; ++sx) {
      const std::size_t start = std::size_t(sy) * w + sx;
      if (seen[start] || !under(sx, sy)) continue;
      // One region, flooded from its first pixel in memory order; only a small one is kept.
      bool edge = false;
      region.clear();
      stack.assign(1, std::int64_t(start));
      seen[start] = 1;
      while (!stack.empty()) {
        const std::int64_t i = stack.back();
        stack.pop_back();
        const int x = int(i % w), y = int(i / w);
        if (x == 0 || y == 0 || x == w - 1 || y == h - 1) edge = true;
        if (!edge && double(region.size()) < maxPixels) region.push_back(i);
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
            const std::size_t n = std::size_t(ny) * w + nx;
            if (seen[n] || !under(nx, ny)) continue;
            seen[n] = 1;
            stack.push_back(std::int64_t(n));
          }
        }
      }
      if (edge || double(region.size()) >= maxPixels) continue;
      for (const std::int64_t i : region) {
        const int x = int(i % w), y = int(i / w);  // never on the box's edge: its rim is inside
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) matte.at(box.x1 + x + dx, box.y1 + y + dy)[0] = 1.0f;
        }
      }
      ++filled;
    }
  }
  return filled;
}

}  // namespace crackfx::detail
