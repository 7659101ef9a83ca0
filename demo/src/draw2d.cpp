#include "draw2d.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace crackfx::demo {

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

Box everywhere() {
  return {-1e6, -1e6, 1e6, 1e6};
}

// ---------------------------------------------------------------------------------------------
// Primitives

Shape circle(V2 centre, double radius) {
  return {[=](V2 p, double) { return length(p - centre) - radius; },
          {centre.x - radius, centre.y - radius, centre.x + radius, centre.y + radius}};
}

namespace {

// Nearest point of the ellipse (rx, ry) to q in the first quadrant (q.x, q.y >= 0). Iterates on
// the ellipse's evolute (the centres of curvature), which converges from any start; three
// rounds put the edge within a tenth of a pixel at 1080p, even for a 15:1 ellipse.
V2 nearestOnEllipse(V2 q, double rx, double ry) {
  double tx = std::sqrt(0.5), ty = std::sqrt(0.5);
  const double c = rx * rx - ry * ry;
  for (int i = 0; i < 3; ++i) {
    const V2 e{c * tx * tx * tx / rx, -c * ty * ty * ty / ry};  // centre of curvature
    const V2 r = V2{rx * tx, ry * ty} - e;
    const V2 s = q - e;
    const double scale = length(s) > 0 ? length(r) / length(s) : 0;
    tx = std::clamp((s.x * scale + e.x) / rx, 0.0, 1.0);
    ty = std::clamp((s.y * scale + e.y) / ry, 0.0, 1.0);
    const double t = std::sqrt(tx * tx + ty * ty);
    tx /= t;
    ty /= t;
  }
  return {rx * tx, ry * ty};
}

}  // namespace

Shape ellipse(V2 centre, double rx, double ry) {
  return {[=](V2 p, double tolerance) {
            const V2 q{std::abs(p.x - centre.x), std::abs(p.y - centre.y)};
            const double k = (q.x * q.x) / (rx * rx) + (q.y * q.y) / (ry * ry);
            // Cheap bounds first. p lies on the ellipse scaled by s = sqrt(k), and scaled
            // ellipses are at least |s - 1| * min(rx, ry) apart; outside, the box is nearer.
            double bound = std::abs(std::sqrt(k) - 1) * std::min(rx, ry);
            if (k > 1) {
              const double dx = std::max(q.x - rx, 0.0), dy = std::max(q.y - ry, 0.0);
              bound = std::max(bound, std::sqrt(dx * dx + dy * dy));
            }
            if (bound > tolerance) return k < 1 ? -bound : bound;
            const double d = length(q - nearestOnEllipse(q, rx, ry));
            return k < 1 ? -d : d;
          },
          {centre.x - rx, centre.y - ry, centre.x + rx, centre.y + ry}};
}

Shape box(V2 centre, V2 halfSize, double cornerRadius) {
  const double r = std::min({cornerRadius, halfSize.x, halfSize.y});
  return {
      [=](V2 p, double) {
        const double qx = std::abs(p.x - centre.x) - halfSize.x + r;
        const double qy = std::abs(p.y - centre.y) - halfSize.y + r;
        const double ox = std::max(qx, 0.0), oy = std::max(qy, 0.0);
        const double outside = std::sqrt(ox * ox + oy * oy);
        return outside + std::min(std::max(qx, qy), 0.0) - r;
      },
      {centre.x - halfSize.x, centre.y - halfSize.y, centre.x + halfSize.x, centre.y + halfSize.y}};
}

namespace {

double segmentDistance(V2 p, V2 a, V2 b) {
  const V2 ab = b - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return length(p - (a + ab * t));
}

// Squared distance from p to a box (0 inside): no part of a shape is nearer than its bounds.
double boxDistance2(V2 p, const Box& b) {
  const double dx = std::max({b.x1 - p.x, 0.0, p.x - b.x2});
  const double dy = std::max({b.y1 - p.y, 0.0, p.y - b.y2});
  return dx * dx + dy * dy;
}

Box boxOf(const std::vector<V2>& points, double r) {
  Box b;
  for (const V2& p : points) b = unite(b, Box{p.x, p.y, p.x, p.y});
  return grow(b, r);
}

}  // namespace

Shape capsule(V2 a, V2 b, double radius) {
  return {[=](V2 p, double) { return segmentDistance(p, a, b) - radius; }, boxOf({a, b}, radius)};
}

Shape taperedCapsule(V2 a, double ra, V2 b, double rb) {
  // In a frame where a is the origin and b lies on +y at distance h, the outline is the two
  // circles joined by their outer tangents, whose direction follows from (ra - rb) / h.
  const double h = length(b - a);
  const V2 axis = h > 0 ? (b - a) * (1.0 / h) : V2{0, 1};
  const double s = h > 0 ? std::clamp((ra - rb) / h, -1.0, 1.0) : 0.0;
  const double c = std::sqrt(1 - s * s);
  return {[=](V2 p, double) {
            const V2 d = p - a;
            const V2 q{std::abs(d.x * axis.y - d.y * axis.x), dot(d, axis)};
            const double k = dot(q, V2{-s, c});
            if (k < 0) return length(q) - ra;
            if (k > c * h) return length(q - V2{0, h}) - rb;
            return dot(q, V2{c, s}) - ra;
          },
          unite(grow(boxOf({a}, 0), ra), grow(boxOf({b}, 0), rb))};
}

Shape polygon(std::vector<V2> points) {
  const Box bounds = boxOf(points, 0);
  return {
      [pts = std::move(points), bounds](V2 p, double tolerance) {
        const double outside = std::sqrt(boxDistance2(p, bounds));
        if (outside > tolerance) return outside;  // no nearer than its bounds
        double best = std::numeric_limits<double>::infinity();
        bool inside = false;
        for (std::size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
          const V2 a = pts[j], b = pts[i];
          best = std::min(best, segmentDistance(p, a, b));
          if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) {
            inside = !inside;
          }
        }
        return inside ? -best : best;
      },
      bounds};
}

Shape below(double y) {
  Box b = everywhere();
  b.y2 = y;
  return {[=](V2 p, double) { return p.y - y; }, b};
}

Shape above(double y) {
  Box b = everywhere();
  b.y1 = y;
  return {[=](V2 p, double) { return y - p.y; }, b};
}

Shape halfPlane(V2 point, V2 insideNormal) {
  return {[=](V2 p, double) { return -dot(p - point, insideNormal); }, everywhere()};
}

// ---------------------------------------------------------------------------------------------
// Combinators

Shape unite(const Shape& a, const Shape& b) {
  return unite(std::vector<Shape>{a, b});
}

// A part no nearer than its bounds (boundedByBox) is not evaluated when its bounds are farther
// than the nearest part so far, nor, standing in with its bounds' distance, when they are
// farther than the tolerance: this keeps unions of many small parts cheap.
Shape unite(const std::vector<Shape>& parts) {
  Box bounds;
  bool boxed = true;
  for (const Shape& s : parts) {
    bounds = unite(bounds, s.bounds);
    boxed = boxed && s.boundedByBox;
  }
  return {[parts](V2 p, double tolerance) {
            double d = std::numeric_limits<double>::infinity();
            for (const Shape& s : parts) {
              if (s.boundedByBox) {
                const double outside2 = boxDistance2(p, s.bounds);
                if (outside2 > 0 && d > 0 && outside2 >= d * d) continue;
                if (outside2 > tolerance * tolerance) {
                  d = std::min(d, std::sqrt(outside2));
                  continue;
                }
              }
              d = std::min(d, s.distance(p, tolerance));
            }
            return d;
          },
          bounds, boxed};
}

Shape intersect(const Shape& a, const Shape& b) {
  return {
      [da = a.distance, db = b.distance](V2 p, double t) { return std::max(da(p, t), db(p, t)); },
      intersect(a.bounds, b.bounds), false};
}

Shape subtract(const Shape& a, const Shape& b) {
  return {
      [da = a.distance, db = b.distance](V2 p, double t) { return std::max(da(p, t), -db(p, t)); },
      a.bounds, false};
}

Shape grow(const Shape& a, double r) {
  // An offset edge moves the band where precision matters: ask `a` for that much more.
  return {[da = a.distance, r](V2 p, double t) { return da(p, t + std::abs(r)) - r; },
          grow(a.bounds, std::max(r, 0.0)), a.boundedByBox};
}

Shape translate(const Shape& a, V2 offset) {
  Box b = a.bounds;
  if (!b.empty()) b = {b.x1 + offset.x, b.y1 + offset.y, b.x2 + offset.x, b.y2 + offset.y};
  return {[da = a.distance, offset](V2 p, double t) { return da(p - offset, t); }, b,
          a.boundedByBox};
}

Shape outline(const Shape& a, double width) {
  return {[da = a.distance, h = 0.5 * width](V2 p, double t) { return std::abs(da(p, t + h)) - h; },
          grow(a.bounds, 0.5 * width), a.boundedByBox};
}

Shape shadeAway(const Shape& a, V2 toLight, double depth) {
  return subtract(a, translate(a, toLight * depth));
}

// ---------------------------------------------------------------------------------------------
// Colour and frames

namespace {

float decodeSrgb(unsigned v) {
  const double c = v / 255.0;
  return float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

}  // namespace

Rgb srgb(std::uint32_t hex) {
  return {decodeSrgb((hex >> 16) & 0xff), decodeSrgb((hex >> 8) & 0xff), decodeSrgb(hex & 0xff)};
}

Frame Frame::of(int width, int height) {
  Frame f;
  f.width = width;
  f.height = height;
  f.unit = std::min(double(height), width * 9.0 / 16.0);
  f.originX = 0.5 * width;
  f.originY = 0.5 * (height - f.unit);
  return f;
}

// ---------------------------------------------------------------------------------------------
// Rasterising

namespace {

// A block whose centre is farther from the edge than its corners are (plus slack for rounding)
// is wholly inside or outside; other blocks split in four, down to single pixels.
constexpr int kTopBlock = 16;

double reachOf(int size) {
  return 0.5 * size * 1.41421356 + 0.25;
}

float coverageAt(double distancePx, double softness) {
  return float(std::clamp(0.5 - distancePx / softness, 0.0, 1.0));
}

// Templated on the visitor so that painting a pixel is inlined, not a call per pixel.
template <class Visit>
struct Raster {
  const Frame& frame;
  const Shape& shape;
  double softness;
  int x2, y2;  // clip, exclusive
  const Visit& visit;

  // Distance in pixels, exact within `tolerancePx` of the edge; a little extra tolerance keeps a
  // bound of exactly the tolerance from rounding into a sliver of coverage.
  double distancePx(double px, double py, double tolerancePx) const {
    return shape(frame.toScene(px, py), tolerancePx * 1.001 / frame.unit) * frame.unit;
  }
  void fillAll(int bx, int by, int size) const {
    for (int y = by; y < std::min(by + size, y2); ++y) {
      for (int x = bx; x < std::min(bx + size, x2); ++x) visit(x, y, 1.0f);
    }
  }
  // Returns true when the block was settled without looking at its pixels.
  bool settle(int bx, int by, int size) const {
    const double reach = reachOf(size), edge = 0.5 * softness;
    const double d = distancePx(bx + 0.5 * size, by + 0.5 * size, reach + edge);
    if (d - reach >= edge) return true;
    if (d + reach > -edge) return false;
    fillAll(bx, by, size);
    return true;
  }
  void pixels(int bx, int by, int size) const {
    for (int y = by; y < std::min(by + size, y2); ++y) {
      for (int x = bx; x < std::min(bx + size, x2); ++x) {
        const float c = coverageAt(distancePx(x + 0.5, y + 0.5, 0.5 * softness), softness);
        if (c > 0) visit(x, y, c);
      }
    }
  }
  // Quadtree: a block that cannot be settled from its centre is split in four, down to pixels.
  void block(int bx, int by, int size) const {
    if (bx >= x2 || by >= y2) return;
    if (size == 1) return pixels(bx, by, 1);
    if (settle(bx, by, size)) return;
    const int half = size / 2;
    block(bx, by, half);
    block(bx + half, by, half);
    block(bx, by + half, half);
    block(bx + half, by + half, half);
  }
};

template <class Visit>
void rasteriseWith(const Frame& frame, const Shape& shape, double softness, const Visit& visit) {
  if (shape.bounds.empty()) return;
  softness = std::max(softness, 1e-3);
  const Box b = grow(shape.bounds, (softness + 1) / frame.unit);
  const V2 lo = frame.toPixel({b.x1, b.y1}), hi = frame.toPixel({b.x2, b.y2});
  const int x1 = std::clamp(int(std::floor(lo.x)), 0, frame.width);
  const int y1 = std::clamp(int(std::floor(lo.y)), 0, frame.height);
  const int x2 = std::clamp(int(std::ceil(hi.x)) + 1, 0, frame.width);
  const int y2 = std::clamp(int(std::ceil(hi.y)) + 1, 0, frame.height);
  const Raster<Visit> raster{frame, shape, softness, x2, y2, visit};
  for (int by = y1; by < y2; by += kTopBlock) {
    for (int bx = x1; bx < x2; bx += kTopBlock) raster.block(bx, by, kTopBlock);
  }
}

}  // namespace

void rasterise(const Frame& frame, const Shape& shape, double softness,
               const std::function<void(int, int, float)>& visit) {
  rasteriseWith(frame, shape, softness, visit);
}

void paint(const Frame& frame, DemoImage& canvas, const Shape& shape, Rgb colour, double softness) {
  rasteriseWith(frame, shape, softness, [&](int x, int y, float c) {
    float* px = canvas.at(x, y);
    px[0] += (colour.r - px[0]) * c;
    px[1] += (colour.g - px[1]) * c;
    px[2] += (colour.b - px[2]) * c;
    px[3] += (1.0f - px[3]) * c;
  });
}

void darken(DemoImage& canvas, const DemoImage& matte, Rgb tint) {
  for (int y = 0; y < canvas.height; ++y) {
    for (int x = 0; x < canvas.width; ++x) {
      const float c = matte.at(x, y)[0];
      if (c <= 0) continue;
      float* px = canvas.at(x, y);
      px[0] *= 1.0f + (tint.r - 1.0f) * c;
      px[1] *= 1.0f + (tint.g - 1.0f) * c;
      px[2] *= 1.0f + (tint.b - 1.0f) * c;
    }
  }
}

void cover(const Frame& frame, DemoImage& matte, const Shape& shape, double softness) {
  rasteriseWith(frame, shape, softness, [&](int x, int y, float c) {
    float* px = matte.at(x, y);
    px[0] = std::max(px[0], c);
  });
}

}  // namespace crackfx::demo
