// Plain 2D/3D geometry shared by the stages. 2D coordinates are canonical frame pixels: the
// full-resolution plate's pixels, origin at the bottom-left corner of the frame, y up. The centre
// of pixel (i, j) is (i + 0.5, j + 0.5).
#pragma once

#include <cmath>
#include <vector>

namespace crackfx {

struct Vec2 {
  double x = 0, y = 0;
  Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  Vec2 operator*(double s) const { return {x * s, y * s}; }
  bool operator==(Vec2 o) const { return x == o.x && y == o.y; }
  bool operator!=(Vec2 o) const { return !(*this == o); }
};
inline double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
inline double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
inline double length(Vec2 a) {
  return std::sqrt(dot(a, a));
}
inline double distance(Vec2 a, Vec2 b) {
  return length(a - b);
}

struct Vec3 {
  double x = 0, y = 0, z = 0;
  Vec3 operator+(Vec3 o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3 operator-(Vec3 o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
};
inline double dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(Vec3 a) {
  return std::sqrt(dot(a, a));
}
inline Vec3 normalize(Vec3 a) {
  double l = length(a);
  return l > 0 ? a * (1.0 / l) : a;
}

// A closed ring of vertices, the last vertex not repeating the first.
using Ring = std::vector<Vec2>;

// A polygon with holes: outer ring counter-clockwise, holes clockwise.
struct Polygon {
  Ring outer;
  std::vector<Ring> holes;
};

double signedArea(const Ring& ring);  // > 0 for counter-clockwise
double area(const Polygon& polygon);  // outer minus holes
Vec2 centroid(const Polygon& polygon);
bool contains(const Polygon& polygon, Vec2 p);  // even-odd, boundary counts as either
double distanceToBoundary(const Polygon& polygon, Vec2 p);

struct Box2 {
  Vec2 min{1e300, 1e300}, max{-1e300, -1e300};
  void extend(Vec2 p) {
    min = {std::fmin(min.x, p.x), std::fmin(min.y, p.y)};
    max = {std::fmax(max.x, p.x), std::fmax(max.y, p.y)};
  }
  bool empty() const { return min.x > max.x; }
};
Box2 bounds(const Polygon& polygon);

}  // namespace crackfx
