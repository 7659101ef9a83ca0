// A small 2D vector drawing kit for the built-in demo scenes: shapes are signed distance
// functions in scene units, painted with analytic (one-pixel box filter) antialiasing.
//
// Scene units: the frame's picture height is 1 (y up, 0 at the bottom of the 16:9 safe area),
// x = 0 is the middle of the frame. Frames of another aspect ratio keep the 16:9 safe area
// centred and whole, so every scene reads the same at any size.
//
// Shapes must be distance bounds (|d(p) - d(q)| <= |p - q|, as unions, intersections and
// differences of exact distances are): the painter skips pixel blocks whose centre is far from
// the edge, and asks only as much precision as a block or pixel needs (see Shape), which is what
// keeps a 1080p scene in a few tens of milliseconds.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "demo_scenes.h"  // DemoImage

namespace crackfx::demo {

struct V2 {
  double x = 0, y = 0;
};
inline V2 operator+(V2 a, V2 b) {
  return {a.x + b.x, a.y + b.y};
}
inline V2 operator-(V2 a, V2 b) {
  return {a.x - b.x, a.y - b.y};
}
inline V2 operator*(V2 a, double s) {
  return {a.x * s, a.y * s};
}
inline V2 lerp(V2 a, V2 b, double t) {
  return a + (b - a) * t;
}
inline double dot(V2 a, V2 b) {
  return a.x * b.x + a.y * b.y;
}
inline double length(V2 a) {
  return std::sqrt(dot(a, a));
}

// An axis-aligned box in scene units; an empty box has x1 > x2.
struct Box {
  double x1 = 1, y1 = 1, x2 = -1, y2 = -1;
  bool empty() const { return x1 > x2 || y1 > y2; }
};
Box unite(const Box& a, const Box& b);
Box intersect(const Box& a, const Box& b);
Box grow(const Box& b, double r);
Box everywhere();  // a box larger than any frame

constexpr double kExact = std::numeric_limits<double>::infinity();

// A region: signed distance in scene units (negative inside) and a box that holds it.
// distance(p, tolerance) is exact wherever |distance| <= tolerance; farther from the edge it may
// return any value of the right sign at least `tolerance` from zero (a cheap bound), which is
// all the painter needs there.
struct Shape {
  std::function<double(V2, double)> distance;
  Box bounds;
  // True when the distance is never less than the distance to `bounds` (true distances are
  // not; intersections and differences, whose distance is a lower bound, may be less).
  bool boundedByBox = true;
  double operator()(V2 p, double tolerance = kExact) const { return distance(p, tolerance); }
};

// Primitives.
Shape circle(V2 centre, double radius);
Shape ellipse(V2 centre, double rx, double ry);
Shape box(V2 centre, V2 halfSize, double cornerRadius = 0);
Shape capsule(V2 a, V2 b, double radius);
Shape taperedCapsule(V2 a, double ra, V2 b, double rb);  // round ends of two radii
Shape polygon(std::vector<V2> points);                   // simple polygon, either winding
Shape below(double y);                                   // the half plane under a line
Shape above(double y);
Shape halfPlane(V2 point, V2 insideNormal);  // the side of a line the unit normal points to

// Combinators.
Shape unite(const Shape& a, const Shape& b);
Shape unite(const std::vector<Shape>& parts);
Shape intersect(const Shape& a, const Shape& b);
Shape subtract(const Shape& a, const Shape& b);  // a without b
Shape grow(const Shape& a, double r);            // offset outwards (r < 0: inwards)
Shape translate(const Shape& a, V2 offset);
Shape outline(const Shape& a, double width);  // a band of `width` centred on a's edge
// The part of `a` turned away from a light in direction `toLight` (unit vector): what is left
// of `a` once a copy moved `depth` towards the light is taken away. A cel-shading crescent.
Shape shadeAway(const Shape& a, V2 toLight, double depth);

// Scene-linear RGB.
struct Rgb {
  float r = 0, g = 0, b = 0;
};
Rgb srgb(std::uint32_t hex);  // an sRGB-encoded 0xRRGGBB colour, decoded to linear

// Where scene units land in a frame of pixels.
struct Frame {
  int width = 0, height = 0;  // pixels
  double unit = 1;            // pixels per scene unit
  double originX = 0;         // pixel x of scene x = 0
  double originY = 0;         // pixel y of scene y = 0

  static Frame of(int width, int height);
  V2 toScene(double px, double py) const { return {(px - originX) / unit, (py - originY) / unit}; }
  V2 toPixel(V2 p) const { return {originX + p.x * unit, originY + p.y * unit}; }
  double sceneLeft() const { return -originX / unit; }
  double sceneRight() const { return (width - originX) / unit; }
  double sceneBottom() const { return -originY / unit; }
  double sceneTop() const { return (height - originY) / unit; }
};

// Antialiased coverage of a shape at every pixel: the box-filtered step of the distance, over
// `softness` pixels (1 = a crisp antialiased edge, more = a soft edge). Calls visit(x, y, c) for
// every pixel of the frame with c > 0, in a fixed order.
void rasterise(const Frame& frame, const Shape& shape, double softness,
               const std::function<void(int, int, float)>& visit);

// Painting on an RGBA canvas (premultiplied, opaque colours).
void paint(const Frame& frame, DemoImage& canvas, const Shape& shape, Rgb colour,
           double softness = 1.0);
// Multiplies the canvas by `tint` in proportion to a one-channel matte (a painted shadow).
void darken(DemoImage& canvas, const DemoImage& matte, Rgb tint);
// Coverage into a one-channel matte, keeping the larger value where the matte already has one.
void cover(const Frame& frame, DemoImage& matte, const Shape& shape, double softness = 1.0);

}  // namespace crackfx::demo
