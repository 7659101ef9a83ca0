#include "layers/texture_fill.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "crackfx/parallel.h"
#include "layers/push_pull.h"
#include "layers/row_fill.h"

namespace crackfx::detail {
namespace {

constexpr int kRowSpan = 2;  // coarse pixels either side of a pixel predicted from its row
constexpr double kTextureLevel = 0.01;       // row error under which the background is bands
constexpr double kBetterThanRows = 0.5;      // a step must at least halve the row error
constexpr int kDeepMargin = 2;               // pixels between a copied pixel and any unknown one
constexpr int kCoarseLines = 256;            // the coarse search's height, about
constexpr double kLongestStep = 0.25;        // the longest step searched, share of the height
constexpr int kShortestStep = 2;             // pixels of the search's level, either axis
constexpr int kCandidates = 6;               // coarse steps refined at full resolution
constexpr int kMultiples = 4;                // multiples of the best step tried
constexpr double kLeastFraction = 1.0 / 32;  // pixels: a step's fraction below it is 0
constexpr int kCoarseSamples = 600, kFineSamples = 4000;  // pixels around the hole compared
constexpr int kRowSamples = 20000;                        // for the row error
constexpr double kBandTolerance = 0.25;  // summed RGBA: a copy this much further from the row
                                         // fill than the nearest is of another band

constexpr double kInfinite = std::numeric_limits<double>::infinity();

bool isKnown(float w) {
  return w >= 1.0f;  // weights above 1 count as 1, as in the row fill
}

// One level of the search: RGBA pixels in rows and which of them may be compared or copied.
struct Level {
  int width = 0, height = 0;
  const float* rgba = nullptr;
  std::vector<std::uint8_t> usable;
  std::vector<float> own;  // the coarse level's pixels (the full level reads the plate)

  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  bool usableAt(int x, int y) const {
    return inside(x, y) && usable[std::size_t(y) * std::size_t(width) + std::size_t(x)] != 0;
  }
  const float* at(int x, int y) const {
    return rgba + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
  }
};

struct Point {
  int x, y;
};

double difference(const float* a, const float* b) {
  double d = 0;
  for (int c = 0; c < 4; ++c) d += std::fabs(double(a[c]) - double(b[c]));
  return d;
}

// The spacing of a grid of about `most` points over `box`.
int gridStride(const PixelRect& box, int most) {
  const double area = double(box.width()) * double(box.height());
  return std::max(1, int(std::ceil(std::sqrt(area / double(most)))));
}

// The usable pixels of `level` in `box` on a grid of about `most` of them, in row order.
std::vector<Point> ringSamples(const Level& level, const PixelRect& box, int most) {
  const int stride = gridStride(box, most);
  std::vector<Point> samples;
  for (int y = box.y1; y < box.y2; y += stride) {
    for (int x = box.x1; x < box.x2; x += stride) {
      if (level.usableAt(x, y)) samples.push_back({x, y});
    }
  }
  return samples;
}

// Catmull-Rom's weights of the four pixels around a position `t` past the second one: a cubic
// that passes through the pixels, so a thin line copied by a fraction of a pixel keeps more of
// its darkness than between two pixels alone; (0, 1, 0, 0) at t = 0.
void cubicWeights(float t, float* w) {
  const float t2 = t * t, t3 = t2 * t;
  w[0] = 0.5f * (-t + 2 * t2 - t3);
  w[1] = 0.5f * (2 - 5 * t2 + 3 * t3);
  w[2] = 0.5f * (t + 4 * t2 - 3 * t3);
  w[3] = 0.5f * (-t2 + t3);
}

// The pixel of `level` at (x, y), pixel centres at whole numbers: cubic between the 4 x 4
// around it, held within the range of those pixels (no ringing past a dark line, an opaque
// plate's alpha stays 1), exactly the pixel's bits at a whole position; false when one it needs
// is not usable.
bool sampleAt(const Level& level, double x, double y, float* out) {
  const double fx = std::floor(x), fy = std::floor(y);
  if (fx == x && fy == y) {  // a whole step: the pixel itself
    if (!level.usableAt(int(fx), int(fy))) return false;
    std::copy(level.at(int(fx), int(fy)), level.at(int(fx), int(fy)) + 4, out);
    return true;
  }
  float wx[4], wy[4];
  cubicWeights(float(x - fx), wx);
  cubicWeights(float(y - fy), wy);
  float lo[4], hi[4];
  bool first = true;
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      const float share = wx[i] * wy[j];
      if (share == 0.0f) continue;
      const int px = int(fx) + i - 1, py = int(fy) + j - 1;
      if (!level.usableAt(px, py)) return false;
      const float* c = level.at(px, py);
      for (int k = 0; k < 4; ++k) {
        out[k] = first ? share * c[k] : out[k] + share * c[k];
        lo[k] = first ? c[k] : std::min(lo[k], c[k]);
        hi[k] = first ? c[k] : std::max(hi[k], c[k]);
      }
      first = false;
    }
  }
  for (int k = 0; k < 4; ++k) out[k] = std::clamp(out[k], lo[k], hi[k]);
  return true;
}

// The mean difference between each sample and its partners a step either way, `partner(p,
// sign, out)` (so d and -d err alike), over the pairs it gives; infinite when there are fewer
// pairs than half the samples.
template <class Partner>
double meanError(const Level& level, const std::vector<Point>& samples, const Partner& partner) {
  double sum = 0;
  std::size_t count = 0;
  float other[4];
  for (const Point& p : samples) {
    for (int sign : {1, -1}) {
      if (!partner(p, sign, other)) continue;
      sum += difference(level.at(p.x, p.y), other);
      ++count;
    }
  }
  if (count == 0 || 2 * count < samples.size()) return kInfinite;
  return sum / double(count);
}

// meanError of the whole step (dx, dy).
double stepError(const Level& level, const std::vector<Point>& samples, int dx, int dy) {
  return meanError(level, samples, [&](const Point& p, int sign, float* out) {
    const int x = p.x + sign * dx, y = p.y + sign * dy;
    if (!level.usableAt(x, y)) return false;
    std::copy(level.at(x, y), level.at(x, y) + 4, out);
    return true;
  });
}

// meanError of a step by a fraction of a pixel, its partners bilinear.
double fractionalError(const Level& level, const std::vector<Point>& samples, double dx,
                       double dy) {
  return meanError(level, samples, [&](const Point& p, int sign, float* out) {
    return sampleAt(level, p.x + sign * dx, p.y + sign * dy, out);
  });
}

// The mean difference between each known pixel of a grid over `ring` and the mean of its row
// neighbours `span` away: zero on bands and on gradients, which the row fill continues exactly.
double rowError(const Image& colour, const Image& weight, const PixelRect& ring, int span) {
  auto known = [&](int x, int y) {
    return x >= 0 && x < colour.width && isKnown(weight.at(x, y)[0]);
  };
  const int stride = gridStride(ring, kRowSamples);
  double sum = 0;
  std::size_t count = 0;
  for (int y = ring.y1; y < ring.y2; y += stride) {
    for (int x = ring.x1; x < ring.x2; x += stride) {
      if (!known(x, y) || !known(x - span, y) || !known(x + span, y)) continue;
      const float* l = colour.at(x - span, y);
      const float* r = colour.at(x + span, y);
      float mid[4];
      for (int c = 0; c < 4; ++c) mid[c] = 0.5f * (l[c] + r[c]);
      sum += difference(colour.at(x, y), mid);
      ++count;
    }
  }
  return count == 0 ? 0.0 : sum / double(count);
}

// Known pixels kDeepMargin or more from any unknown one (the frame's edge is no unknown pixel):
// a row pass then a column pass of the known mask.
Level deepLevel(const Image& colour, const Image& weight, int threads) {
  const int w = colour.width, h = colour.height;
  std::vector<std::uint8_t> rows(std::size_t(w) * std::size_t(h), 0);
  forRows(h, threads, [&](int y) {
    const float* wr = weight.row(y);
    int unknownAt = -1 - 2 * kDeepMargin;  // the last unknown pixel at or before x + margin
    for (int x = 0; x < w + kDeepMargin; ++x) {
      if (x < w && !isKnown(wr[x])) unknownAt = x;
      const int centre = x - kDeepMargin;
      if (centre >= 0) rows[std::size_t(y) * w + centre] = x - unknownAt > 2 * kDeepMargin;
    }
  });
  Level level;
  level.width = w;
  level.height = h;
  level.rgba = colour.data();
  level.usable.assign(std::size_t(w) * std::size_t(h), 0);
  forRows(h, threads, [&](int y) {
    const int y1 = std::max(0, y - kDeepMargin), y2 = std::min(h - 1, y + kDeepMargin);
    for (int x = 0; x < w; ++x) {
      bool deep = true;
      for (int sy = y1; sy <= y2 && deep; ++sy) deep = rows[std::size_t(sy) * w + x] != 0;
      level.usable[std::size_t(y) * w + x] = deep ? 1 : 0;
    }
  });
  return level;
}

// `fine` box-filtered by `f`: a coarse pixel is usable when its f x f fine pixels all are.
Level coarseLevel(const Level& fine, int f, int threads) {
  Level level;
  level.width = fine.width / f;
  level.height = fine.height / f;
  level.own.assign(std::size_t(level.width) * std::size_t(level.height) * 4, 0.0f);
  level.usable.assign(std::size_t(level.width) * std::size_t(level.height), 0);
  const float norm = 1.0f / float(f * f);
  forRows(level.height, threads, [&](int cy) {
    for (int cx = 0; cx < level.width; ++cx) {
      float sum[4] = {0, 0, 0, 0};
      bool usable = true;
      for (int y = cy * f; y < cy * f + f; ++y) {
        for (int x = cx * f; x < cx * f + f; ++x) {
          usable = usable && fine.usableAt(x, y);
          for (int c = 0; c < 4; ++c) sum[c] += fine.at(x, y)[c];
        }
      }
      const std::size_t i = std::size_t(cy) * std::size_t(level.width) + std::size_t(cx);
      for (int c = 0; c < 4; ++c) level.own[i * 4 + c] = sum[c] * norm;
      level.usable[i] = usable ? 1 : 0;
    }
  });
  level.rgba = level.own.data();
  return level;
}

PixelRect grown(const PixelRect& box, int by, int width, int height) {
  return PixelRect{box.x1 - by, box.y1 - by, box.x2 + by, box.y2 + by}.intersect(
      PixelRect{0, 0, width, height});
}

struct Step {
  int dx, dy;
  double error;
};

// stepError of every step in `steps` (each alone: the result does not depend on `threads`).
void measureSteps(const Level& level, const std::vector<Point>& samples, std::vector<Step>& steps,
                  int threads) {
  parallelFor(int(steps.size()), threads, [&](int i) {
    Step& s = steps[std::size_t(i)];
    s.error = stepError(level, samples, s.dx, s.dy);
  });
}

// Every step of the coarse level up to `longest` on either axis, one of each pair d, -d.
std::vector<Step> coarseSteps(int longest) {
  std::vector<Step> steps;
  for (int dy = 0; dy <= longest; ++dy) {
    for (int dx = -longest; dx <= longest; ++dx) {
      if (dy == 0 && dx <= 0) continue;
      if (std::max(std::abs(dx), dy) < kShortestStep) continue;
      steps.push_back({dx, dy, kInfinite});
    }
  }
  return steps;
}

// The best kCandidates coarse steps that are local minima of the error: each no worse than the
// steps around it, so that one basin does not take every place. `longest` bounds the steps.
std::vector<Step> bestMinima(const std::vector<Step>& steps, int longest) {
  const int side = 2 * longest + 1;
  std::vector<double> error(std::size_t(side) * std::size_t(side), kInfinite);
  auto cell = [&](int dx, int dy) -> double& {
    return error[std::size_t(dy + longest) * std::size_t(side) + std::size_t(dx + longest)];
  };
  for (const Step& s : steps) cell(s.dx, s.dy) = cell(-s.dx, -s.dy) = s.error;
  std::vector<Step> minima;
  for (const Step& s : steps) {
    if (!(s.error < kInfinite)) continue;
    bool lowest = true;
    for (int ny = s.dy - 1; ny <= s.dy + 1 && lowest; ++ny) {
      for (int nx = s.dx - 1; nx <= s.dx + 1 && lowest; ++nx) {
        if (std::max(std::abs(nx), std::abs(ny)) > longest) continue;
        lowest = !(cell(nx, ny) < s.error);
      }
    }
    if (lowest) minima.push_back(s);
  }
  std::stable_sort(minima.begin(), minima.end(),
                   [](const Step& a, const Step& b) { return a.error < b.error; });
  if (int(minima.size()) > kCandidates) minima.resize(std::size_t(kCandidates));
  return minima;
}

// The full-resolution steps within `f` of each coarse candidate scaled by `f`.
std::vector<Step> refinedSteps(const std::vector<Step>& candidates, int f) {
  std::vector<Step> steps;
  for (const Step& c : candidates) {
    for (int dy = c.dy * f - f; dy <= c.dy * f + f; ++dy) {
      for (int dx = c.dx * f - f; dx <= c.dx * f + f; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) < kShortestStep) continue;
        steps.push_back({dx, dy, kInfinite});
      }
    }
  }
  return steps;
}

// The first step of least error (infinite when there is none).
Step lowest(const std::vector<Step>& steps) {
  Step best{0, 0, kInfinite};
  for (const Step& s : steps) {
    if (s.error < best.error) best = s;
  }
  return best;
}

// The steps within a pixel of 2, 3... times `step` that fit in the frame: a pattern whose period
// is not a whole number of pixels repeats more exactly at some multiple of it, and the copies
// then drift less.
std::vector<Step> multiplesOf(const Step& step, int width, int height) {
  std::vector<Step> steps;
  for (int m = 2; m <= kMultiples; ++m) {
    for (int dy = m * step.dy - 1; dy <= m * step.dy + 1; ++dy) {
      for (int dx = m * step.dx - 1; dx <= m * step.dx + 1; ++dx) {
        if (std::abs(dx) < width / 2 && std::abs(dy) < height / 2)
          steps.push_back({dx, dy, kInfinite});
      }
    }
  }
  return steps;
}

// Where the error is least between three errors a pixel apart, from the middle one, within half
// a pixel of it: the meeting point of two lines of equal and opposite slope through them (the
// error of a pattern of sharp edges grows as a V with the shift, not a parabola); 0 when they make
// no valley.
double valley(double before, double at, double after) {
  const double rise = std::max(before, after) - at;
  if (!std::isfinite(rise) || !(rise > 0) || at > std::min(before, after)) return 0;
  return std::clamp(0.5 * (before - after) / rise, -0.5, 0.5);
}

// A fraction of a pixel, 0 when it is too small to tell from the errors' noise.
double snapped(double fraction) {
  return std::fabs(fraction) < kLeastFraction ? 0.0 : fraction;
}

// The step to a fraction of a pixel (a pattern drawn at 66.56 pixels a board drifts by 0.44 of
// a pixel at each whole step): the valley of the errors beside `best` on each axis, kept when its
// bilinear copies predict better.
void refineFraction(const Level& deep, const std::vector<Point>& samples, const Step& best,
                    int threads, TextureStep& found) {
  std::vector<Step> beside = {{best.dx - 1, best.dy, kInfinite},
                              {best.dx + 1, best.dy, kInfinite},
                              {best.dx, best.dy - 1, kInfinite},
                              {best.dx, best.dy + 1, kInfinite}};
  measureSteps(deep, samples, beside, threads);
  const double ox = valley(beside[0].error, best.error, beside[1].error);
  const double oy = valley(beside[2].error, best.error, beside[3].error);
  if (std::fabs(ox) < kLeastFraction && std::fabs(oy) < kLeastFraction) return;
  const double error = fractionalError(deep, samples, best.dx + snapped(ox), best.dy + snapped(oy));
  if (!(error < found.stepError)) return;
  found.dx = best.dx + snapped(ox);
  found.dy = best.dy + snapped(oy);
  found.stepError = error;
}

// The colour copied into (x, y), `rowFilled` the row fill there: the nearest usable pixel k
// steps away (k = 1, -1, 2, -2...), unless the step changes rows (by a pixel or more: a
// fraction is a pattern's drift) and the nearest the other way is nearer the row fill by more
// than kBandTolerance. A step slanted along the pattern
// (diagonal stripes) may cross from the wall into the floor below it: the floor's pixel is far
// from the wall's row fill, and the wall's pixel the other way, past the hole, is copied. A step
// along the rows stays in the pixel's own band, and copies as it finds.
bool stepSource(const Level& deep, int x, int y, double dx, double dy, const float* rowFilled,
                float* out) {
  float found[2][4];
  int order[2], count = 0;  // the ways with a usable pixel, nearest first
  bool has[2] = {false, false}, left[2] = {false, false};  // each way: found; past the frame
  const int wanted = std::fabs(dy) >= 1.0 ? 2 : 1;         // along the rows: the nearest alone
  for (int k = 1; count < wanted && !((has[0] || left[0]) && (has[1] || left[1])); ++k) {
    for (int way = 0; way < 2; ++way) {
      if (left[way] || has[way] || count == wanted) continue;
      const double sign = way == 0 ? 1.0 : -1.0;
      const double px = x + sign * k * dx, py = y + sign * k * dy;
      if (!deep.inside(int(std::floor(px)), int(std::floor(py)))) {
        left[way] = true;
      } else if (sampleAt(deep, px, py, found[way])) {
        has[way] = true;
        order[count++] = way;
      }
    }
  }
  if (count == 0) return false;
  int pick = order[0];
  if (count == 2 && difference(found[order[1]], rowFilled) + kBandTolerance <
                        difference(found[order[0]], rowFilled)) {
    pick = order[1];
  }
  std::copy(found[pick], found[pick] + 4, out);
  return true;
}

}  // namespace

namespace {

// findTextureStep, keeping the level of the pixels that may be copied (empty when the background
// is bands).
TextureStep searchStep(const Image& colour, const Image& weight, const PixelRect& hole, int threads,
                       Level& deep) {
  assert(colour.channels == 4 && weight.channels == 1 && colour.rect() == weight.rect());
  TextureStep found;
  const int f = std::max(1, colour.height / kCoarseLines);
  const int longest = std::max(kShortestStep * f + f, int(kLongestStep * colour.height));
  if (colour.width < 4 * kShortestStep * f || colour.height < 4 * kShortestStep * f) return found;
  const PixelRect ring = grown(hole, longest, colour.width, colour.height);
  found.rowError = rowError(colour, weight, ring, kRowSpan * f);
  if (found.rowError < kTextureLevel) return found;

  deep = deepLevel(colour, weight, threads);
  const Level coarse = coarseLevel(deep, f, threads);
  const PixelRect coarseRing{ring.x1 / f, ring.y1 / f, ring.x2 / f, ring.y2 / f};
  std::vector<Step> steps = coarseSteps(longest / f);
  measureSteps(coarse, ringSamples(coarse, coarseRing, kCoarseSamples), steps, threads);
  std::vector<Step> fine = refinedSteps(bestMinima(steps, longest / f), f);
  const std::vector<Point> samples = ringSamples(deep, ring, kFineSamples);
  measureSteps(deep, samples, fine, threads);
  Step best = lowest(fine);
  if (best.error < kInfinite) {
    std::vector<Step> multiples = multiplesOf(best, colour.width, colour.height);
    measureSteps(deep, samples, multiples, threads);
    const Step longer = lowest(multiples);
    if (longer.error < best.error) best = longer;
  }
  found.dx = best.dx;
  found.dy = best.dy;
  found.stepError = best.error;
  if (best.error > 0 && best.error < kInfinite) refineFraction(deep, samples, best, threads, found);
  found.found = best.error <= kBetterThanRows * found.rowError;
  return found;
}

// The box of the pixels of weight below 1 (unknownBox), found in `roi`, which holds them all.
PixelRect unknownIn(const Image& weight, const PixelRect& roi, int threads) {
  const Image window = Image::borrow(weight.row(roi.y1), weight.width, roi.height(), 1);
  const PixelRect box = unknownBox(window, threads);
  return {box.x1, box.y1 + roi.y1, box.x2, box.y2 + roi.y1};
}

}  // namespace

TextureStep findTextureStep(const Image& colour, const Image& weight, const PixelRect& hole,
                            int threads) {
  Level deep;
  return searchStep(colour, weight, hole, threads, deep);
}

void backgroundFill(Image& dst, const Image& colour, const Image& weight, const PixelRect& roi,
                    int threads) {
  rowFill(dst, colour, weight, roi, threads);
  if (roi.empty()) return;
  const PixelRect hole = unknownIn(weight, roi, threads);
  Level deep;
  const TextureStep step = searchStep(colour, weight, hole, threads, deep);
  if (!step.found) return;
  forRows(roi.height(), threads, [&](int wy) {
    const int y = roi.y1 + wy;
    const float* w = weight.row(y);
    for (int x = roi.x1; x < roi.x2; ++x) {
      if (isKnown(w[x])) continue;
      float s[4];
      float* o = dst.at(x - roi.x1, wy);
      // The row fill of the pixel's background share: the fill as rowFill left it, less the
      // plate's known share (a pixel of weight w is colour x w + fill x (1 - w)).
      const float keep = std::clamp(w[x], 0.0f, 1.0f);
      const float* c = colour.at(x, y);
      float rowFilled[4];
      for (int k = 0; k < 4; ++k) rowFilled[k] = (o[k] - c[k] * keep) / (1.0f - keep);
      if (!stepSource(deep, x, y, step.dx, step.dy, rowFilled, s)) continue;
      for (int k = 0; k < 4; ++k) o[k] = c[k] * keep + (1.0f - keep) * s[k];
    }
  });
}

}  // namespace crackfx::detail
