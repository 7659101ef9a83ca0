#include "crackfx/geometry.h"

#include <algorithm>
#include <limits>

namespace crackfx {

double signedArea(const Ring& ring) {
  double a = 0;
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) a += cross(ring[j], ring[i]);
  return 0.5 * a;
}

double area(const Polygon& polygon) {
  double a = std::abs(signedArea(polygon.outer));
  for (const Ring& hole : polygon.holes) a -= std::abs(signedArea(hole));
  return a;
}

static void accumulateCentroid(const Ring& ring, double sign, double& a, Vec2& c) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const double w = cross(ring[j], ring[i]) * sign;
    a += w;
    c = c + (ring[j] + ring[i]) * w;
  }
}

Vec2 centroid(const Polygon& polygon) {
  double a = 0;
  Vec2 c;
  const double outerSign = signedArea(polygon.outer) >= 0 ? 1.0 : -1.0;
  accumulateCentroid(polygon.outer, outerSign, a, c);
  for (const Ring& hole : polygon.holes) {
    accumulateCentroid(hole, signedArea(hole) >= 0 ? -1.0 : 1.0, a, c);
  }
  if (a == 0) return polygon.outer.empty() ? Vec2{} : polygon.outer.front();
  return c * (1.0 / (3.0 * a));
}

static bool ringContains(const Ring& ring, Vec2 p) {
  bool inside = false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = ring[i], b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) {
      inside = !inside;
    }
  }
  return inside;
}

bool contains(const Polygon& polygon, Vec2 p) {
  if (!ringContains(polygon.outer, p)) return false;
  for (const Ring& hole : polygon.holes) {
    if (ringContains(hole, p)) return false;
  }
  return true;
}

static double segmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return distance(p, a + ab * t);
}

static double ringDistance(const Ring& ring, Vec2 p) {
  double d = std::numeric_limits<double>::infinity();
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
    d = std::min(d, segmentDistance(p, ring[j], ring[i]));
  return d;
}

double distanceToBoundary(const Polygon& polygon, Vec2 p) {
  double d = ringDistance(polygon.outer, p);
  for (const Ring& hole : polygon.holes) d = std::min(d, ringDistance(hole, p));
  return d;
}

Box2 bounds(const Polygon& polygon) {
  Box2 box;
  for (Vec2 p : polygon.outer) box.extend(p);
  return box;
}

}  // namespace crackfx
