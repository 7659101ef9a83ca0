#include <gtest/gtest.h>

#include <cmath>

#include "crackfx/camera.h"
#include "crackfx/fragments.h"

namespace crackfx {
namespace {

Camera levelCamera() {
  Camera c;
  c.frameWidth = 200;
  c.frameHeight = 100;
  c.focal = 150;
  c.position = {0, 1, 0};
  c.right = {1, 0, 0};
  c.up = {0, 1, 0};
  c.forward = {0, 0, -1};
  return c;
}

TEST(CameraModel, ProjectAndRayAreInverse) {
  const Camera c = levelCamera();
  EXPECT_NEAR(c.project({0, 1, -5}).x, 100.0, 1e-12);
  EXPECT_NEAR(c.project({0, 1, -5}).y, 50.0, 1e-12);
  const Vec2 p{37.5, 81.25};
  const Ray r = c.ray(p);
  const Vec3 onRay = r.origin + r.direction * 7.0;
  EXPECT_NEAR(c.project(onRay).x, p.x, 1e-9);
  EXPECT_NEAR(c.project(onRay).y, p.y, 1e-9);
  EXPECT_NEAR(length(r.direction), 1.0, 1e-12);
  EXPECT_NEAR(c.depth({3, 2, -4}), 4.0, 1e-12);
}

TEST(Pose, QuaternionRotatesAboutItsAxis) {
  const double h = std::sqrt(0.5);
  const Quat quarterTurnY{h, 0, h, 0};  // 90 degrees about +y
  const Vec3 v = rotate(quarterTurnY, {1, 0, 0});
  EXPECT_NEAR(v.x, 0, 1e-12);
  EXPECT_NEAR(v.z, -1, 1e-12);
  const Vec3 w = rotate(multiply(quarterTurnY, quarterTurnY), {1, 0, 0});
  EXPECT_NEAR(w.x, -1, 1e-12);
}

}  // namespace
}  // namespace crackfx
