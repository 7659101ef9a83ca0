#include "crackfx/crack_draw.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/raster.h"
#include "crackfx/rng.h"

namespace crackfx {
namespace {

PixelRect segmentBox(Vec2 a, Vec2 b, double radius) {
  return {int(std::floor(std::min(a.x, b.x) - radius)),
          int(std::floor(std::min(a.y, b.y) - radius)),
          int(std::ceil(std::max(a.x, b.x) + radius)) + 1,
          int(std::ceil(std::max(a.y, b.y) + radius)) + 1};
}

void binSegments(CrackStrokes& s) {
  constexpr int kBin = 64;
  const auto floorDiv = [](int v) { return v >= 0 ? v / kBin : -((-v + kBin - 1) / kBin); };
  if (s.segments.empty()) return;
  PixelRect range{INT32_MAX, INT32_MAX, INT32_MIN, INT32_MIN};
  for (const auto& seg : s.segments) {
    range.x1 = std::min(range.x1, floorDiv(seg.box.x1));
    range.y1 = std::min(range.y1, floorDiv(seg.box.y1));
    range.x2 = std::max(range.x2, floorDiv(seg.box.x2 - 1) + 1);
    range.y2 = std::max(range.y2, floorDiv(seg.box.y2 - 1) + 1);
  }
  s.binRange = range;
  s.bins.assign(std::size_t(range.width()) * range.height(), {});
  for (std::size_t k = 0; k < s.segments.size(); ++k) {
    const PixelRect& b = s.segments[k].box;
    for (int by = floorDiv(b.y1); by <= floorDiv(b.y2 - 1); ++by) {
      for (int bx = floorDiv(b.x1); bx <= floorDiv(b.x2 - 1); ++bx) {
        s.bins[std::size_t(by - range.y1) * range.width() + (bx - range.x1)].push_back(int(k));
      }
    }
  }
}

// The zig of one edge: n pieces of about one wavelength; interior corners alternate sides with a
// keyed magnitude and a small keyed slide along the edge. Short edges get a gentler zig, so a
// corner never folds back.
CrackPath zigPath(const CrackGraph& g, int edge, const CrackDrawParams& style, int layer) {
  const CrackEdge& e = g.edges[edge];
  const Vec2 a = g.nodes[e.a].position, b = g.nodes[e.b].position;
  CrackPath path;
  path.edge = edge;
  path.points.push_back(a);
  path.along.push_back(0.0);
  const int n = std::max(1, int(std::lround(e.length / std::max(style.zigWavelength, 1e-6))));
  if (n > 1 && style.zigAmplitude > 0) {
    Rng rng(style.seed, kStreamZig, hashKey(std::uint64_t(layer), std::uint64_t(edge), 0));
    const Vec2 dir = (b - a) * (1.0 / e.length), normal{-dir.y, dir.x};
    const double piece = e.length / n;
    const double amplitude = std::min(style.zigAmplitude, 0.35 * piece);
    const double side = rng.next01() < 0.5 ? -1.0 : 1.0;
    for (int k = 1; k < n; ++k) {
      const double u = piece * (k + rng.range(-0.2, 0.2));
      const double offset = amplitude * rng.range(0.4, 1.0) * (k % 2 ? side : -side);
      path.points.push_back(a + dir * u + normal * offset);
      path.along.push_back(u);
    }
  }
  path.points.push_back(b);
  path.along.push_back(e.length);
  return path;
}

// The x range of row y (pixel centres) that can lie within `reach` of segment p0 p1: the row cut
// by the segment's strip and by its extended length; conservative, so no pixel is missed.
void rowSpan(Vec2 p0, Vec2 p1, double reach, double y, double& x0, double& x1) {
  const Vec2 d = p1 - p0;
  const double len = length(d);
  if (len == 0) return;
  const Vec2 t = d * (1.0 / len), n{-t.y, t.x};
  auto clip = [&](Vec2 axis, double lo, double hi) {  // lo <= axis . (c - p0) <= hi
    const double base = axis.y * (y - p0.y);
    if (std::fabs(axis.x) < 1e-12) {
      if (base < lo || base > hi) x1 = x0 - 1;  // the whole row is out
      return;
    }
    double a = p0.x + (lo - base) / axis.x, b = p0.x + (hi - base) / axis.x;
    if (a > b) std::swap(a, b);
    x0 = std::max(x0, a);
    x1 = std::min(x1, b);
  };
  clip(n, -reach, reach);
  clip(t, -reach, len + reach);
}

// Ink of one segment over `r` (already clipped to the window).
void rasterizeSegment(const CrackStrokes& s, const CrackStrokes::Segment& seg, const PixelRect& r,
                      const PixelRect& window, Image& coverage) {
  const double speed = s.timing->speed;
  const double reach = 0.5 * s.style.widthMax * s.scale + 0.5;
  const Vec2 d = seg.p1 - seg.p0;
  const double len2 = dot(d, d);
  for (int y = r.y1; y < r.y2; ++y) {
    double cx0 = r.x1 + 0.5, cx1 = r.x2 - 0.5;  // pixel centres that may be inked
    rowSpan(seg.p0, seg.p1, reach + 1e-6, y + 0.5, cx0, cx1);
    const int xa = std::max(r.x1, int(std::floor(cx0 - 0.5))),
              xb = std::min(r.x2, int(std::ceil(cx1 - 0.5)) + 1);
    float* row = coverage.row(y - window.y1);
    for (int x = xa; x < xb; ++x) {
      const Vec2 c{x + 0.5, y + 0.5};
      const double lambda = len2 > 0 ? std::clamp(dot(c - seg.p0, d) / len2, 0.0, 1.0) : 0.0;
      const double dist = distance(c, seg.p0 + d * lambda);
      if (dist > reach) continue;
      const double u = seg.u0 + (seg.u1 - seg.u0) * lambda;
      const double age = s.t - s.timing->arrival(*s.graph, seg.edge, u);
      if (age < 0) continue;
      const double w = crackWidth(s.style, age, speed) * s.scale;
      const float cov = float(detail::boxCoverage(dist, w));
      float& dst = row[x - window.x1];
      dst = std::max(dst, cov);
    }
  }
}

}  // namespace

CrackDrawParams defaultCrackDrawParams() {
  return CrackDrawParams();
}

Status validate(const CrackDrawParams& s) {
  auto bad = [](double v) { return !std::isfinite(v) || v < 0; };
  if (bad(s.width0)) return Status::error("Width must be 0 or more pixels");
  if (bad(s.widthSpeed)) return Status::error("Widening must be 0 or more pixels per second");
  if (bad(s.widthMax)) return Status::error("Max Width must be 0 or more pixels");
  if (s.widthMax > 1000) return Status::error("Max Width must be at most 1000 pixels");
  if (bad(s.zigAmplitude)) return Status::error("Zigzag Amount must be 0 or more pixels");
  // Lengths follow the plate's height, so a small plate has a short spacing; the floor only
  // bounds the corners per crack line.
  if (bad(s.zigWavelength) || s.zigWavelength < 0.01) {
    return Status::error("Zigzag Spacing must be at least 0.01 pixel of the plate: raise it");
  }
  if (bad(s.tipTaper)) return Status::error("Tip Taper must be 0 or more pixels");
  for (float c : s.ink) {
    if (!std::isfinite(c)) return Status::error("Ink Colour has a component that is not a number");
  }
  if (!std::isfinite(s.opacity) || s.opacity < 0 || s.opacity > 1) {
    return Status::error("Ink Opacity must be between 0 and 1");
  }
  return Status::success();
}

std::vector<CrackPath> buildCrackPaths(const CrackGraph& graph, const CrackDrawParams& style,
                                       int layer) {
  std::vector<CrackPath> paths;
  paths.reserve(graph.edges.size());
  for (std::size_t e = 0; e < graph.edges.size(); ++e) {
    paths.push_back(zigPath(graph, int(e), style, layer));
  }
  return paths;
}

double crackWidth(const CrackDrawParams& style, double age, double speed) {
  if (age < 0) return 0.0;
  const double w = std::min(style.widthMax, style.width0 + style.widthSpeed * age);
  const double behindTip = age * speed;  // how far the front has moved on since
  const double taper = style.tipTaper > 0 ? std::min(1.0, behindTip / style.tipTaper) : 1.0;
  return w * taper;
}

double inkSettledAt(const CrackTiming& timing, const CrackDrawParams& style) {
  if (!(timing.complete < kNever) || !(timing.speed > 0)) return kNever;
  // Past these ages crackWidth is widthMax x 1 (or width0 for good): the min()s pick their
  // constants, whatever the age.
  double age = 0;
  if (style.widthSpeed > 0 && style.widthMax > style.width0) {
    age = (style.widthMax - style.width0) / style.widthSpeed;
  }
  if (style.tipTaper > 0) age = std::max(age, style.tipTaper / timing.speed);
  return timing.complete + age * 1.001 + 1e-6;
}

CrackStrokes strokeCracks(const CrackGraph& graph, const std::vector<CrackPath>& paths,
                          const CrackTiming& timing, const CrackDrawParams& style, double t,
                          double scale) {
  CrackStrokes s;
  s.graph = &graph;
  s.timing = &timing;
  s.style = style;
  s.t = t;
  s.scale = scale;
  const double radius = 0.5 * style.widthMax * scale + 1.0;
  for (const CrackPath& path : paths) {
    double fromA = 0, fromB = 0;
    timing.reach(graph, path.edge, t, fromA, fromB);
    if (fromA <= 0 && fromB <= 0) continue;
    const double len = graph.edges[path.edge].length;
    for (std::size_t k = 0; k + 1 < path.points.size(); ++k) {
      const double u0 = path.along[k], u1 = path.along[k + 1];
      if (u0 > fromA && u1 < len - fromB) continue;  // wholly beyond both tips
      CrackStrokes::Segment seg;
      seg.p0 = path.points[k] * scale;
      seg.p1 = path.points[k + 1] * scale;
      seg.u0 = u0;
      seg.u1 = u1;
      seg.edge = path.edge;
      seg.box = segmentBox(seg.p0, seg.p1, radius);
      s.segments.push_back(seg);
    }
  }
  binSegments(s);
  return s;
}

bool rasterizeStrokes(const CrackStrokes& s, const PixelRect& window, Image& coverage) {
  constexpr int kBin = 64;
  const auto floorDiv = [](int v) { return v >= 0 ? v / kBin : -((-v + kBin - 1) / kBin); };
  const PixelRect touched{floorDiv(window.x1), floorDiv(window.y1), floorDiv(window.x2 - 1) + 1,
                          floorDiv(window.y2 - 1) + 1};
  const PixelRect bins = touched.intersect(s.binRange);
  bool any = false;
  for (int by = bins.y1; by < bins.y2; ++by) {
    for (int bx = bins.x1; bx < bins.x2; ++bx) {
      // Each bin draws only its own pixels: a segment in several bins is drawn once per pixel.
      const PixelRect binRect{bx * kBin, by * kBin, (bx + 1) * kBin, (by + 1) * kBin};
      const PixelRect area = binRect.intersect(window);
      const auto& ids =
          s.bins[std::size_t(by - s.binRange.y1) * s.binRange.width() + (bx - s.binRange.x1)];
      for (int id : ids) {
        const PixelRect r = s.segments[id].box.intersect(area);
        if (r.empty()) continue;
        any = true;
        rasterizeSegment(s, s.segments[id], r, window, coverage);
      }
    }
  }
  return any;
}

void rasterizeCracks(const CrackGraph& graph, const std::vector<CrackPath>& paths,
                     const CrackTiming& timing, const CrackDrawParams& style, double t,
                     double scale, const PixelRect& window, Image& coverage) {
  coverage = Image(window.width(), window.height(), 1);
  rasterizeStrokes(strokeCracks(graph, paths, timing, style, t, scale), window, coverage);
}

}  // namespace crackfx
