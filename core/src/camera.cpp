#include "crackfx/camera.h"

namespace crackfx {

// Pinhole model: principal point at the frame centre, square pixels.

Vec2 Camera::project(Vec3 world) const {
  const Vec3 d = world - position;
  const double z = dot(d, forward);
  return {0.5 * frameWidth + focal * dot(d, right) / z, 0.5 * frameHeight + focal * dot(d, up) / z};
}

double Camera::depth(Vec3 world) const { return dot(world - position, forward); }

Ray Camera::ray(Vec2 canonical) const {
  const Vec3 d = forward * focal + right * (canonical.x - 0.5 * frameWidth) +
                 up * (canonical.y - 0.5 * frameHeight);
  return {position, normalize(d)};
}

}  // namespace crackfx
