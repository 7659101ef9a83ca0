// Shading pieces of the fracture render: light bands, texture lookups, ink distances. Pure
// functions of their arguments (per-pixel work only, so tiles and threads never matter).
#pragma once

#include <cmath>

#include "crackfx/geometry.h"
#include "crackfx/image.h"
#include "crackfx/render.h"

namespace crackfx::render {

// Unit world direction towards the light.
Vec3 towardLight(const LightParams& light);

// Brightness factor of a face whose normal makes `cosine` with the light direction: one of
// `bands` flat levels from 1 - contrast (facing away) to 1 (facing the light).
double bandFactor(double cosine, const LightParams& light);

// Bilinear lookup of premultiplied RGBA at image-pixel position (u, v), where texel (i, j) has
// its centre at (i + 0.5, j + 0.5); transparent outside the image.
void sampleBilinear(const Image& image, double u, double v, float rgba[4]);

// Squared distance from p to the segment [a, b].
inline double squaredDistanceToSegment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a, ap = p - a;
  const double len2 = dot(ab, ab);
  double s = len2 > 0 ? dot(ap, ab) / len2 : 0.0;
  s = s < 0 ? 0 : (s > 1 ? 1 : s);
  const Vec2 d = ap - ab * s;
  return dot(d, d);
}
inline double distanceToSegment(Vec2 p, Vec2 a, Vec2 b) {
  return std::sqrt(squaredDistanceToSegment(p, a, b));
}

}  // namespace crackfx::render
