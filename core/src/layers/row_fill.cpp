#include "layers/row_fill.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cassert>
#include <cmath>
#include <vector>

#include "layers/push_pull.h"

namespace crackfx::detail {
namespace {

using Rgba = std::array<float, 4>;

constexpr int kSideSamples = 5;       // known pixels looked at on each side of a run
constexpr float kAlikeSides = 0.08f;  // largest channel difference of sides that blend
// A side's trend is used where its change over the nearer and the farther pixels agrees to
// this share; the curve across the run strays from the straight ramp by at most kMaxBulge of
// the sides' colour.
constexpr float kTrendAgreement = 0.5f;
constexpr float kMaxBulge = 0.15f;
// A run with one side (at the frame's edge) in a column goes on the way the column runs there:
// its trend is measured over medians this many pixels apart, the farthest that fit (far apart,
// the half-float steps of a gentle gradient do not swamp it), and the fill strays from the
// side's colour by at most kMaxExtension of it.
constexpr int kExtensionGaps[] = {32, 16, kSideSamples};
constexpr float kMaxExtension = 0.5f;

float clamped(float w) {
  return std::clamp(w, 0.0f, 1.0f);
}

float luma(const float* p) {
  return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
}

// The median by luma of up to kSideSamples known pixels of `row` from x on, stepping `step`;
// false when x itself is not a known pixel.
bool sideColour(const float* colour, const float* weight, int width, int x, int step, Rgba& out) {
  const float* picked[kSideSamples];
  int n = 0;
  for (int k = 0; k < kSideSamples; ++k, x += step) {
    if (x < 0 || x >= width || clamped(weight[x]) < 1.0f) break;
    picked[n++] = colour + std::size_t(x) * 4;
  }
  if (n == 0) return false;
  // Insertion sort by luma (stable: ties keep the nearer pixel first).
  for (int i = 1; i < n; ++i) {
    for (int j = i; j > 0 && luma(picked[j]) < luma(picked[j - 1]); --j) {
      std::swap(picked[j], picked[j - 1]);
    }
  }
  std::copy(picked[n / 2], picked[n / 2] + 4, out.begin());
  return true;
}

bool alike(const Rgba& a, const Rgba& b) {
  for (int c = 0; c < 4; ++c) {
    if (!(std::fabs(a[c] - b[c]) <= kAlikeSides)) return false;
  }
  return true;
}

// Whether the `count` pixels of the line from x on, stepping `step`, are all known.
bool allKnown(const float* weight, int width, int x, int step, int count) {
  for (int k = 0; k < count; ++k) {
    const int px = x + step * k;
    if (px < 0 || px >= width || clamped(weight[px]) < 1.0f) return false;
  }
  return true;
}

// How the row runs on at a side: its change per pixel towards the run, from the side's colour
// `gap` pixels further out to `near` (the side's colour), 0 where the row has no such known
// pixels.
// Of medians, so a background that is flat but for grain or a stray line gives exactly 0.
Rgba sideTrend(const float* colour, const float* weight, int width, int x, int step,
               const Rgba& near, int gap = kSideSamples) {
  Rgba trend{0, 0, 0, 0}, far, farther;
  // Every pixel of the three medians known.
  if (!allKnown(weight, width, x, step, 2 * gap + kSideSamples)) return trend;
  sideColour(colour, weight, width, x + step * gap, step, far);
  sideColour(colour, weight, width, x + step * 2 * gap, step, farther);
  for (int c = 0; c < 4; ++c) {
    const float inner = near[c] - far[c], outer = far[c] - farther[c];
    // A smooth change goes on alike further out; an edge or a line beside the hole does not.
    const bool smooth = std::fabs(inner - outer) <= kTrendAgreement * std::fabs(inner);
    trend[c] = smooth ? inner / float(gap) : 0.0f;
  }
  return trend;
}

// The trend of a lone side over the widest of kExtensionGaps its known pixels hold.
Rgba loneSideTrend(const float* colour, const float* weight, int width, int x, int step,
                   const Rgba& near) {
  for (int gap : kExtensionGaps) {
    if (allKnown(weight, width, x, step, 2 * gap + kSideSamples))
      return sideTrend(colour, weight, width, x, step, near, gap);
  }
  return {0, 0, 0, 0};
}

// A lone side's colour carried `distance` pixels on along its trend, within kMaxExtension of it.
float extended(float side, float trend, float distance) {
  const float reach = kMaxExtension * std::fabs(side);
  return std::max(0.0f, side + std::clamp(trend * distance, -reach, reach));
}

bool flat(const Rgba& trend) {
  return trend[0] == 0.0f && trend[1] == 0.0f && trend[2] == 0.0f && trend[3] == 0.0f;
}

// The fill at share s of the way across a run `span` pixels long between alike sides: the
// cubic that leaves each side with its colour and the row's trend there (a vignette or a
// curved gradient bulges across the hole as it does around it); a straight ramp between
// sides that do not change.
float acrossRun(float left, float right, float leftTrend, float rightTrend, float s, float span) {
  const float s2 = s * s, s3 = s2 * s;
  const float h01 = -2 * s3 + 3 * s2;  // the right side's share of the colour
  // Trends point towards the run: the right side's slope rightward is -rightTrend.
  const float bulge = (s3 - 2 * s2 + s) * span * leftTrend - (s3 - s2) * span * rightTrend;
  const float most = kMaxBulge * std::max(std::fabs(left), std::fabs(right));
  return left + (right - left) * h01 + std::clamp(bulge, -most, most);
}

// Fills the run [a, b) of a line (a row or a column) from its sides into `out`, the RGBA line
// from pixel x0 on; false when it has none. `extendLoneSide`: a run with one side goes on
// along that side's trend (else it takes the side's colour).
bool fillRun(const float* colour, const float* weight, int width, int a, int b, float* out, int x0,
             bool extendLoneSide = false) {
  Rgba left, right;
  const bool hasLeft = sideColour(colour, weight, width, a - 1, -1, left);
  const bool hasRight = sideColour(colour, weight, width, b, +1, right);
  if (!hasLeft && !hasRight) return false;
  const bool blend = hasLeft && hasRight && alike(left, right);
  Rgba leftTrend{0, 0, 0, 0}, rightTrend{0, 0, 0, 0};
  if (blend) {
    leftTrend = sideTrend(colour, weight, width, a - 1, -1, left);
    rightTrend = sideTrend(colour, weight, width, b, +1, right);
  }
  Rgba loneTrend{0, 0, 0, 0};
  if (extendLoneSide && hasLeft != hasRight) {
    loneTrend = hasLeft ? loneSideTrend(colour, weight, width, a - 1, -1, left)
                        : loneSideTrend(colour, weight, width, b, +1, right);
  }
  const bool curved = !flat(leftTrend) || !flat(rightTrend);
  const float span = float(b - a + 1);
  const double middle = 0.5 * (double(a) + double(b));
  for (int x = a; x < b; ++x) {
    // The share of the right side at this pixel: a ramp across the run for alike sides, else a
    // one-pixel edge halfway.
    float s = hasLeft ? 0.0f : 1.0f;
    if (hasLeft && hasRight) {
      s = blend ? float((x - a + 1) / double(b - a + 1))
                : float(std::clamp(double(x) + 0.5 - middle + 0.5, 0.0, 1.0));
    }
    const float w = clamped(weight[x]);
    const float* c = colour + std::size_t(x) * 4;
    float* o = out + std::size_t(x - x0) * 4;
    for (int k = 0; k < 4; ++k) {
      // Exactly one side's colour at either end of the ramp (alike sides are often the same).
      float fill = s <= 0.0f ? left[k] : s >= 1.0f ? right[k] : left[k] + (right[k] - left[k]) * s;
      if (curved) fill = acrossRun(left[k], right[k], leftTrend[k], rightTrend[k], s, span);
      if (loneTrend[k] != 0.0f) {
        // From the middle of the side's median, kSideSamples / 2 pixels beyond its edge.
        fill = hasLeft ? extended(left[k], loneTrend[k], float(x - a + 1 + kSideSamples / 2))
                       : extended(right[k], loneTrend[k], float(b - x + kSideSamples / 2));
      }
      o[k] = c[k] * w + (1.0f - w) * fill;
    }
  }
  return true;
}

// Fills the pixels of the rows of `roi` without a known pixel (`unfilled`, one flag per row of
// roi) down their columns, from each column's own known pixels above and below, as a row's run
// is filled (a lone side goes on along its trend: a wall graded downwards under an object
// hung from the frame's top). Returns a flag per column of roi: 1 where the column has no
// known pixel to fill from. Each column is computed alone from the whole frame's column.
std::vector<char> fillUnfilledRowsByColumns(Image& dst, const Image& colour, const Image& weight,
                                            const PixelRect& roi, const std::vector<char>& unfilled,
                                            int threads) {
  const int height = colour.height;
  std::vector<char> bare(std::size_t(roi.width()), 0);
  forRows(roi.width(), threads, [&](int wx) {
    const int x = roi.x1 + wx;
    std::vector<float> c(std::size_t(height) * 4), o(std::size_t(height) * 4);
    std::vector<float> w(static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y) {
      std::copy(colour.at(x, y), colour.at(x, y) + 4, c.begin() + std::ptrdiff_t(y) * 4);
      w[std::size_t(y)] = weight.at(x, y)[0];
    }
    auto wanted = [&](int y) {
      return unfilled[std::size_t(y - roi.y1)] && clamped(w[std::size_t(y)]) < 1.0f;
    };
    for (int y = roi.y1; y < roi.y2;) {
      if (!wanted(y)) {
        ++y;
        continue;
      }
      int a = y, b = y;  // the column's run of pixels below weight 1 holding y
      while (a > 0 && clamped(w[std::size_t(a - 1)]) < 1.0f) --a;
      while (b < height && clamped(w[std::size_t(b)]) < 1.0f) ++b;
      if (!fillRun(c.data(), w.data(), height, a, b, o.data(), 0, true)) {
        bare[std::size_t(wx)] = 1;
        return;
      }
      for (; y < b && y < roi.y2; ++y) {
        if (wanted(y)) std::copy_n(o.begin() + std::ptrdiff_t(y) * 4, 4, dst.at(wx, y - roi.y1));
      }
    }
  });
  return bare;
}

}  // namespace

PixelRect unknownBox(const Image& weight, int threads) {
  return boxWhere(weight, threads, [](float w) { return clamped(w) < 1.0f; });
}

void rowFill(Image& dst, const Image& colour, const Image& weight, const PixelRect& roi,
             int threads) {
  assert(colour.channels == 4 && weight.channels == 1);
  assert(colour.rect() == weight.rect() && colour.x0 == 0 && colour.y0 == 0);
  assert(roi.intersect(colour.rect()) == roi);
  dst = Image(roi, 4);
  if (roi.empty()) return;
  const int width = colour.width;
  std::vector<char> unfilled(std::size_t(roi.height()), 0);  // rows without a known pixel
  std::atomic<bool> anyUnfilled{false};
  forRows(roi.height(), threads, [&](int wy) {
    const int y = roi.y1 + wy;
    const float* c = colour.row(y);
    const float* w = weight.row(y);
    float* o = dst.row(wy);
    std::copy(c + std::size_t(roi.x1) * 4, c + std::size_t(roi.x2) * 4, o);
    for (int x = roi.x1; x < roi.x2;) {
      if (clamped(w[x]) >= 1.0f) {
        ++x;
        continue;
      }
      const int a = x;
      while (x < width && clamped(w[x]) < 1.0f) ++x;
      if (!fillRun(c, w, width, a, x, o, roi.x1)) {
        unfilled[std::size_t(wy)] = 1;
        anyUnfilled = true;
      }
    }
  });
  if (!anyUnfilled) return;
  const std::vector<char> bare =
      fillUnfilledRowsByColumns(dst, colour, weight, roi, unfilled, threads);
  if (std::find(bare.begin(), bare.end(), 1) == bare.end()) return;
  if (colour.width == 1 && colour.height == 1) {
    dst = pushPullFill(colour, weight, threads);
    return;
  }
  const Image above = pushPullAbove(colour, weight, threads);
  forRows(roi.height(), threads, [&](int wy) {
    if (!unfilled[std::size_t(wy)]) return;
    const int y = roi.y1 + wy;
    for (int x = roi.x1; x < roi.x2; ++x) {
      if (bare[std::size_t(x - roi.x1)] && clamped(weight.at(x, y)[0]) < 1.0f)
        pushPullPixel(colour, weight, above, x, y, dst.at(x - roi.x1, wy));
    }
  });
}

}  // namespace crackfx::detail
