#include "shapes.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>

namespace crackfx::art {
namespace {

constexpr double kFar = 1e9;  // "unbounded", in plate heights

double boxDistance(const Box& b, V2 p) {
  const double dx = std::max({b.x1 - p.x, 0.0, p.x - b.x2});
  const double dy = std::max({b.y1 - p.y, 0.0, p.y - b.y2});
  return std::sqrt(dx * dx + dy * dy);
}

bool inside(const Box& b, V2 p) {
  return p.x >= b.x1 && p.x <= b.x2 && p.y >= b.y1 && p.y <= b.y2;
}

Box unboundedBox() {
  return {-kFar, -kFar, kFar, kFar};
}

double segmentDistance(V2 p, V2 a, V2 b) {
  const V2 ab = b - a, ap = p - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(dot(ap, ab) / len2, 0.0, 1.0) : 0.0;
  return norm(ap - ab * t);
}

// Distance from a point of the first quadrant to the ellipse x^2/a^2 + y^2/b^2 = 1, by a few
// steps of the evolute construction: each step moves the guess (tx, ty) on the unit circle to
// where the ray from the local centre of curvature through p meets the ellipse's arc.
double ellipseBoundaryDistance(double px, double py, double a, double b) {
  double tx = 0.70710678118654752, ty = 0.70710678118654752;
  for (int i = 0; i < 4; ++i) {
    const double x = a * tx, y = b * ty;
    const double ex = (a * a - b * b) * tx * tx * tx / a;
    const double ey = (b * b - a * a) * ty * ty * ty / b;
    const double rx = x - ex, ry = y - ey, qx = px - ex, qy = py - ey;
    const double r = std::hypot(rx, ry), q = std::hypot(qx, qy);
    if (q <= 0) break;
    tx = std::clamp((qx * r / q + ex) / a, 0.0, 1.0);
    ty = std::clamp((qy * r / q + ey) / b, 0.0, 1.0);
    const double t = std::hypot(tx, ty);
    tx /= t;
    ty /= t;
  }
  return std::hypot(a * tx - px, b * ty - py);
}

}  // namespace

Box unite(const Box& a, const Box& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.x1, b.x1), std::min(a.y1, b.y1), std::max(a.x2, b.x2), std::max(a.y2, b.y2)};
}

Box intersect(const Box& a, const Box& b) {
  return {std::max(a.x1, b.x1), std::max(a.y1, b.y1), std::min(a.x2, b.x2), std::min(a.y2, b.y2)};
}

Box grow(const Box& b, double r) {
  if (b.empty()) return b;
  return {b.x1 - r, b.y1 - r, b.x2 + r, b.y2 + r};
}

double Shape::operator()(V2 p) const {
  if (bounds_.empty()) return kFar;
  if (!inside(grow(bounds_, kExactMargin), p)) return boxDistance(bounds_, p);
  return distance_(p);
}

Shape dots(V2 spacing, double radius) {
  return Shape(
      [=](V2 p) {
        const V2 nearest{spacing.x * std::round(p.x / spacing.x),
                         spacing.y * std::round(p.y / spacing.y)};
        return norm(p - nearest) - radius;
      },
      unboundedBox());
}

namespace {

// A hash of (seed, i, j, k) to [0, 1): the specks' places and sizes.
double unitHash(unsigned seed, std::int64_t i, std::int64_t j, unsigned k) {
  std::uint64_t h = seed * 0x9e3779b97f4a7c15ull ^ std::uint64_t(i) * 0xbf58476d1ce4e5b9ull ^
                    std::uint64_t(j) * 0x94d049bb133111ebull ^ k * 0xd6e8feb86659fd93ull;
  h ^= h >> 31;
  h *= 0x7fb5d329728ea185ull;
  h ^= h >> 27;
  h *= 0x81dadef4bc2dd44dull;
  h ^= h >> 33;
  return double(h >> 11) * 0x1.0p-53;
}

}  // namespace

Shape specks(double cell, double rMin, double rMax, double share, unsigned seed) {
  return Shape(
      [=](V2 p) {
        // A disc outside the 3 x 3 squares around p's lies at least a square's width from it,
        // so the nearest of those nine, bounded by cell - rMax, is the distance to the nearest.
        const std::int64_t ci = std::int64_t(std::floor(p.x / cell));
        const std::int64_t cj = std::int64_t(std::floor(p.y / cell));
        double d = cell - rMax;
        for (std::int64_t i = ci - 1; i <= ci + 1; ++i) {
          for (std::int64_t j = cj - 1; j <= cj + 1; ++j) {
            if (unitHash(seed, i, j, 0) >= share) continue;
            const double r = rMin + (rMax - rMin) * unitHash(seed, i, j, 3);
            const V2 c{(double(i) + 0.2 + 0.6 * unitHash(seed, i, j, 1)) * cell,
                       (double(j) + 0.2 + 0.6 * unitHash(seed, i, j, 2)) * cell};
            d = std::min(d, norm(p - c) - r);
          }
        }
        return d;
      },
      unboundedBox());
}

Shape stripes(double period, double width) {
  return Shape(
      [=](V2 p) {
        // Across the stripes, from the middle of the nearest one.
        const double across = (p.x + p.y) / std::sqrt(2.0);
        return std::abs(across - period * std::round(across / period)) - 0.5 * width;
      },
      unboundedBox());
}

Shape bricks(V2 size, double mortar) {
  const V2 half{0.5 * (size.x - mortar), 0.5 * (size.y - mortar)};
  auto boxDistance = [half](V2 q) {
    const double qx = std::abs(q.x) - half.x, qy = std::abs(q.y) - half.y;
    return std::hypot(std::max(qx, 0.0), std::max(qy, 0.0)) + std::min(std::max(qx, qy), 0.0);
  };
  return Shape(
      [=](V2 p) {
        // The bricks of this row and the rows beside it, the three nearest of each.
        const double row = std::floor(p.y / size.y);
        double d = kFar;
        for (double r = row - 1; r <= row + 1; ++r) {
          const double shift = std::fmod(std::abs(r), 2.0) * 0.5 * size.x;
          const double column = std::floor((p.x - shift) / size.x);
          for (double c = column - 1; c <= column + 1; ++c) {
            const V2 centre{shift + (c + 0.5) * size.x, (r + 0.5) * size.y};
            d = std::min(d, boxDistance(p - centre));
          }
        }
        return d;
      },
      unboundedBox());
}

Shape everywhere() {
  return Shape([](V2) { return -kFar; }, unboundedBox());
}

Shape circle(V2 centre, double radius) {
  return Shape([=](V2 p) { return norm(p - centre) - radius; },
               {centre.x - radius, centre.y - radius, centre.x + radius, centre.y + radius});
}

Shape ellipse(V2 centre, double rx, double ry) {
  if (rx == ry) return circle(centre, rx);
  return Shape(
      [=](V2 p) {
        const double x = std::abs(p.x - centre.x), y = std::abs(p.y - centre.y);
        const double e = (x / rx) * (x / rx) + (y / ry) * (y / ry);
        const double d = ellipseBoundaryDistance(x, y, rx, ry);
        return e < 1 ? -d : d;
      },
      {centre.x - rx, centre.y - ry, centre.x + rx, centre.y + ry});
}

Shape box(V2 centre, V2 half, double cornerRadius) {
  const double r = std::min({cornerRadius, half.x, half.y});
  return Shape(
      [=](V2 p) {
        const double qx = std::abs(p.x - centre.x) - half.x + r;
        const double qy = std::abs(p.y - centre.y) - half.y + r;
        const double outside = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0));
        return outside + std::min(std::max(qx, qy), 0.0) - r;
      },
      {centre.x - half.x, centre.y - half.y, centre.x + half.x, centre.y + half.y});
}

Shape capsule(V2 a, V2 b, double radius) {
  return Shape(
      [=](V2 p) { return segmentDistance(p, a, b) - radius; },
      grow(Box{std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)},
           radius));
}

Shape below(double y) {
  return Shape([=](V2 p) { return p.y - y; }, {-kFar, -kFar, kFar, y});
}

Shape above(double y) {
  return Shape([=](V2 p) { return y - p.y; }, {-kFar, y, kFar, kFar});
}

Shape polygon(std::vector<V2> points) {
  Box bounds;
  for (V2 q : points) bounds = unite(bounds, Box{q.x, q.y, q.x, q.y});
  return Shape(
      [pts = std::move(points)](V2 p) {
        double d = std::numeric_limits<double>::infinity();
        bool in = false;
        for (std::size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
          const V2 a = pts[j], b = pts[i];
          d = std::min(d, segmentDistance(p, a, b));
          if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) {
            in = !in;
          }
        }
        return in ? -d : d;
      },
      bounds);
}

Shape lathe(double axis, const std::vector<V2>& profile) {
  // Catmull-Rom through the profile's points (ends repeated), 16 segments between two.
  constexpr int kSteps = 16;
  std::vector<V2> side;
  const std::size_t n = profile.size();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const V2 p0 = profile[i > 0 ? i - 1 : 0], p1 = profile[i], p2 = profile[i + 1];
    const V2 p3 = profile[std::min(i + 2, n - 1)];
    for (int s = 0; s < kSteps; ++s) {
      const double t = double(s) / kSteps, t2 = t * t, t3 = t2 * t;
      side.push_back((p1 * 2 + (p2 - p0) * t + (p0 * 2 - p1 * 5 + p2 * 4 - p3) * t2 +
                      (p1 * 3 - p0 - p2 * 3 + p3) * t3) *
                     0.5);
    }
  }
  side.push_back(profile.back());
  std::vector<V2> outline;
  for (const V2& q : side) outline.push_back({axis + q.x, q.y});
  for (auto it = side.rbegin(); it != side.rend(); ++it) outline.push_back({axis - it->x, it->y});
  return polygon(std::move(outline));
}

Shape unite(const std::vector<Shape>& parts) {
  Box bounds;
  for (const Shape& s : parts) bounds = unite(bounds, s.bounds());
  return Shape(
      [parts](V2 p) {
        double d = kFar;
        for (const Shape& s : parts) d = std::min(d, s(p));
        return d;
      },
      bounds);
}

Shape intersect(const Shape& a, const Shape& b) {
  return Shape([=](V2 p) { return std::max(a(p), b(p)); }, intersect(a.bounds(), b.bounds()));
}

Shape subtract(const Shape& a, const Shape& b) {
  return Shape([=](V2 p) { return std::max(a(p), -b(p)); }, a.bounds());
}

Shape translate(const Shape& s, V2 by) {
  const Box b = s.bounds();
  return Shape([=](V2 p) { return s(p - by); },
               {b.x1 + by.x, b.y1 + by.y, b.x2 + by.x, b.y2 + by.y});
}

Shape rotate(const Shape& s, V2 centre, double degrees) {
  const double a = degrees * 3.14159265358979323846 / 180.0, c = std::cos(a), n = std::sin(a);
  auto turn = [=](V2 p, double sine) {
    const V2 d = p - centre;
    return V2{centre.x + c * d.x - sine * d.y, centre.y + sine * d.x + c * d.y};
  };
  const Box b = s.bounds();
  Box turned;  // empty: grown by each turned corner
  for (V2 corner : {V2{b.x1, b.y1}, V2{b.x2, b.y1}, V2{b.x1, b.y2}, V2{b.x2, b.y2}}) {
    const V2 q = turn(corner, n);
    turned = unite(turned, Box{q.x, q.y, q.x, q.y});
  }
  return Shape([=](V2 p) { return s(turn(p, -n)); }, turned);
}

Shape grow(const Shape& s, double r) {
  return Shape([=](V2 p) { return s(p) - r; }, grow(s.bounds(), std::max(r, 0.0)));
}

Shape band(const Shape& s, double offset, double width) {
  const double reach = std::max(offset + 0.5 * width, 0.0);
  return Shape([=](V2 p) { return std::abs(s(p) - offset) - 0.5 * width; },
               grow(s.bounds(), reach));
}

Shape shadeAway(const Shape& s, V2 towardsLight, double depth) {
  const double n = norm(towardsLight);
  return subtract(s, translate(s, towardsLight * (depth / n)));
}

}  // namespace crackfx::art
