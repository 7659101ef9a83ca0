#include "camera/horizon_find.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "crackfx/parallel.h"

namespace crackfx::detail {
namespace {

// Sizes in frame heights, so that every resolution looks at the same share of the art.
constexpr int kMaxColumns = 512;          // columns sampled, at fixed fractions of the width
constexpr double kMaskGrowth = 0.01;      // the object's edge and ink kept clear of
constexpr double kBand = 0.02;            // rows of each band checked beside the edge
constexpr double kMaxTransition = 0.006;  // the edge's own rows: antialiasing, a thin ink line
constexpr double kSkyTop = 0.1;           // the sky's band reaches this close to the frame's top
// Shares and sRGB levels (0..1).
constexpr double kMinVisible = 0.02;  // of the sampled columns, for a row to count
constexpr double kFlatShare = 0.95;   // of a band row's visible samples near its median
constexpr double kFlat = 0.03;        // a band row's samples around its median
constexpr double kSmooth = 0.02;      // most a band changes from one row to the next
constexpr double kStep = 0.05;        // least step of an edge, in its largest channel
constexpr double kSkyHueMin = 180.0, kSkyHueMax = 250.0;  // degrees
constexpr double kSkySaturation = 0.15;

using Rgb = std::array<double, 3>;

double toSrgb(double v) {
  v = std::clamp(v, 0.0, 1.0);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}
double toLinear(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
}
double largestDifference(const Rgb& a, const Rgb& b) {
  return std::max({std::fabs(a[0] - b[0]), std::fabs(a[1] - b[1]), std::fabs(a[2] - b[2])});
}

// Sky blue, from its sRGB levels.
bool skyBlue(const Rgb& c) {
  const double hi = std::max({c[0], c[1], c[2]}), lo = std::min({c[0], c[1], c[2]});
  if (!(hi > 0) || (hi - lo) < kSkySaturation * hi) return false;
  const double span = hi - lo;
  double hue = 0;
  if (hi == c[2]) {
    hue = 60.0 * (4.0 + (c[0] - c[1]) / span);
  } else if (hi == c[1]) {
    hue = 60.0 * (2.0 + (c[2] - c[0]) / span);
  } else {
    hue = 60.0 * std::fmod((c[1] - c[2]) / span + 6.0, 6.0);
  }
  return hue >= kSkyHueMin && hue <= kSkyHueMax;
}

// One row of the background, over the sampled columns it shows.
struct Row {
  int visible = 0;
  bool left = false, right = false;  // shows a column in the frame's left (right) third
  bool flat = false;                 // its samples are one colour
  Rgb linear{}, srgb{};              // its median colour
  bool usable() const { return visible > 0; }
};

struct Grid {
  int width = 0, height = 0;  // image pixels
  std::vector<int> columns;   // the sampled columns
  int grow = 1;               // pixels: kMaskGrowth
};

// hidden[y * n + i]: column i of row y is within `grow` pixels of a masked pixel, or the plate
// is mostly transparent there.
std::vector<unsigned char> hiddenSamples(const HorizonSearch& s, const Grid& g) {
  const int n = int(g.columns.size());
  std::vector<unsigned char> across(std::size_t(g.height) * n, 0);
  parallelFor(g.height, s.threads, [&](int y) {
    std::vector<int> count(std::size_t(g.width) + 1, 0);  // masked pixels left of x
    for (int x = 0; x < g.width; ++x) {
      bool masked = !(s.plate->at(x, y)[3] >= 0.5f);
      for (const Image* m : s.masks)
        masked = masked || (m->covers(x, y) && m->atFrame(x, y)[0] > 0);
      count[std::size_t(x) + 1] = count[std::size_t(x)] + (masked ? 1 : 0);
    }
    for (int i = 0; i < n; ++i) {
      const int a = std::max(0, g.columns[i] - g.grow),
                b = std::min(g.width, g.columns[i] + g.grow + 1);
      across[std::size_t(y) * n + i] = count[std::size_t(b)] > count[std::size_t(a)];
    }
  });
  std::vector<unsigned char> hidden(across.size(), 0);
  parallelFor(n, s.threads, [&](int i) {
    std::vector<int> count(std::size_t(g.height) + 1, 0);
    for (int y = 0; y < g.height; ++y) {
      count[std::size_t(y) + 1] = count[std::size_t(y)] + across[std::size_t(y) * n + i];
    }
    for (int y = 0; y < g.height; ++y) {
      const int a = std::max(0, y - g.grow), b = std::min(g.height, y + g.grow + 1);
      hidden[std::size_t(y) * n + i] = count[std::size_t(b)] > count[std::size_t(a)];
    }
  });
  return hidden;
}

Row rowOf(const HorizonSearch& s, const Grid& g, const std::vector<unsigned char>& hidden, int y) {
  const int n = int(g.columns.size());
  std::array<std::vector<double>, 3> samples;
  Row r;
  for (int i = 0; i < n; ++i) {
    if (hidden[std::size_t(y) * n + i]) continue;
    const float* px = s.plate->at(g.columns[i], y);
    for (int k = 0; k < 3; ++k) samples[k].push_back(double(px[k]) / double(px[3]));
    r.left = r.left || 3 * g.columns[i] < g.width;
    r.right = r.right || 3 * g.columns[i] >= 2 * g.width;
  }
  r.visible = int(samples[0].size());
  if (r.visible < std::max(4.0, kMinVisible * n)) return Row{};
  Rgb lo{}, hi{};
  for (int k = 0; k < 3; ++k) {
    std::vector<double> v = samples[k];
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    r.linear[k] = v[v.size() / 2];
    r.srgb[k] = toSrgb(r.linear[k]);
    lo[k] = r.srgb[k] - kFlat > 0 ? toLinear(r.srgb[k] - kFlat) : -1e30;
    hi[k] = r.srgb[k] + kFlat < 1 ? toLinear(r.srgb[k] + kFlat) : 1e30;
  }
  int near = 0;
  for (int j = 0; j < r.visible; ++j) {
    bool in = true;
    for (int k = 0; k < 3; ++k) in = in && samples[k][j] >= lo[k] && samples[k][j] <= hi[k];
    near += in ? 1 : 0;
  }
  r.flat = near >= kFlatShare * r.visible;
  return r;
}

double luma(const Rgb& c) {
  return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
}

// The band under the edge continues the sky: a blue as light as the one above, as a sky
// painted lighter towards its horizon is (a sea or a lake is darker).
bool skyBelow(const Row& below, const Row& above) {
  return skyBlue(below.srgb) && luma(below.linear) >= luma(above.linear);
}

bool steps(const Row& below, const Row& above) {
  return below.usable() && above.usable() && largestDifference(below.srgb, above.srgb) > kSmooth;
}

// An edge: rows `first`..`last` (image rows) step from one band to the next; `first - 1` is the
// lower band's top row, `last` the upper band's bottom row.
struct Edge {
  int first = 0, last = 0;
};

// Rows [from, to] are one band: shown, one colour across, no step between them, and seen in
// both outer thirds of the frame next to the edge (`edgeRow`).
bool band(const std::vector<Row>& rows, int from, int to, int edgeRow) {
  if (from < 0 || to >= int(rows.size())) return false;
  for (int y = from; y <= to; ++y) {
    if (!rows[y].usable() || !rows[y].flat) return false;
    if (y > from && steps(rows[y - 1], rows[y])) return false;
  }
  return rows[edgeRow].left && rows[edgeRow].right;
}

// The edge's height in image rows: the lower band's top row plus the lower colour's share of
// each row from it to the upper band's bottom row (exact for an antialiased step).
double edgeHeight(const std::vector<Row>& rows, const Edge& e) {
  const Rgb& a = rows[e.first - 2].linear;
  const Rgb& b = rows[e.last + 1].linear;
  double ab2 = 0;
  for (int k = 0; k < 3; ++k) ab2 += (b[k] - a[k]) * (b[k] - a[k]);
  double lower = 0;
  for (int y = e.first - 1; y <= e.last; ++y) {
    double t = 0;
    for (int k = 0; k < 3; ++k) t += (rows[y].linear[k] - a[k]) * (b[k] - a[k]);
    lower += 1.0 - std::clamp(t / ab2, 0.0, 1.0);
  }
  return (e.first - 1) + lower;
}

// From the edge's upper band to the frame's top: sky, steps only between blue bands.
bool skyAbove(const std::vector<Row>& rows, const Edge& e) {
  const int h = int(rows.size());
  int previous = e.last, top = -1;
  for (int y = e.last + 1; y < h; ++y) {
    if (!rows[y].usable()) continue;
    const Row& p = rows[previous];
    const bool step = largestDifference(p.srgb, rows[y].srgb) > kSmooth;
    if (step && !(skyBlue(p.srgb) && skyBlue(rows[y].srgb))) return false;
    previous = top = y;
  }
  return top >= (1.0 - kSkyTop) * h && skyBlue(rows[top].srgb);
}

std::vector<Edge> edgesOf(const std::vector<Row>& rows) {
  std::vector<Edge> out;
  const int h = int(rows.size());
  for (int y = 1; y < h; ++y) {
    if (!steps(rows[y - 1], rows[y])) continue;
    Edge e{y, y};
    while (e.last + 1 < h && steps(rows[e.last], rows[e.last + 1])) ++e.last;
    out.push_back(e);
    y = e.last;
  }
  return out;
}

}  // namespace

std::vector<double> paintedHorizonCandidates(const HorizonSearch& s) {
  std::vector<double> out;
  if (s.plate == nullptr || s.plate->channels != 4 || s.plate->empty() || !(s.scale > 0)) {
    return out;
  }
  Grid g;
  g.width = s.plate->width;
  g.height = s.plate->height;
  const int n = std::min(g.width, kMaxColumns);
  for (int i = 0; i < n; ++i) g.columns.push_back(int((i + 0.5) * g.width / n));
  g.grow = std::max(1, int(std::lround(kMaskGrowth * g.height)));
  const std::vector<unsigned char> hidden = hiddenSamples(s, g);
  std::vector<Row> rows(std::size_t(g.height));
  parallelFor(g.height, s.threads, [&](int y) { rows[std::size_t(y)] = rowOf(s, g, hidden, y); });

  const int bandRows = std::max(3, int(std::lround(kBand * g.height)));
  const int maxTransition = std::max(2, int(std::lround(kMaxTransition * g.height)));
  const double frameHeight = s.frameHeight > 0 ? s.frameHeight : g.height / s.scale;  // canonical
  const double frameRows = frameHeight * s.scale;  // image pixels: g.height at a whole size
  for (const Edge& e : edgesOf(rows)) {
    if (e.last - e.first > maxTransition) continue;
    if (!band(rows, e.first - bandRows, e.first - 1, e.first - 1)) continue;
    if (!band(rows, e.last, e.last + bandRows - 1, e.last)) continue;
    if (largestDifference(rows[e.first - 1].srgb, rows[e.last].srgb) < kStep) continue;
    if (skyBelow(rows[e.first - 1], rows[e.last])) continue;
    const double share = edgeHeight(rows, e) / frameRows;
    if (!skyAbove(rows, e)) continue;
    out.push_back(std::round(share / kHorizonStep) * kHorizonStep * frameHeight);
  }
  return out;
}

std::optional<double> horizonAbove(const std::vector<double>& candidates, double floorRow) {
  for (double row : candidates) {
    if (row > floorRow) return row;
  }
  return std::nullopt;
}

std::optional<double> findPaintedHorizon(const HorizonSearch& s) {
  return horizonAbove(paintedHorizonCandidates(s), s.floorRow);
}

}  // namespace crackfx::detail
