// Regions of the test plates as signed distances in plate heights (negative inside), so that
// one drawing gives the same picture at any resolution.
//
// Plate units: the plate's height is 1, y up from its bottom row, x right from its left column.
// A distance may be a lower bound of the true one (unions, intersections and differences are),
// as long as it is 1-Lipschitz near the edge: the painter only needs its sign and, near the edge,
// how far it is (to decide which pixels to supersample and to draw outlines of a given width).
#pragma once

#include <cmath>
#include <functional>
#include <vector>

namespace crackfx::art {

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
inline double dot(V2 a, V2 b) {
  return a.x * b.x + a.y * b.y;
}
inline double norm(V2 a) {
  return std::sqrt(dot(a, a));
}

// An axis-aligned box in plate units; x1 > x2 is empty.
struct Box {
  double x1 = 1, y1 = 1, x2 = -1, y2 = -1;
  bool empty() const { return x1 > x2 || y1 > y2; }
};
Box unite(const Box& a, const Box& b);
Box intersect(const Box& a, const Box& b);
Box grow(const Box& b, double r);

class Shape {
 public:
  using Distance = std::function<double(V2)>;
  Shape() = default;
  // `bounds` must hold every point with distance <= 0 (everything, for unbounded shapes).
  Shape(Distance distance, Box bounds) : distance_(std::move(distance)), bounds_(bounds) {}

  // Far outside the bounds (past kExactMargin) the box's distance stands in: cheaper, still a
  // lower bound, and outlines never need exact distances that far out.
  double operator()(V2 p) const;
  const Box& bounds() const { return bounds_; }
  bool contains(V2 p) const { return (*this)(p) < 0; }

  static constexpr double kExactMargin = 0.05;  // plate heights

 private:
  Distance distance_;
  Box bounds_;
};

// Primitives.
Shape everywhere();
Shape circle(V2 centre, double radius);
Shape ellipse(V2 centre, double rx, double ry);
Shape box(V2 centre, V2 half, double cornerRadius = 0);
Shape capsule(V2 a, V2 b, double radius);
Shape below(double y);  // the half plane under a horizontal line
Shape above(double y);
Shape polygon(std::vector<V2> points);  // simple, either winding
// Discs of `radius` at every point (i x spacing.x, j x spacing.y): a wallpaper of dots.
Shape dots(V2 spacing, double radius);
// Scattered discs, as a bad key's specks or pinholes: the plane cut into squares `cell` wide
// (from the origin), each holding one disc with probability `share`, at a place in it and of a
// radius from rMin to rMax (at most cell / 4) drawn from a hash of (seed, its square): the
// same scatter at any resolution.
Shape specks(double cell, double rMin, double rMax, double share, unsigned seed);
// Stripes `width` wide rising to the right at 45 degrees, `period` apart (across them), one
// through the origin.
Shape stripes(double period, double width);
// Bricks of `size` (mortar included) in running bond, rows from y = 0 up and down, each row
// shifted half a brick from the one below; `mortar` between them.
Shape bricks(V2 size, double mortar);
// A turned shape (a vase, a jug) about the vertical line x = axis: `profile` gives its half
// widths (x) at rising heights (y), bottom to top, joined by a smooth curve through them; the
// bottom and top are flat.
Shape lathe(double axis, const std::vector<V2>& profile);

// Combinations.
Shape unite(const std::vector<Shape>& parts);
Shape intersect(const Shape& a, const Shape& b);
Shape subtract(const Shape& a, const Shape& b);
Shape translate(const Shape& s, V2 by);
// The shape turned about `centre` by `degrees`, anticlockwise (distances are kept).
Shape rotate(const Shape& s, V2 centre, double degrees);
Shape grow(const Shape& s, double r);  // r < 0 shrinks
// The band of width `width` whose middle line lies `offset` outside the shape's edge (an ink
// line drawn along the edge: offset 0 straddles it, -width/2 lies inside, +width/2 outside).
Shape band(const Shape& s, double offset, double width);

// The part of `s` on the side away from the light: `s` minus itself moved towards the light,
// a crescent of cel shade `depth` thick at its widest.
Shape shadeAway(const Shape& s, V2 towardsLight, double depth);

}  // namespace crackfx::art
