#include "layers/outline_band.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "crackfx/parallel.h"
#include "layers/push_pull.h"

namespace crackfx::detail {
namespace {

constexpr float kInside = 0.5f;    // U at or above it: the object; below: the outside
constexpr float kInkShare = 0.5f;  // ink is darker than this share of both sides' luma
// Light ink is nearer white than this share of the lighter side's distance from white: stricter
// than dark ink's share, as pale skies and hazes beside dark ground are common backgrounds.
constexpr float kLightInkShare = 0.25f;
constexpr float kOpenShare = 0.75f;  // background is at least this share of the luma beyond it
// A soft edge with no line (airbrushed, blurred): a pixel outside the mattes whose colour lies
// on the way from the background beyond to the object inside, by at least kRimShare of it and
// no further off that way than kRimOffWay of its departure from the background.
constexpr float kRimShare = 0.02f;
// A line in a colour between the two sides (a blue line round a dark plum on a pale wall):
// the matte's edge pixels inside are unlike both the background and the fill by kLineContrast
// (linear RGB distance), and a pixel outside as near their colour as kSameLine of the way to
// the background is the line's.
constexpr float kLineContrast = 0.1f;
constexpr float kSameLine = 0.35f;
constexpr float kRimOffWay = 0.3f;
constexpr float kRimContrast = 0.03f;  // the object and the background at least this far apart
// Away from the object a soft edge fades: a pixel farther out holds less of the object by at
// least this share (an antialiased band of the background beside the object does not fade).
constexpr float kRimFade = 0.01f;
constexpr int kNoPixel = -1;

using Rgb = std::array<float, 3>;

float lumaOf(const float* p) {
  return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
}

Rgb rgbOf(const float* p) {
  return {p[0], p[1], p[2]};
}

// The nearest object pixel (U >= kInside) of every pixel of a box: an exact Euclidean feature
// transform, columns then rows (Felzenszwalb and Huttenlocher's lower envelope of parabolas).
struct Nearest {
  PixelRect box;
  std::vector<int> x, y;        // frame pixel, kNoPixel where the box holds no object pixel
  std::vector<float> distance;  // pixels to it

  std::size_t index(int fx, int fy) const {
    return std::size_t(fy - box.y1) * std::size_t(box.width()) + std::size_t(fx - box.x1);
  }
};

// Column pass: the nearest object row of each pixel in its own column (the rows swept up and
// then down, a block of columns at once for the cache's sake, each block on a thread of its
// own: the columns are independent; ties go to the row below).
std::vector<int> nearestRowInColumn(const Image& u, const PixelRect& box, int threads) {
  const int w = box.width(), h = box.height();
  std::vector<int> row(std::size_t(w) * std::size_t(h), kNoPixel);
  constexpr int kColumnsPerBlock = 256;
  parallelFor((w + kColumnsPerBlock - 1) / kColumnsPerBlock, threads, [&](int block) {
    const int x1 = block * kColumnsPerBlock, x2 = std::min(w, x1 + kColumnsPerBlock);
    std::vector<int> last(std::size_t(x2 - x1), kNoPixel);
    for (int by = 0; by < h; ++by) {
      const float* in = u.row(box.y1 + by) + box.x1;
      int* out = row.data() + std::size_t(by) * w;
      for (int bx = x1; bx < x2; ++bx) {
        if (in[bx] >= kInside) last[bx - x1] = box.y1 + by;
        out[bx] = last[bx - x1];
      }
    }
    std::fill(last.begin(), last.end(), kNoPixel);
    for (int by = h - 1; by >= 0; --by) {
      const int y = box.y1 + by;
      const float* in = u.row(y) + box.x1;
      int* out = row.data() + std::size_t(by) * w;
      for (int bx = x1; bx < x2; ++bx) {
        int& l = last[bx - x1];
        if (in[bx] >= kInside) l = y;
        if (l != kNoPixel && (out[bx] == kNoPixel || l - y < y - out[bx])) out[bx] = l;
      }
    }
  });
  return row;
}

Nearest nearestObjectPixel(const Image& u, const PixelRect& box, int threads) {
  Nearest n;
  n.box = box;
  const int w = box.width(), h = box.height();
  const std::vector<int> column = nearestRowInColumn(u, box, threads);
  n.x.assign(std::size_t(w) * h, kNoPixel);
  n.y.assign(std::size_t(w) * h, kNoPixel);
  n.distance.assign(std::size_t(w) * h, std::numeric_limits<float>::infinity());
  forRows(h, threads, [&](int by) {
    const int y = box.y1 + by;
    const int* nearRow = column.data() + std::size_t(by) * w;
    auto f = [&](int bx) { return double(nearRow[bx] - y) * double(nearRow[bx] - y); };
    std::vector<int> v;     // columns whose parabolas form the lower envelope
    std::vector<double> z;  // where each starts
    for (int q = 0; q < w; ++q) {
      if (nearRow[q] == kNoPixel) continue;
      double s = -std::numeric_limits<double>::infinity();
      while (!v.empty()) {
        const int p = v.back();
        s = ((f(q) + double(q) * q) - (f(p) + double(p) * p)) / (2.0 * (q - p));
        if (s > z.back()) break;
        v.pop_back();
        z.pop_back();
      }
      if (v.empty()) s = -std::numeric_limits<double>::infinity();
      v.push_back(q);
      z.push_back(s);
    }
    if (v.empty()) return;
    std::size_t j = 0;
    for (int q = 0; q < w; ++q) {
      while (j + 1 < v.size() && z[j + 1] <= q) ++j;
      const int p = v[j];
      const std::size_t i = std::size_t(by) * w + q;
      n.x[i] = box.x1 + p;
      n.y[i] = nearRow[p];
      n.distance[i] = float(std::sqrt(double(q - p) * (q - p) + f(p)));
    }
  });
  return n;
}

// The brightest pixel met from the edge point (fx, fy) along (dx, dy), steps first..last, while
// `keep` accepts the pixels met (the walk stops at the first it refuses), and the farthest.
struct Brightest {
  float luma = -1.0f;  // -1: no pixel met
  Rgb rgb{0, 0, 0};
  float farLuma = -1.0f;  // the last pixel met: past a light line, what lies beyond it
  Rgb farRgb{0, 0, 0};
  Rgb unlike{0, 0, 0};  // the pixel met least like the walk's `unlike` colour, when given one
  float edgeDarkestLuma = -1.0f;  // the darker of the first two pixels met
  Rgb edgeUnlike{0, 0, 0};        // of the first two, the one least like `unlike`
  bool refused = false;           // the walk ended at a pixel `keep` refused
  bool offFrame = false;          // the walk ran off the frame
  bool offFrameX = false;         // through its left or right edge (else its top or bottom)
};

float distance2(const float* p, const Rgb& q) {
  float sum = 0;
  for (int k = 0; k < 3; ++k) sum += (p[k] - q[k]) * (p[k] - q[k]);
  return sum;
}

template <class Keep>
Brightest brightestAlong(const Image& plate, double fx, double fy, double dx, double dy, int first,
                         int last, const Keep& keep, const Rgb* unlike = nullptr) {
  Brightest b;
  float farthest = -1.0f;
  for (int s = first; s <= last; ++s) {
    const int x = int(std::floor(fx + dx * s + 0.5)), y = int(std::floor(fy + dy * s + 0.5));
    if (x < 0 || y < 0 || x >= plate.width || y >= plate.height) {
      b.offFrame = true;
      b.offFrameX = x < 0 || x >= plate.width;
      break;
    }
    if (!keep(x, y)) {
      b.refused = true;
      break;
    }
    const float* p = plate.at(x, y);
    if (lumaOf(p) > b.luma) {
      b.luma = lumaOf(p);
      b.rgb = rgbOf(p);
    }
    b.farLuma = lumaOf(p);
    b.farRgb = rgbOf(p);
    if (s <= first + 1 && (b.edgeDarkestLuma < 0 || lumaOf(p) < b.edgeDarkestLuma)) {
      b.edgeDarkestLuma = lumaOf(p);
    }
    if (unlike != nullptr && distance2(p, *unlike) > farthest) {
      farthest = distance2(p, *unlike);
      b.unlike = rgbOf(p);
      if (s <= first + 1) b.edgeUnlike = b.unlike;
    }
  }
  return b;
}

// What a pixel near the edge looks like beside its two sides.
struct EdgeSample {
  float luma = 0;
  Brightest background, object;
  int x = 0, y = 0;       // the pixel
  bool dark = false;      // darker than both sides: ink
  bool light = false;     // lighter than both sides: light ink (on a dark ground)
  bool enclosed = false;  // in a pocket the ink and the object close off from the background
  bool mayBeInk = false;  // within the width (else only the ink's outer rim)
  bool ink = false;       // dark and connected to the edge through dark pixels
  float rim = 0;          // the object's share of a soft edge's pixel (0: none, or ink)
  // A matte traced inside the line: the object's fill outside the matte (of the colour at the
  // matte's edge inside, neither ink nor near the background beyond), the strip of such pixels
  // and of their mixes with the ink joined to the object, and that strip where ink lies beyond.
  bool fill = false;
  bool strip = false;
  bool kept = false;
};

struct Masks {
  const Image& plate;
  const Image& u;
  const Image& shadow;
  bool shadowed(int x, int y) const { return !shadow.empty() && shadow.at(x, y)[0] >= 0.5f; }

  // Close to the edge the way to the nearest object pixel is a poor normal (on a pixel grid it
  // often runs along the edge): there the matte's gradient at that pixel (Sobel) gives it.
  void normalNear(int qx, int qy, double distance, double& dx, double& dy) const {
    if (distance >= 2.0 || qx < 1 || qy < 1 || qx + 1 >= u.width || qy + 1 >= u.height) return;
    auto v = [&](int ox, int oy) { return double(u.at(qx + ox, qy + oy)[0]); };
    const double gx = (v(1, -1) + 2 * v(1, 0) + v(1, 1)) - (v(-1, -1) + 2 * v(-1, 0) + v(-1, 1));
    const double gy = (v(-1, 1) + 2 * v(0, 1) + v(1, 1)) - (v(-1, -1) + 2 * v(0, -1) + v(1, -1));
    const double g = std::hypot(gx, gy);
    if (!(g > 1e-6)) return;
    dx = -gx / g;
    dy = -gy / g;
  }

  // The median by luma of the shadowed pixels outside the object within `radius` of (x, y).
  Brightest shadowAround(int x, int y, int radius) const {
    std::vector<std::pair<float, const float*>> seen;
    for (int sy = std::max(0, y - radius); sy <= std::min(plate.height - 1, y + radius); ++sy) {
      for (int sx = std::max(0, x - radius); sx <= std::min(plate.width - 1, x + radius); ++sx) {
        if (!shadowed(sx, sy) || u.at(sx, sy)[0] > 0.0f) continue;
        seen.emplace_back(lumaOf(plate.at(sx, sy)), plate.at(sx, sy));
      }
    }
    if (seen.empty()) return {};
    // Ties by address (the pixel's place): the same median whatever the order seen.
    auto middle = seen.begin() + std::ptrdiff_t(seen.size() / 2);
    std::nth_element(seen.begin(), middle, seen.end());
    return {middle->first, rgbOf(middle->second)};
  }
};

// Light ink: nearer white than kLightInkShare of the way from white to the lighter side (each side
// seen at the far end of its walk, past the line). Luma above 1 counts as white.
bool lighterThanBoth(float luma, float background, float object) {
  if (background < 0 || object < 0) return false;
  const float side = std::max(background, object);
  return side < 1.0f && 1.0f - std::min(luma, 1.0f) < kLightInkShare * (1.0f - side);
}

// The object's share of colour c on the way from the background `bg` to the object `object`
// (c = a x object + (1 - a) x bg): 0 where c lies off that way, or too near the background.
float rimShare(const float* c, const Rgb& object, const Rgb& bg) {
  double along = 0, span = 0, departure = 0;
  for (int k = 0; k < 3; ++k) {
    along += double(c[k] - bg[k]) * (object[k] - bg[k]);
    span += double(object[k] - bg[k]) * (object[k] - bg[k]);
    departure += double(c[k] - bg[k]) * (c[k] - bg[k]);
  }
  if (!(span > double(kRimContrast) * kRimContrast)) return 0.0f;
  const double a = along / span;
  const double offWay2 = std::max(departure - a * a * span, 0.0);  // Pythagoras
  if (!(a >= kRimShare) || offWay2 > double(kRimOffWay) * kRimOffWay * departure) return 0.0f;
  return float(std::min(a, 1.0));
}

float distanceOf(const Rgb& a, const Rgb& b) {
  return std::sqrt(distance2(a.data(), b));
}

// Whether colour c, outside the matte, is the line drawn along its edge in a colour neither
// darker nor lighter than both sides (those are found by luma): the line's inner part is the
// edge inside (of its first two pixels, the one least like the background beyond), which
// differs from both the background and the fill deeper in.
bool onMidToneLine(const float* c, const EdgeSample& e) {
  if (e.object.luma < 0) return false;
  const Rgb& line = e.object.edgeUnlike;
  const float toBackground = distanceOf(line, e.background.farRgb);
  if (toBackground < kLineContrast || distanceOf(line, e.object.farRgb) < kLineContrast) {
    return false;
  }
  // A colour on the way from the background to the fill is a soft edge's mix, not a line.
  if (rimShare(line.data(), e.object.farRgb, e.background.farRgb) > 0.0f) return false;
  const float lineLuma = lumaOf(line.data());
  const bool darkLine = lineLuma < kInkShare * std::min(e.background.luma, e.object.luma);
  if (darkLine || lighterThanBoth(lineLuma, e.background.farLuma, e.object.farLuma)) return false;
  return std::sqrt(distance2(c, line)) < kSameLine * toBackground;
}

// Whether colour c, outside the matte, is the object's own fill (a matte traced inside the
// line): as near the colour at the matte's edge inside (of its first two pixels, the one least
// like the background beyond) as kSameLine of the way from it to the background.
bool onObjectFill(const float* c, const EdgeSample& e) {
  if (e.object.luma < 0 || e.background.luma < 0) return false;
  // A line along the matte's edge inside (a pixel of the first two darker than both sides, or
  // lighter): the matte reaches the line, and no fill lies outside it.
  if (e.object.edgeDarkestLuma < kInkShare * std::min(e.background.luma, e.object.luma) ||
      lighterThanBoth(e.object.luma, e.background.farLuma, e.object.farLuma)) {
    return false;
  }
  const Rgb& fill = e.object.edgeUnlike;
  const float toBackground = distanceOf(fill, e.background.farRgb);
  return toBackground >= kLineContrast && std::sqrt(distance2(c, fill)) < kSameLine * toBackground;
}

EdgeSample sampleEdge(const Masks& m, const Nearest& n, int x, int y, double width) {
  EdgeSample e;
  e.x = x;
  e.y = y;
  const std::size_t i = n.index(x, y);
  const double qx = n.x[i], qy = n.y[i];
  const double d = n.distance[i];
  double dx = (x - qx) / d, dy = (y - qy) / d;
  m.normalNear(n.x[i], n.y[i], d, dx, dy);
  const int reach = int(std::ceil(width)) + 3;
  const bool shade = m.shadowed(x, y);
  e.luma = lumaOf(m.plate.at(x, y));
  // Under the painted shadow the background is the shadow's colour (the median of the shadow
  // around the pixel, outside the object): the shadow is darker than the ground, not ink.
  e.background = shade
                     ? m.shadowAround(x, y, reach)
                     : brightestAlong(m.plate, qx, qy, dx, dy, int(std::ceil(d)) + 1, reach,
                                      [&](int sx, int sy) { return m.u.at(sx, sy)[0] < kInside; });
  // Inside, also the colour least like the background beyond: a soft edge's object colour (its
  // ramp's inner half is a mix, and a shade may lie deeper in).
  e.object = brightestAlong(
      m.plate, qx, qy, -dx, -dy, 0, reach - 1,
      [&](int sx, int sy) { return m.u.at(sx, sy)[0] >= kInside; }, &e.background.farRgb);
  if (e.background.offFrame && !shade && !(e.luma < kInkShare * e.background.luma)) {
    // A line running off the frame (an object cut by its edge): the way out leaves the frame
    // within the ink, so the background is looked for along the frame's edge instead.
    const bool alongY = e.background.offFrameX;
    const Brightest along = brightestAlong(
        m.plate, x, y, alongY ? 0.0 : (dx < 0 ? -1.0 : 1.0), alongY ? (dy < 0 ? -1.0 : 1.0) : 0.0,
        1, reach, [&](int sx, int sy) { return m.u.at(sx, sy)[0] < kInside; });
    if (along.luma > e.background.luma) e.background = along;
  }
  if (e.background.luma < 0) return e;
  const float objectLuma = e.object.luma < 0 ? e.background.luma : e.object.luma;
  e.dark = e.luma < kInkShare * std::min(e.background.luma, objectLuma);
  e.light = !e.dark && !shade && lighterThanBoth(e.luma, e.background.farLuma, e.object.farLuma);
  if (!e.dark && !e.light && !shade && onMidToneLine(m.plate.at(x, y), e)) {
    // Found, flooded and shared as dark ink where it is darker than the background beyond,
    // else as light ink.
    (e.luma < e.background.farLuma ? e.dark : e.light) = true;
  }
  e.fill = !e.dark && !e.light && !shade && onObjectFill(m.plate.at(x, y), e);
  return e;
}

// The share of ink in colour c, between the ink and the background: c = a x ink + (1 - a) x bg.
float inkShare(const float* c, const Rgb& ink, const Rgb& bg) {
  double num = 0, den = 0;
  for (int k = 0; k < 3; ++k) {
    num += double(bg[k] - c[k]) * (bg[k] - ink[k]);
    den += double(bg[k] - ink[k]) * (bg[k] - ink[k]);
  }
  const double a = den > 1e-12 ? num / den : 0.0;
  return std::isfinite(a) ? float(std::clamp(a, 0.0, 1.0)) : 0.0f;
}

// The union of the mattes, and the box of its object pixels grown by `margin`.
Image unionOf(const Image& front, const Image& back, int threads) {
  Image u = front;
  if (back.empty()) return u;
  forRows(u.height, threads, [&](int y) {
    float* o = u.row(y);
    const float* b = back.row(y);
    for (int x = 0; x < u.width; ++x) o[x] = std::max(o[x], b[x]);
  });
  return u;
}

constexpr int kNeighbours[8][2] = {{-1, -1}, {0, -1}, {1, -1}, {-1, 0},
                                   {1, 0},   {-1, 1}, {0, 1},  {1, 1}};
constexpr int kSides[4][2] = {{0, -1}, {-1, 0}, {1, 0}, {0, 1}};

class BandFinder {
 public:
  BandFinder(const Masks& m, const Nearest& n, double width)
      : m_(m), n_(n), width_(width), box_(n.box) {}

  Image fixedBand() const {
    Image band(m_.u.width, m_.u.height, 1);
    forEachOutside([&](int x, int y, float d) {
      band.at(x, y)[0] = float(std::clamp(width_ + 0.5 - d, 0.0, 1.0));
    });
    return band;
  }

  Image autoBand(int threads) {
    // Samples for the pixels near the edge alone (a few per cent of the box), in row order,
    // and the antialiased matte pixels beside which ink may lie: each row sampled alone, the
    // rows then joined in order, so `threads` changes nothing.
    struct Row {
      std::vector<EdgeSample> samples;
      std::vector<std::array<int, 2>> soft;
    };
    std::vector<Row> rows(std::size_t(box_.height()));
    forRows(box_.height(), threads, [&](int by) {
      const int y = box_.y1 + by;
      Row& row = rows[std::size_t(by)];
      for (int x = box_.x1; x < box_.x2; ++x) {
        const float u = m_.u.at(x, y)[0];
        const float d = n_.distance[n_.index(x, y)];
        if (u >= kInside) {
          if (u < 1.0f) row.soft.push_back({x, y});
          continue;
        }
        if (!(d <= width_ + 1.5)) continue;
        row.samples.push_back(sampleEdge(m_, n_, x, y, width_));
        row.samples.back().mayBeInk = d <= width_;  // else at most its outer rim
      }
    });
    slot_.assign(std::size_t(box_.width()) * box_.height(), kNoPixel);
    samples_.clear();
    std::vector<std::array<int, 2>> soft;
    std::size_t sampleCount = 0, softCount = 0;
    for (const Row& row : rows) {
      sampleCount += row.samples.size();
      softCount += row.soft.size();
    }
    samples_.reserve(sampleCount);
    soft.reserve(softCount);
    for (Row& row : rows) {
      for (EdgeSample& e : row.samples) {
        slot_[n_.index(e.x, e.y)] = int(samples_.size());
        samples_.push_back(e);
      }
      soft.insert(soft.end(), row.soft.begin(), row.soft.end());
    }
    markConnectedInk();
    crossFillStrips();
    takeEnclosedPockets();
    markSoftRim();
    // Each pixel's coverage reads the samples alone and is its own pixel's (the samples lie
    // outside the matte, the soft pixels inside): blocks of them on every thread.
    Image band(m_.u.width, m_.u.height, 1);
    constexpr int kPixelsPerItem = 4096;
    const std::size_t pixels = samples_.size() + soft.size();
    parallelFor(int((pixels + kPixelsPerItem - 1) / kPixelsPerItem), threads, [&](int item) {
      const std::size_t end = std::min(pixels, std::size_t(item + 1) * kPixelsPerItem);
      for (std::size_t i = std::size_t(item) * kPixelsPerItem; i < end; ++i) {
        const int x = i < samples_.size() ? samples_[i].x : soft[i - samples_.size()][0];
        const int y = i < samples_.size() ? samples_[i].y : soft[i - samples_.size()][1];
        band.at(x, y)[0] = coverage(x, y);
      }
    });
    return band;
  }

 private:
  template <class Fn>
  void forEachOutside(const Fn& fn) const {
    for (int y = box_.y1; y < box_.y2; ++y) {
      for (int x = box_.x1; x < box_.x2; ++x) {
        const float d = n_.distance[n_.index(x, y)];
        if (m_.u.at(x, y)[0] < kInside && d <= width_ + 1.5) fn(x, y, d);
      }
    }
  }

  float distanceAt(int x, int y) const { return n_.distance[n_.index(x, y)]; }
  int slotAt(int x, int y) const { return box_.contains(x, y) ? slot_[n_.index(x, y)] : kNoPixel; }
  const EdgeSample* sampleAt(int x, int y) const {
    const int slot = slotAt(x, y);
    return slot == kNoPixel ? nullptr : &samples_[std::size_t(slot)];
  }
  static bool inkCandidate(const EdgeSample* e) {
    return e != nullptr && e->mayBeInk && (e->dark || e->light);
  }
  bool isInk(int x, int y) const {
    const EdgeSample* e = sampleAt(x, y);
    return e != nullptr && e->ink;
  }

  // Marks the ink pixels reached from the object's edge through ink pixels of the same kind
  // (dark or light; 8-connected): a set, the same whatever order it is found in.
  void markConnectedInk() {
    std::vector<std::array<int, 2>> stack;
    for (EdgeSample& e : samples_) {
      if (!inkCandidate(&e) || !touchesObject(e.x, e.y)) continue;
      e.ink = true;
      stack.push_back({e.x, e.y});
    }
    floodInk(stack);
  }

  // Marks the ink candidates reached from the ink samples on `stack` through ink candidates of
  // the same kind.
  void floodInk(std::vector<std::array<int, 2>>& stack) {
    flood(stack, [](EdgeSample& e, const EdgeSample& from) {
      if (!inkCandidate(&e) || e.ink || e.light != from.light) return false;
      e.ink = true;
      return true;
    });
  }

  // Grows a region from the samples on `stack` to their 8 neighbours: `take(sample, from)`
  // marks a neighbour and returns true when it joins, and the region grows on from it.
  template <class Take>
  void flood(std::vector<std::array<int, 2>>& stack, Take take) {
    while (!stack.empty()) {
      const auto [x, y] = stack.back();
      stack.pop_back();
      for (const auto& o : kNeighbours) {
        const int slot = slotAt(x + o[0], y + o[1]);
        if (slot == kNoPixel) continue;
        if (!take(samples_[std::size_t(slot)], *sampleAt(x, y))) continue;
        stack.push_back({x + o[0], y + o[1]});
      }
    }
  }

  // A matte traced inside the line leaves a strip of the object's fill outside it, then the
  // line: the strip is found from the fill samples beside the matte's edge through samples
  // unlike the background (8-connected), the ink beside the strip joins the band (and the ink
  // connected to it), and the strip is kept where ink lies beyond it. A strip with no ink beyond
  // (a region of the background coloured like the fill, or a soft edge) is left as it was.
  void crossFillStrips() {
    std::vector<std::array<int, 2>> stack;
    for (EdgeSample& e : samples_) {
      if (!e.fill || !e.mayBeInk || !touchesObject(e.x, e.y)) continue;
      e.strip = true;
      stack.push_back({e.x, e.y});
    }
    if (stack.empty()) return;  // no fill outside the mattes: the mattes reach the line
    flood(stack, [this](EdgeSample& e, const EdgeSample& from) {
      if (e.strip || !e.mayBeInk || inkCandidate(&e) || !joinsStrip(e, from)) return false;
      e.strip = true;
      return true;
    });
    for (EdgeSample& e : samples_) {
      if (!inkCandidate(&e) || e.ink || !besideStrip(e.x, e.y)) continue;
      e.ink = true;
      stack.push_back({e.x, e.y});
    }
    floodInk(stack);
    keepStripsBeforeInk();
  }

  // Whether sample `e` beside strip sample `from` is of the strip: of the fill, unlike the
  // background, a mix of the fill and an ink candidate beside it (the line's antialiased inner
  // edge), or, where its way outward meets no colour unlike the fill (a pocket between two
  // parts), of `from`'s colour. Each test reads `e` and `from` alone: the strip is a set.
  bool joinsStrip(const EdgeSample& e, const EdgeSample& from) const {
    if (e.fill || unlikeBackground(e) || mixOfFillAndInk(e)) return true;
    if (e.object.luma < 0 || e.background.luma < 0 ||
        distanceOf(e.object.edgeUnlike, e.background.farRgb) >= kLineContrast) {
      return false;
    }
    const Rgb own = rgbOf(m_.plate.at(from.x, from.y));
    return std::sqrt(distance2(m_.plate.at(e.x, e.y), own)) < kLineContrast;
  }

  // Whether sample `e`'s colour lies on the way from the fill at the matte's edge to that of an
  // ink candidate beside it.
  bool mixOfFillAndInk(const EdgeSample& e) const {
    if (e.object.luma < 0) return false;
    const float* c = m_.plate.at(e.x, e.y);
    for (const auto& o : kNeighbours) {
      const EdgeSample* n = sampleAt(e.x + o[0], e.y + o[1]);
      if (!inkCandidate(n)) continue;
      if (rimShare(c, e.object.edgeUnlike, rgbOf(m_.plate.at(n->x, n->y))) > 0.0f) return true;
    }
    return false;
  }

  // Whether sample `e`'s colour is as far from the background beyond as (1 - kSameLine) of the
  // fill's distance from it (the fill at the matte's edge): the fill's shades, its mixes with
  // the line and with the inner lines drawn across it, not the background's.
  bool unlikeBackground(const EdgeSample& e) const {
    if (e.object.luma < 0 || e.background.luma < 0) return false;
    const float* c = m_.plate.at(e.x, e.y);
    const float toBackground = distanceOf(e.object.edgeUnlike, e.background.farRgb);
    return toBackground >= kLineContrast &&
           std::sqrt(distance2(c, e.background.farRgb)) > (1.0f - kSameLine) * toBackground;
  }

  // Whether a sample among the 8 beside (x, y) passes `test`.
  template <class Test>
  bool anyBeside(int x, int y, Test test) const {
    for (const auto& o : kNeighbours) {
      const EdgeSample* n = sampleAt(x + o[0], y + o[1]);
      if (n != nullptr && test(*n)) return true;
    }
    return false;
  }

  bool besideStrip(int x, int y) const {
    return anyBeside(x, y, [](const EdgeSample& n) { return n.strip; });
  }

  // A strip sample is kept where ink, or a kept strip sample, lies beside it farther from the
  // object, or where its way outward meets the object again (between two parts, as where a
  // matte traced inside splits at a narrow neck): taken from the farthest in, each sees its
  // final neighbours (ties by index: a set).
  void keepStripsBeforeInk() {
    std::vector<int> strip;
    for (std::size_t i = 0; i < samples_.size(); ++i) {
      if (samples_[i].strip) strip.push_back(int(i));
    }
    auto distanceOfSample = [&](int i) {
      const EdgeSample& e = samples_[std::size_t(i)];
      return distanceAt(e.x, e.y);
    };
    std::sort(strip.begin(), strip.end(), [&](int a, int b) {
      const float da = distanceOfSample(a), db = distanceOfSample(b);
      return da != db ? da > db : a < b;
    });
    for (const int i : strip) {
      EdgeSample& e = samples_[std::size_t(i)];
      const float d = distanceOfSample(i);
      e.kept = e.background.refused;
      for (const auto& o : kNeighbours) {
        if (e.kept) break;
        const int slot = slotAt(e.x + o[0], e.y + o[1]);
        if (slot == kNoPixel || !(distanceOfSample(slot) > d)) continue;
        const EdgeSample& n = samples_[std::size_t(slot)];
        if (n.ink || n.kept) {
          e.kept = true;
          break;
        }
      }
    }
  }

  // Whether a kept strip sample lies beside (x, y), nearer the object than `distance`.
  bool keptBeside(int x, int y, float distance) const {
    return anyBeside(
        x, y, [&](const EdgeSample& n) { return n.kept && distanceAt(n.x, n.y) < distance; });
  }

  // Where a handle leaves the body at a sharp angle, the wedge between them narrows below the
  // ink's width and the outline fills it; its pixels look along the line, not across it, and
  // see no background beyond. Such pockets are found as the samples the open background does
  // not reach: it spreads (4-connected) from the samples beside pixels beyond the band, through
  // those not ink and at least kOpenShare as bright as where it came in (the line's antialiased
  // rim stops it as the line does). A pocket's pixels are ink where they are darker than the
  // object: left out, they would be background the fill carries across the rows of the hole.
  void takeEnclosedPockets() {
    std::vector<float> reached(samples_.size(), -1.0f);  // the luma it came in with; -1: not
    std::vector<int> stack;
    for (std::size_t i = 0; i < samples_.size(); ++i) {
      const float beyond = backgroundBeside(samples_[i].x, samples_[i].y);
      if (samples_[i].ink || samples_[i].kept || beyond < 0 ||
          samples_[i].luma < kOpenShare * beyond) {
        continue;
      }
      reached[i] = beyond;
      stack.push_back(int(i));
    }
    while (!stack.empty()) {
      const int from = stack.back();
      stack.pop_back();
      const EdgeSample& e = samples_[std::size_t(from)];
      for (const auto& o : kSides) {
        const int slot = slotAt(e.x + o[0], e.y + o[1]);
        if (slot == kNoPixel || reached[std::size_t(slot)] >= 0) continue;
        const EdgeSample& n = samples_[std::size_t(slot)];
        if (n.ink || n.kept || n.luma < kOpenShare * reached[std::size_t(from)]) continue;
        reached[std::size_t(slot)] = reached[std::size_t(from)];
        stack.push_back(slot);
      }
    }
    for (std::size_t i = 0; i < samples_.size(); ++i) {
      EdgeSample& e = samples_[i];
      if (e.ink || e.kept || reached[i] >= 0 || !e.mayBeInk || e.object.luma < 0) continue;
      if (besideReached(e, reached)) continue;  // the line's own rim: its share of ink is its own
      if (!(e.luma < kInkShare * e.object.luma)) continue;
      e.ink = true;
      e.enclosed = true;
    }
  }

  // A soft edge with no line, where no ink lies beside: the samples whose colour holds a share
  // of the object's (the colour inside least like the background, which is seen at the far end
  // of the walk outward), connected to the
  // object through such samples (8-connected: a set, whatever order it is found in).
  void markSoftRim() {
    std::vector<float> share(samples_.size(), 0.0f);
    std::vector<std::array<int, 2>> stack;
    for (std::size_t i = 0; i < samples_.size(); ++i) {
      const EdgeSample& e = samples_[i];
      if (e.ink || e.kept || !e.mayBeInk || e.object.luma < 0 || e.background.luma < 0 ||
          inkBeside(e.x, e.y) || lineInside(e)) {
        continue;
      }
      share[i] = rimShare(m_.plate.at(e.x, e.y), e.object.unlike, e.background.farRgb);
    }
    // A soft edge is wider than a pixel (a rim of one pixel is the fill's: its weight leaves
    // out a pixel round the mattes): it starts beside the object and goes on farther out.
    for (std::size_t i = 0; i < samples_.size(); ++i) {
      const EdgeSample& e = samples_[i];
      if (!(share[i] > 0.0f) || !touchesObject(e.x, e.y) || !rimGoesOn(e, share[i], share))
        continue;
      samples_[i].rim = share[i];
      stack.push_back({e.x, e.y});
    }
    while (!stack.empty()) {
      const auto [x, y] = stack.back();
      stack.pop_back();
      const EdgeSample& from = *sampleAt(x, y);
      for (const auto& o : kNeighbours) {
        const int slot = slotAt(x + o[0], y + o[1]);
        if (slot == kNoPixel || samples_[std::size_t(slot)].rim > 0.0f) continue;
        if (!fadesFrom(from, samples_[std::size_t(slot)], share[std::size_t(slot)])) continue;
        samples_[std::size_t(slot)].rim = share[std::size_t(slot)];
        stack.push_back({x + o[0], y + o[1]});
      }
    }
  }

  // Whether sample `to`, of rim share `toShare`, goes on the soft edge of rim sample `from`: it
  // holds a share of the object, less of it where it lies farther out.
  bool fadesFrom(const EdgeSample& from, const EdgeSample& to, float toShare) const {
    if (!(toShare > 0.0f)) return false;
    const float dFrom = n_.distance[n_.index(from.x, from.y)];
    const float dTo = n_.distance[n_.index(to.x, to.y)];
    return dTo <= dFrom + 0.5f || toShare < from.rim - kRimFade;
  }

  // Whether a neighbour of sample `e` (rim share `own`) farther from the object holds a
  // smaller share of it: the edge fades on outward.
  bool rimGoesOn(const EdgeSample& e, float own, const std::vector<float>& share) const {
    const float d = n_.distance[n_.index(e.x, e.y)];
    for (const auto& o : kNeighbours) {
      const int slot = slotAt(e.x + o[0], e.y + o[1]);
      if (slot == kNoPixel) continue;
      const float next = share[std::size_t(slot)];
      const bool farther = n_.distance[n_.index(e.x + o[0], e.y + o[1])] > d + 0.5f;
      if (farther && next > 0.0f && next < own - kRimFade) return true;
    }
    return false;
  }

  // A line along the matte's edge, just inside it (one of its first two pixels inward darker
  // than both sides, or the brightest lighter than both): its rim is the ink's, not a soft
  // edge's.
  static bool lineInside(const EdgeSample& e) {
    const bool dark =
        e.object.edgeDarkestLuma < kInkShare * std::min(e.background.luma, e.object.luma);
    return dark || lighterThanBoth(e.object.luma, e.background.farLuma, e.object.farLuma);
  }

  bool inkBeside(int x, int y) const {
    for (const auto& o : kNeighbours) {
      if (isInk(x + o[0], y + o[1])) return true;
    }
    return false;
  }

  // The brightest luma of the 4-neighbours beyond the band (outside the object, no sample), its
  // own where one is off the box; -1 where none is.
  float backgroundBeside(int x, int y) const {
    float beyond = -1.0f;
    for (const auto& o : kSides) {
      const int nx = x + o[0], ny = y + o[1];
      if (!box_.contains(nx, ny)) {
        beyond = std::max(beyond, lumaOf(m_.plate.at(x, y)));
      } else if (m_.u.at(nx, ny)[0] < kInside && slotAt(nx, ny) == kNoPixel) {
        beyond = std::max(beyond, lumaOf(m_.plate.at(nx, ny)));
      }
    }
    return beyond;
  }

  bool besideReached(const EdgeSample& e, const std::vector<float>& reached) const {
    if (backgroundBeside(e.x, e.y) >= 0) return true;
    for (const auto& o : kSides) {
      const int slot = slotAt(e.x + o[0], e.y + o[1]);
      if (slot != kNoPixel && reached[std::size_t(slot)] >= 0) return true;
    }
    return false;
  }

  bool touchesObject(int x, int y) const {
    for (const auto& o : kNeighbours) {
      const int nx = x + o[0], ny = y + o[1];
      if (box_.contains(nx, ny) && m_.u.at(nx, ny)[0] >= kInside) return true;
    }
    return false;
  }

  // The object's coverage of band pixel (x, y), its matte's share and its ink's: the ink's
  // share of the colour against the inkiest pixel around it (itself included: the darkest, or
  // the lightest of light ink) and the background beyond; an antialiased matte pixel as dark
  // (as light) as the ink beside it is taken whole.
  float coverage(int x, int y) const {
    const float u = m_.u.at(x, y)[0];
    const EdgeSample* own = sampleAt(x, y);
    if (u >= 1.0f || (u < kInside && own == nullptr)) return 0.0f;
    // The fill between the matte and the line, a matte pixel beside it, and the line's inner
    // edge beyond it (a mix of the fill and the ink): the object's whole.
    if (own != nullptr && (own->kept || (own->ink && keptBeside(x, y, distanceAt(x, y))))) {
      return 1.0f;
    }
    if (u >= kInside && keptBeside(x, y, std::numeric_limits<float>::infinity())) return 1.0f;
    const float* darkest = own != nullptr && own->ink ? m_.plate.at(x, y) : nullptr;
    const EdgeSample* darkestSample = darkest != nullptr ? own : nullptr;
    for (const auto& o : kNeighbours) {
      const int nx = x + o[0], ny = y + o[1];
      if (!isInk(nx, ny)) continue;
      const EdgeSample* n = sampleAt(nx, ny);
      if (darkestSample != nullptr && n->light != darkestSample->light) continue;
      const float* p = m_.plate.at(nx, ny);
      const bool inkier = n->light ? lumaOf(p) > lumaOf(darkest == nullptr ? p : darkest)
                                   : lumaOf(p) < lumaOf(darkest == nullptr ? p : darkest);
      if (darkest == nullptr || inkier) {
        darkest = p;
        darkestSample = n;
      }
    }
    if (darkest == nullptr) {
      const float ink = softInkCoverage(x, y, u, own);
      if (ink > 0.0f || own == nullptr || !(own->rim > 0.0f)) return ink;
      return std::max(u, own->rim);  // a soft edge's pixel: the object's share of its colour
    }
    const bool light = darkestSample->light;
    if (u >= kInside) {
      const float c = lumaOf(m_.plate.at(x, y));
      if (light) return lighterThanBoth(c, darkestSample->background.farLuma, 0.0f) ? 1.0f : 0.0f;
      return c < kInkShare * darkestSample->background.luma ? 1.0f : 0.0f;
    }
    if (own->enclosed) return 1.0f;  // no background in the pocket to share the pixel with
    if (own->background.luma < 0) return 0.0f;
    return outsideCoverage(x, y, u, *own, darkest,
                           light ? own->background.farRgb : own->background.rgb);
  }

  // The coverage of band pixel (x, y) outside the matte: its matte's share u and the share of
  // ink `ink` against the background `beyond` in the rest of its colour.
  float outsideCoverage(int x, int y, float u, const EdgeSample& e, const float* ink,
                        const Rgb& beyond) const {
    // The object's own share u (its colour: the brightest just inside) taken out first.
    const float* c = m_.plate.at(x, y);
    Rgb rest{c[0], c[1], c[2]};
    if (e.object.luma >= 0 && u > 0.0f) {
      for (int k = 0; k < 3; ++k) rest[k] = (c[k] - u * e.object.rgb[k]) / (1.0f - u);
    }
    return u + (1.0f - u) * inkShare(rest.data(), rgbOf(ink), beyond);
  }

  // The sides a pixel is dark against: a sample's brightest background and object luma (the
  // background's where the walk inward met no object pixel); -1 where it saw no background.
  static float darkAgainst(const EdgeSample& e) {
    if (e.background.luma < 0) return -1.0f;
    return std::min(e.background.luma, e.object.luma < 0 ? e.background.luma : e.object.luma);
  }

  // The darkest antialiased matte pixel (kInside <= u < 1) among the 8 neighbours of (x, y)
  // darker than kInkShare of `side`; nullptr where none is.
  const float* darkSoftNeighbour(int x, int y, float side) const {
    const float* darkest = nullptr;
    for (const auto& o : kNeighbours) {
      const int nx = x + o[0], ny = y + o[1];
      if (!box_.contains(nx, ny)) continue;
      const float v = m_.u.at(nx, ny)[0];
      if (v < kInside || v >= 1.0f) continue;
      const float* p = m_.plate.at(nx, ny);
      if (lumaOf(p) < kInkShare * side && (darkest == nullptr || lumaOf(p) < lumaOf(darkest))) {
        darkest = p;
      }
    }
    return darkest;
  }

  // A line a pixel or so wide leaves no pixel outside the matte dark enough to be ink (its outer
  // half is a fraction of a pixel, blended with the background): its ink shows in the
  // antialiased matte pixels it shares with the object. So where no ink sample lies beside a
  // sample, a dark antialiased matte pixel beside it stands for the ink, and the sample gets the
  // ink's share of its colour as beside found ink: the band then covers about the same share of
  // the object whatever the line's width in pixels. The matte pixels themselves keep their
  // coverage (taken whole they would add a share of a pixel, more of the object the fewer its
  // lines).
  float softInkCoverage(int x, int y, float u, const EdgeSample* own) const {
    if (u >= kInside || own == nullptr || own->light || darkAgainst(*own) < 0) return 0.0f;
    const float* ink = darkSoftNeighbour(x, y, darkAgainst(*own));
    return ink == nullptr ? 0.0f : outsideCoverage(x, y, u, *own, ink, own->background.rgb);
  }

  const Masks& m_;
  const Nearest& n_;
  double width_;
  PixelRect box_;
  std::vector<int> slot_;  // per box pixel: its sample's index, kNoPixel where none
  std::vector<EdgeSample> samples_;
};

PixelRect grownBox(const Image& u, int margin, int threads) {
  const PixelRect object = boxWhere(u, threads, [](float v) { return v >= kInside; });
  if (u.at(object.x1, object.y1)[0] < kInside && object.width() == 1 && object.height() == 1) {
    return {};
  }
  return PixelRect{object.x1 - margin, object.y1 - margin, object.x2 + margin, object.y2 + margin}
      .intersect(u.rect());
}

}  // namespace

OutlineBand findOutlineBand(const Image& plate, const Image& front, const Image& back,
                            const Image& shadow, const InkOutlineParams& params, int threads) {
  OutlineBand out;
  if (params.mode == OutlineMode::Off || params.width <= 0) return out;
  const double width = params.width;  // image pixels
  const Image u = unionOf(front, back, threads);
  const PixelRect box = grownBox(u, int(std::ceil(width)) + 5, threads);
  if (box.empty()) return out;
  const Nearest n = nearestObjectPixel(u, box, threads);
  const Masks masks{plate, u, shadow};
  BandFinder finder(masks, n, width);
  out.coverage = params.mode == OutlineMode::Fixed ? finder.fixedBand() : finder.autoBand(threads);
  // Which half each band pixel borders: that of its nearest object pixel (its own, inside).
  out.front.assign(std::size_t(u.width) * u.height, 0);
  forRows(box.height(), threads, [&](int by) {
    const int y = box.y1 + by;
    for (int x = box.x1; x < box.x2; ++x) {
      const std::size_t i = n.index(x, y);
      if (out.coverage.at(x, y)[0] <= 0.0f || n.x[i] == kNoPixel) continue;
      const bool inside = u.at(x, y)[0] >= kInside;
      const float f = inside ? front.at(x, y)[0] : front.at(n.x[i], n.y[i])[0];
      out.front[std::size_t(y) * u.width + x] = f >= kInside ? 1 : 0;
    }
  });
  return out;
}

void addOutlineBand(const OutlineBand& band, Image& front, Image& back, int threads) {
  if (band.coverage.empty()) return;
  const bool hasBack = !back.empty();
  forRows(front.height, threads, [&](int y) {
    const float* a = band.coverage.row(y);
    float* f = front.row(y);
    float* b = hasBack ? back.row(y) : nullptr;
    for (int x = 0; x < front.width; ++x) {
      if (a[x] <= 0.0f) continue;
      if (!hasBack || band.front[std::size_t(y) * front.width + x]) f[x] = std::max(f[x], a[x]);
      if (hasBack) b[x] = std::max(b[x], a[x]);
    }
  });
}

}  // namespace crackfx::detail
