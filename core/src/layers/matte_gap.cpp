#include "layers/matte_gap.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "layers/push_pull.h"

namespace crackfx::detail {
namespace {

constexpr float kSolid = 0.5f;           // a pixel at least this much in a matte is in it
constexpr float kLeast = 1.0f / 512.0f;  // a rise smaller than this changes nothing visible

enum Side : int { kNone = 0, kFront = 1, kBack = 2, kBoth = 3 };

struct Mattes {
  const Image& front;
  const Image& back;
  float total(int x, int y) const { return std::min(1.0f, front.at(x, y)[0] + back.at(x, y)[0]); }
  int side(int x, int y) const {
    return (front.at(x, y)[0] >= kSolid ? kFront : kNone) |
           (back.at(x, y)[0] >= kSolid ? kBack : kNone);
  }
};

// The first pixel in either matte along (dx, dy) from (x, y), at most `reach` steps away: its
// distance in steps and its side, or side kNone.
struct Hit {
  int steps = 0;
  int side = kNone;
  float total = 0.0f;
};
Hit firstSolid(const Mattes& m, int x, int y, int dx, int dy, int reach) {
  for (int k = 1; k <= reach; ++k) {
    const int qx = x + k * dx, qy = y + k * dy;
    if (qx < 0 || qy < 0 || qx >= m.front.width || qy >= m.front.height) break;
    if (const int side = m.side(qx, qy); side != kNone) return {k, side, m.total(qx, qy)};
  }
  return {};
}

// The coverage a gap pixel closes to: the best over the four lines through it of the lesser
// coverage of a front pixel on one side and a back pixel on the other; 0 when it is no gap.
float closedCoverage(const Mattes& m, int x, int y, int maxGap) {
  static const int kLines[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  float best = 0.0f;
  for (const auto& d : kLines) {
    const Hit ahead = firstSolid(m, x, y, d[0], d[1], maxGap);
    if (ahead.side == kNone) continue;
    const Hit behind = firstSolid(m, x, y, -d[0], -d[1], maxGap + 1 - ahead.steps);
    // One side in a matte the other is not in: a seam, not a slit in one matte (two dice
    // a pixel apart, both in both mattes, stay apart).
    const bool across = ahead.side != behind.side && (ahead.side | behind.side) == kBoth;
    if (across) best = std::max(best, std::min(ahead.total, behind.total));
  }
  return best;
}

PixelRect grown(const PixelRect& r, int by, int width, int height) {
  return {std::max(0, r.x1 - by), std::max(0, r.y1 - by), std::min(width, r.x2 + by),
          std::min(height, r.y2 + by)};
}

}  // namespace

int matteGapPixels(double scale) {
  return std::max(1, int(std::lround(kMaxMatteGap * scale)));
}

int closeMatteGaps(const Image& front, Image& back, int maxGap, int threads) {
  const int w = front.width, h = front.height;
  auto covered = [](float v) { return v > 0.0f; };
  // A gap pixel has both mattes within maxGap of it.
  const PixelRect box = grown(boxWhere(front, threads, covered), maxGap, w, h)
                            .intersect(grown(boxWhere(back, threads, covered), maxGap, w, h));
  if (box.empty()) return 0;
  const Image given = back;
  const Mattes m{front, given};
  std::vector<int> changed(std::size_t(box.height()), 0);
  forRows(box.height(), threads, [&](int row) {
    const int y = box.y1 + row;
    float* out = back.row(y);
    for (int x = box.x1; x < box.x2; ++x) {
      const float total = m.total(x, y);
      if (total >= 1.0f - kLeast) continue;
      const float closed = closedCoverage(m, x, y, maxGap);
      if (closed < total + kLeast) continue;
      out[x] = std::max(out[x], closed - front.at(x, y)[0]);
      ++changed[std::size_t(row)];
    }
  });
  int count = 0;
  for (int c : changed) count += c;
  return count;
}

}  // namespace crackfx::detail
