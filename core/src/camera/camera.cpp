#include "crackfx/camera.h"

#include <limits>

namespace crackfx {

// Pinhole model: principal point at the frame centre, square pixels.

namespace {
// Unnormalised direction of the ray through a canonical point (forward scaled by the focal).
Vec3 rayDirection(const Camera& c, Vec2 p) {
  return c.forward * c.focal + c.right * (p.x - 0.5 * c.frameWidth) +
         c.up * (p.y - 0.5 * c.frameHeight);
}
}  // namespace

Vec2 Camera::project(Vec3 world) const {
  const Vec3 d = world - position;
  const double z = dot(d, forward);
  return {0.5 * frameWidth + focal * dot(d, right) / z, 0.5 * frameHeight + focal * dot(d, up) / z};
}

double Camera::depth(Vec3 world) const {
  return dot(world - position, forward);
}

Ray Camera::ray(Vec2 canonical) const {
  return {position, normalize(rayDirection(*this, canonical))};
}

Vec3 Camera::onDepthPlane(Vec2 canonical, double planeDepth) const {
  const Vec3 d = rayDirection(*this, canonical);
  const double t = (-planeDepth - position.z) / d.z;
  return position + d * t;
}

double Camera::groundDepthOfRow(double y) const {
  const Vec3 d = rayDirection(*this, {0.5 * frameWidth, y});
  if (!(d.y < 0)) return std::numeric_limits<double>::infinity();
  const double t = -position.y / d.y;
  return -(position.z + d.z * t);
}

}  // namespace crackfx
