#include "crackfx/crack_draw.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "crackfx/rng.h"
#include "raster.h"

namespace crackfx {
namespace {

PixelRect segmentBox(Vec2 a, Vec2 b, double radius) {
  return {int(std::floor(std::min(a.x, b.x) - radius)),
          int(std::floor(std::min(a.y, b.y) - radius)),
          int(std::ceil(std::max(a.x, b.x) + radius)) + 1,
          int(std::ceil(std::max(a.y, b.y) + radius)) + 1};
}

// The zig of one edge: n pieces of about one wavelength; interior corners alternate sides with a
// keyed magnitude and a small keyed slide along the edge. Short edges get a gentler zig, so a
// corner never folds back.
CrackPath zigPath(const CrackGraph& g, int edge, const CrackStyle& style, int layer) {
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

}  // namespace

CrackStyle defaultCrackStyle() {
  return CrackStyle();
}

Status validate(const CrackStyle& s) {
  auto bad = [](double v) { return !std::isfinite(v) || v < 0; };
  if (bad(s.width0)) return Status::error("Width must be 0 or more pixels");
  if (bad(s.widthSpeed)) return Status::error("Widening must be 0 or more pixels per second");
  if (bad(s.widthMax)) return Status::error("Max Width must be 0 or more pixels");
  if (s.widthMax > 1000) return Status::error("Max Width must be at most 1000 pixels");
  if (bad(s.zigAmplitude)) return Status::error("Zigzag Amount must be 0 or more pixels");
  if (bad(s.zigWavelength) || s.zigWavelength < 1) {
    return Status::error("Zigzag Spacing must be at least 1 pixel");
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

std::vector<CrackPath> buildCrackPaths(const CrackGraph& graph, const CrackStyle& style,
                                       int layer) {
  std::vector<CrackPath> paths;
  paths.reserve(graph.edges.size());
  for (std::size_t e = 0; e < graph.edges.size(); ++e) {
    paths.push_back(zigPath(graph, int(e), style, layer));
  }
  return paths;
}

double crackWidth(const CrackStyle& style, double age, double speed) {
  if (age < 0) return 0.0;
  const double w = std::min(style.widthMax, style.width0 + style.widthSpeed * age);
  const double behindTip = age * speed;  // how far the front has moved on since
  const double taper = style.tipTaper > 0 ? std::min(1.0, behindTip / style.tipTaper) : 1.0;
  return w * taper;
}

CrackStrokes strokeCracks(const CrackGraph& graph, const std::vector<CrackPath>& paths,
                          const CrackTiming& timing, const CrackStyle& style, double t,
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
  return s;
}

void rasterizeStrokes(const CrackStrokes& s, const PixelRect& window, Image& coverage) {
  const double speed = s.timing->speed;
  for (const CrackStrokes::Segment& seg : s.segments) {
    const PixelRect r = seg.box.intersect(window);
    if (r.empty()) continue;
    const Vec2 d = seg.p1 - seg.p0;
    const double len2 = dot(d, d);
    for (int y = r.y1; y < r.y2; ++y) {
      float* row = coverage.row(y - window.y1);
      for (int x = r.x1; x < r.x2; ++x) {
        const Vec2 c{x + 0.5, y + 0.5};
        const double lambda = len2 > 0 ? std::clamp(dot(c - seg.p0, d) / len2, 0.0, 1.0) : 0.0;
        const double dist = distance(c, seg.p0 + d * lambda);
        if (dist > 0.5 * s.style.widthMax * s.scale + 0.5) continue;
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
}

void rasterizeCracks(const CrackGraph& graph, const std::vector<CrackPath>& paths,
                     const CrackTiming& timing, const CrackStyle& style, double t, double scale,
                     const PixelRect& window, Image& coverage) {
  coverage = Image(window.width(), window.height(), 1);
  rasterizeStrokes(strokeCracks(graph, paths, timing, style, t, scale), window, coverage);
}

}  // namespace crackfx
