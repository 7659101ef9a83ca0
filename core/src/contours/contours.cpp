#include "crackfx/contours.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

namespace crackfx {
namespace {

// The sample grid: matte values at pixel centres, padded by one sample of 0 on every side so that
// every outline closes. Sample (i, j), i in [-1, W], j in [-1, H].
class Samples {
 public:
  Samples(const Image& matte, double threshold) : m_(matte), t_(threshold) {}
  int width() const { return m_.width; }
  int height() const { return m_.height; }
  double value(int i, int j) const {
    if (i < 0 || j < 0 || i >= m_.width || j >= m_.height) return 0.0;
    return m_.at(i, j)[0];
  }
  bool inside(int i, int j) const { return value(i, j) > t_; }
  double threshold() const { return t_; }

 private:
  const Image& m_;
  double t_;
};

// Grid edges of the padded lattice get dense ids: horizontal edge (i, j) joins samples (i, j) and
// (i+1, j); vertical edge (i, j) joins (i, j) and (i, j+1).
struct EdgeIds {
  int nx, ny;  // samples per row / column including padding
  explicit EdgeIds(const Samples& s) : nx(s.width() + 2), ny(s.height() + 2) {}
  std::int64_t horizontal(int i, int j) const { return std::int64_t(j + 1) * nx + (i + 1); }
  std::int64_t vertical(int i, int j) const {
    return std::int64_t(nx) * ny + std::int64_t(j + 1) * nx + (i + 1);
  }
};

struct Segment {
  std::int64_t from, to;  // edge ids: the segment starts on edge `from`, ends on edge `to`
};

// Cell edges in counter-clockwise order: 0 bottom, 1 right, 2 top, 3 left.
std::int64_t cellEdgeId(const EdgeIds& ids, int i, int j, int e) {
  switch (e) {
    case 0:
      return ids.horizontal(i, j);
    case 1:
      return ids.vertical(i + 1, j);
    case 2:
      return ids.horizontal(i, j + 1);
    default:
      return ids.vertical(i, j);
  }
}

// Where the outline crosses a grid edge, by linear interpolation between its two samples (image
// pixels). The parameter is kept off the samples so that no two crossings coincide.
Vec2 crossing(const Samples& s, std::int64_t id, const EdgeIds& ids) {
  const bool vertical = id >= std::int64_t(ids.nx) * ids.ny;
  const std::int64_t local = vertical ? id - std::int64_t(ids.nx) * ids.ny : id;
  const int i = int(local % ids.nx) - 1, j = int(local / ids.nx) - 1;
  const double v0 = s.value(i, j), v1 = vertical ? s.value(i, j + 1) : s.value(i + 1, j);
  const double t = std::clamp((s.threshold() - v0) / (v1 - v0), 1e-3, 1.0 - 1e-3);
  return vertical ? Vec2{i + 0.5, j + 0.5 + t} : Vec2{i + 0.5 + t, j + 0.5};
}

// Segments of one cell with the inside on their left, so outer outlines run counter-clockwise and
// holes clockwise. A segment runs from an edge where the counter-clockwise walk of the corners
// leaves the inside to the edge where it comes back in.
void cellSegments(const Samples& s, const EdgeIds& ids, int i, int j, std::vector<Segment>& out) {
  const bool c[4] = {s.inside(i, j), s.inside(i + 1, j), s.inside(i + 1, j + 1),
                     s.inside(i, j + 1)};
  const int code = c[0] | (c[1] << 1) | (c[2] << 2) | (c[3] << 3);
  if (code == 0 || code == 15) return;
  auto add = [&](int from, int to) {
    out.push_back({cellEdgeId(ids, i, j, from), cellEdgeId(ids, i, j, to)});
  };
  if (code == 5 || code == 10) {  // saddle: the cell centre decides which corners connect
    const double centre =
        0.25 * (s.value(i, j) + s.value(i + 1, j) + s.value(i + 1, j + 1) + s.value(i, j + 1));
    const bool joined = centre > s.threshold();
    if (code == 5) {  // bottom-left and top-right inside
      if (joined) {
        add(0, 1);
        add(2, 3);
      } else {
        add(0, 3);
        add(2, 1);
      }
    } else {  // bottom-right and top-left inside
      if (joined) {
        add(1, 2);
        add(3, 0);
      } else {
        add(1, 0);
        add(3, 2);
      }
    }
    return;
  }
  int exitEdge = -1, entryEdge = -1;
  for (int e = 0; e < 4; ++e) {
    const bool a = c[e], b = c[(e + 1) % 4];
    if (a && !b) exitEdge = e;
    if (!a && b) entryEdge = e;
  }
  add(exitEdge, entryEdge);
}

// Links segments into closed rings (image pixels), in the order their first segment was found.
std::vector<Ring> traceRings(const Samples& s) {
  const EdgeIds ids(s);
  std::vector<Segment> segments;
  for (int j = -1; j < s.height(); ++j) {
    for (int i = -1; i < s.width(); ++i) cellSegments(s, ids, i, j, segments);
  }
  // Segment starting on each crossed grid edge: a sorted list (a dense table over every grid
  // edge would cost 66 MB at 4K for a few thousand crossings).
  std::vector<std::pair<std::int64_t, int>> byStart(segments.size());
  for (std::size_t k = 0; k < segments.size(); ++k) byStart[k] = {segments[k].from, int(k)};
  std::sort(byStart.begin(), byStart.end());
  auto startingAt = [&](std::int64_t edge) {
    const auto it = std::lower_bound(byStart.begin(), byStart.end(), std::make_pair(edge, -1));
    return it != byStart.end() && it->first == edge ? it->second : -1;
  };
  std::vector<bool> used(segments.size(), false);
  std::vector<Ring> rings;
  for (std::size_t first = 0; first < segments.size(); ++first) {
    if (used[first]) continue;
    Ring ring;
    int k = int(first);
    while (k >= 0 && !used[k]) {
      used[k] = true;
      ring.push_back(crossing(s, segments[k].from, ids));
      k = startingAt(segments[k].to);
    }
    if (ring.size() >= 3) rings.push_back(std::move(ring));
  }
  return rings;
}

double segmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return distance(p, a + ab * t);
}

// Douglas-Peucker on the open chain ring[first..last] (indices modulo n), marking kept vertices.
void simplifyChain(const Ring& ring, std::size_t first, std::size_t last, double tol,
                   std::vector<bool>& keep) {
  const std::size_t n = ring.size();
  std::vector<std::pair<std::size_t, std::size_t>> stack{{first, last}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    double worst = -1;
    std::size_t worstAt = a;
    for (std::size_t k = a + 1; k < b; ++k) {
      const double d = segmentDistance(ring[k % n], ring[a % n], ring[b % n]);
      if (d > worst) {
        worst = d;
        worstAt = k;
      }
    }
    if (worst > tol) {
      keep[worstAt % n] = true;
      stack.push_back({a, worstAt});
      stack.push_back({worstAt, b});
    }
  }
}

// Closed-ring Douglas-Peucker anchored at vertex 0 and the vertex farthest from it.
Ring simplifyRing(const Ring& ring, double tol) {
  const std::size_t n = ring.size();
  if (n <= 4 || tol <= 0) return ring;
  std::size_t far = 0;
  double farDistance = -1;
  for (std::size_t k = 1; k < n; ++k) {
    const double d = distance(ring[k], ring[0]);
    if (d > farDistance) {
      farDistance = d;
      far = k;
    }
  }
  std::vector<bool> keep(n, false);
  keep[0] = keep[far] = true;
  simplifyChain(ring, 0, far, tol, keep);
  simplifyChain(ring, far, n, tol, keep);
  Ring out;
  for (std::size_t k = 0; k < n; ++k) {
    if (keep[k]) out.push_back(ring[k]);
  }
  return out.size() >= 3 ? out : ring;
}

struct TracedRing {
  Ring ring;
  double area;  // signed, canonical pixels^2
};

// The outer ring that most tightly encloses `hole` (the smallest by area containing its first
// vertex); -1 if none.
int enclosingOuter(const std::vector<TracedRing>& outers, const Ring& hole) {
  int best = -1;
  for (std::size_t k = 0; k < outers.size(); ++k) {
    Polygon probe{outers[k].ring, {}};
    if (!contains(probe, hole.front())) continue;
    if (best < 0 || outers[k].area < outers[best].area) best = int(k);
  }
  return best;
}

bool islandBefore(const Polygon& a, const Polygon& b) {
  const Box2 ba = bounds(a), bb = bounds(b);
  if (ba.min.y != bb.min.y) return ba.min.y < bb.min.y;
  if (ba.min.x != bb.min.x) return ba.min.x < bb.min.x;
  return area(a) > area(b);
}

}  // namespace

ContourParams defaultContourParams() {
  return ContourParams();
}

Status validate(const ContourParams& p) {
  if (!(p.threshold > 0 && p.threshold < 1)) {
    return Status::error(
        "Matte Threshold must be between 0 and 1 (exclusive); 0.5 follows the "
        "antialiased edge");
  }
  if (!std::isfinite(p.simplifyTolerance) || p.simplifyTolerance < 0 || p.simplifyTolerance > 20) {
    return Status::error("Outline Simplify must be between 0 and 20 pixels");
  }
  if (!std::isfinite(p.minArea) || p.minArea < 0) {
    return Status::error("Minimum Island Area must be a number of square pixels, 0 or more");
  }
  return Status::success();
}

std::vector<Polygon> traceContours(const Image& matte, double scale, const ContourParams& params) {
  const Samples samples(matte, params.threshold);
  const double toCanonical = 1.0 / scale;
  std::vector<TracedRing> outers, holes;
  for (Ring& ring : traceRings(samples)) {
    for (Vec2& p : ring) p = p * toCanonical;
    Ring simple = simplifyRing(ring, params.simplifyTolerance);
    const double a = signedArea(simple);
    if (std::fabs(a) < params.minArea || a == 0) continue;
    (a > 0 ? outers : holes).push_back({std::move(simple), std::fabs(a)});
  }
  std::vector<Polygon> islands(outers.size());
  for (std::size_t k = 0; k < outers.size(); ++k) islands[k].outer = outers[k].ring;
  for (TracedRing& hole : holes) {
    const int owner = enclosingOuter(outers, hole.ring);
    if (owner >= 0) islands[owner].holes.push_back(std::move(hole.ring));
  }
  std::stable_sort(islands.begin(), islands.end(), islandBefore);
  return islands;
}

}  // namespace crackfx
