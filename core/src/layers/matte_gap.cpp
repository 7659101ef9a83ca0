#include "layers/matte_gap.h"

#include <algorithm>
#include <cmath>
#include <vector>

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
// distance in steps, its side and the coverage it stands for; or side kNone.
struct Hit {
  int steps = 0;
  int side = kNone;
  float total = 0.0f;
};
Hit firstSolid(const Mattes& m, int x, int y, int dx, int dy, int reach) {
  for (int k = 1; k <= reach; ++k) {
    const int qx = x + k * dx, qy = y + k * dy;
    if (qx < 0 || qy < 0 || qx >= m.front.width || qy >= m.front.height) break;
    const int side = m.side(qx, qy);
    if (side == kNone) continue;
    // The coverage there: that pixel's, or the next one's when it is its matte's antialiased
    // edge and the matte goes on beyond it (a seam); at the outline both are the edge's.
    float total = m.total(qx, qy);
    const int nx = qx + dx, ny = qy + dy;
    if (nx >= 0 && ny >= 0 && nx < m.front.width && ny < m.front.height) {
      total = std::max(total, m.total(nx, ny));
    }
    return {k, side, total};
  }
  return {};
}

// The gap's width along (dx, dy) between the pixels `ahead` and `behind` steps away from
// (x, y): the share of each pixel between them that neither matte covers, summed.
float gapWidth(const Mattes& m, int x, int y, int dx, int dy, int ahead, int behind) {
  float width = 0.0f;
  for (int k = 1 - behind; k < ahead; ++k) width += 1.0f - m.total(x + k * dx, y + k * dy);
  return width;
}

// The coverage a gap pixel closes to: the best over the four lines through it of the lesser
// coverage of a front pixel on one side and a back pixel on the other, at most `maxGap` apart
// (the uncovered share of the pixels between them: a gap of 3 pixels with antialiased edges
// spans four); 0 when it is no gap.
float closedCoverage(const Mattes& m, int x, int y, int maxGap) {
  static const int kLines[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  const int span = maxGap + 1;  // pixels between the two sides, at most
  float best = 0.0f;
  for (const auto& d : kLines) {
    const Hit ahead = firstSolid(m, x, y, d[0], d[1], span);
    if (ahead.side == kNone) continue;
    const Hit behind = firstSolid(m, x, y, -d[0], -d[1], span + 1 - ahead.steps);
    // The front alone on one side, the back alone on the other: a seam. A slit with the back
    // half on a side is outside the whole object it traces (a statue's arm a pixel from its
    // body; two dice a pixel apart, both in both mattes).
    const bool across =
        (ahead.side | behind.side) == kBoth && ahead.side != kBoth && behind.side != kBoth;
    if (!across) continue;
    if (gapWidth(m, x, y, d[0], d[1], ahead.steps, behind.steps) > float(maxGap) + kLeast) continue;
    best = std::max(best, std::min(ahead.total, behind.total));
  }
  return best;
}

PixelRect grown(const PixelRect& r, int by, int width, int height) {
  return {std::max(0, r.x1 - by), std::max(0, r.y1 - by), std::min(width, r.x2 + by),
          std::min(height, r.y2 + by)};
}

// The box of the pixels whose side is `side` (rows searched on `threads`).
PixelRect boxOfSide(const Mattes& m, int side, int threads) {
  const int h = m.front.height, w = m.front.width;
  std::vector<int> first(std::size_t(h), w), last(std::size_t(h), -1);
  forRows(h, threads, [&](int y) {
    for (int x = 0; x < w; ++x) {
      if (m.side(x, y) != side) continue;
      first[std::size_t(y)] = std::min(first[std::size_t(y)], x);
      last[std::size_t(y)] = x;
    }
  });
  PixelRect box{w, h, 0, 0};
  for (int y = 0; y < h; ++y) {
    if (last[std::size_t(y)] < 0) continue;
    box = {std::min(box.x1, first[std::size_t(y)]), std::min(box.y1, y),
           std::max(box.x2, last[std::size_t(y)] + 1), std::max(box.y2, y + 1)};
  }
  return box.empty() ? PixelRect{} : box;
}

}  // namespace

int matteGapPixels(double scale, int height) {
  const double fullHeight = double(height) / scale;  // canonical pixels
  const double canonical = kMaxMatteGap * std::max(1.0, fullHeight / 1080.0);
  return std::max(1, int(std::lround(canonical * scale)));
}

int closeMatteGaps(const Image& front, Image& back, int maxGap, int threads) {
  const int w = front.width, h = front.height;
  // A gap pixel has the front alone and the back alone within maxGap + 1 of it: where the
  // back half holds the front one (most mattes), there is none, and nothing to search.
  const int span = maxGap + 1;
  const PixelRect frontAlone = boxOfSide(Mattes{front, back}, kFront, threads);
  if (frontAlone.empty()) return 0;
  const PixelRect box =
      grown(frontAlone, span, w, h)
          .intersect(grown(boxOfSide(Mattes{front, back}, kBack, threads), span, w, h));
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
      // The back half lies behind: front over back (f + b (1 - f)) covers `closed`.
      const float f = front.at(x, y)[0];
      out[x] = std::max(out[x], f < 1.0f ? std::min(1.0f, (closed - f) / (1.0f - f)) : 0.0f);
      ++changed[std::size_t(row)];
    }
  });
  int count = 0;
  for (int c : changed) count += c;
  return count;
}

}  // namespace crackfx::detail
