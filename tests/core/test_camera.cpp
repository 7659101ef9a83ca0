#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "crackfx/camera.h"

namespace crackfx {
namespace {

constexpr int kW = 1920, kH = 1080;

Box2 box(double x0, double y0, double x1, double y1) {
  Box2 b;
  b.extend({x0, y0});
  b.extend({x1, y1});
  return b;
}

CameraParams params(double horizonY, double height) {
  CameraParams p = defaultCameraParams();
  p.horizonY = horizonY;
  p.objectHeight = height;
  return p;
}

Camera solve(const CameraParams& p, const Box2& bounds) {
  Camera c;
  const Status s = buildCamera(p, kW, kH, bounds, c);
  EXPECT_TRUE(s.ok()) << s.message();
  return c;
}

TEST(CameraSolve, FloorRowRayMeetsTheGroundOnTheFloorDepthPlane) {
  const Camera c = solve(params(700, 0.3), box(800, 200, 1100, 600));
  EXPECT_DOUBLE_EQ(c.floorY, 200);
  EXPECT_GT(c.floorDepth, 0);
  for (double x : {0.0, 500.0, 960.0, 1919.0}) {
    const Vec3 p = c.onDepthPlane({x, 200}, c.floorDepth);
    EXPECT_NEAR(p.y, 0.0, 1e-12) << x;
    EXPECT_NEAR(p.z, -c.floorDepth, 1e-12);
    // The same point by intersecting the normalised ray with y = 0.
    const Ray r = c.ray({x, 200});
    const double t = -r.origin.y / r.direction.y;
    EXPECT_NEAR(r.origin.z + t * r.direction.z, -c.floorDepth, 1e-9);
  }
  EXPECT_NEAR(c.groundDepthOfRow(200), c.floorDepth, 1e-12);
}

TEST(CameraSolve, HorizonRowRayIsHorizontal) {
  for (double horizon : {300.0, 540.0, 700.0, 1500.0}) {
    const Camera c = solve(params(horizon, 2.0), box(800, 100, 1100, 250));
    for (double x : {0.0, 960.0, 1919.0}) EXPECT_NEAR(c.ray({x, horizon}).direction.y, 0.0, 1e-12);
    EXPECT_EQ(c.groundDepthOfRow(horizon + 1), std::numeric_limits<double>::infinity());
  }
}

TEST(CameraSolve, ObjectTopIsAtTheObjectHeightAndTheWorldScalesWithIt) {
  const Box2 b = box(800, 200, 1100, 650);
  const Camera cup = solve(params(700, 0.3), b);
  const Camera house = solve(params(700, 6.0), b);
  for (double x : {800.0, 1100.0}) {
    EXPECT_NEAR(cup.onDepthPlane({x, 650}, cup.floorDepth).y, 0.3, 1e-12);
    EXPECT_NEAR(house.onDepthPlane({x, 650}, house.floorDepth).y, 6.0, 1e-11);
  }
  EXPECT_NEAR(house.position.y / cup.position.y, 20.0, 1e-12);
  EXPECT_NEAR(house.floorDepth / cup.floorDepth, 20.0, 1e-12);
  EXPECT_NEAR(house.metresPerPixelAtObject / cup.metresPerPixelAtObject, 20.0, 1e-12);
  // The horizon is at eye height: at the object's depth, the horizon row is the camera height.
  EXPECT_NEAR(cup.onDepthPlane({960, 700}, cup.floorDepth).y, cup.position.y, 1e-12);
}

TEST(CameraSolve, PinholeHasItsPrincipalPointAtTheCentreAndTheFocalOfTheFov) {
  CameraParams p = params(800, 1.0);
  p.fovDegrees = 60;
  const Camera c = solve(p, box(900, 100, 1000, 300));
  EXPECT_NEAR(c.focal, 0.5 * kW / std::tan(3.14159265358979323846 / 6), 1e-9);
  const Vec2 centre = c.project(c.position + c.forward * 5.0);
  EXPECT_NEAR(centre.x, 960, 1e-9);
  EXPECT_NEAR(centre.y, 540, 1e-9);
  const Ray left = c.ray({0, 540}), right = c.ray({double(kW), 540});
  EXPECT_NEAR(std::acos(dot(left.direction, right.direction)), 3.14159265358979323846 / 3, 1e-9);
  EXPECT_NEAR(dot(c.up, c.forward), 0, 1e-15);
  EXPECT_NEAR(c.right.y, 0, 0);  // no roll
  const Vec3 q = c.onDepthPlane({123.25, 456.5}, 7.0);
  EXPECT_NEAR(c.project(q).x, 123.25, 1e-9);
  EXPECT_NEAR(c.project(q).y, 456.5, 1e-9);
}

TEST(CameraSolve, TallObjectsAboveTheHorizonAreFine) {
  const Camera c = solve(params(400, 6.0), box(700, 100, 1200, 1000));
  EXPECT_GT(c.position.y, 0);
  EXPECT_LT(c.position.y, 6.0);
  EXPECT_NEAR(c.onDepthPlane({960, 1000}, c.floorDepth).y, 6.0, 1e-10);
}

TEST(CameraSolve, ExplicitFloorLineOverridesTheMattes) {
  CameraParams p = params(700, 1.0);
  p.floorFromMattes = false;
  p.floorY = 150;
  const Camera c = solve(p, box(800, 200, 1100, 600));
  EXPECT_DOUBLE_EQ(c.floorY, 150);
  EXPECT_NEAR(c.onDepthPlane({900, 150}, c.floorDepth).y, 0, 1e-12);
}

Status tryBuild(const CameraParams& p, const Box2& b) {
  Camera c;
  return buildCamera(p, kW, kH, b, c);
}

TEST(CameraSolve, AnObjectOnOrAboveTheHorizonHangsOverAFloorAQuarterOfTheWayUpToIt) {
  // A banner hung from the frame's top, its hem above the horizon (60% up).
  for (double hem : {648.0, 670.0, 900.0}) {
    const Camera c = solve(params(648, 0.3), box(0, hem, 1920, 1080));
    EXPECT_TRUE(c.hangs);
    EXPECT_DOUBLE_EQ(c.floorY, 0.25 * 648);
    EXPECT_NEAR(c.onDepthPlane({960, c.floorY}, c.floorDepth).y, 0, 1e-12);
    // Object Height is the mattes' own height, at the depth the floor line meets the ground.
    const double bottom = c.onDepthPlane({960, hem}, c.floorDepth).y;
    EXPECT_NEAR(c.onDepthPlane({960, 1080}, c.floorDepth).y - bottom, 0.3, 1e-12) << hem;
    EXPECT_GE(bottom, c.position.y - 1e-12);  // on or above eye height: it hangs
  }
  // One that stands keeps the floor line at its bottom, bit for bit as before.
  EXPECT_FALSE(solve(params(648, 0.3), box(0, 647, 1920, 1080)).hangs);
  // With no ground in the frame there is nowhere to fall to.
  const Status s = tryBuild(params(0, 0.3), box(800, 200, 1100, 600));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("hangs above the Horizon"), std::string::npos) << s.message();
}

TEST(CameraSolve, RejectsImpossibleSetUpsNamingTheHandle) {
  const Box2 b = box(800, 200, 1100, 600);
  CameraParams byHand = params(150, 1.0);  // a floor line placed by hand above the horizon
  byHand.floorFromMattes = false;
  byHand.floorY = 200;
  Status s = tryBuild(byHand, b);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("Floor Line"), std::string::npos);
  EXPECT_NE(s.message().find("Horizon"), std::string::npos);
  byHand.horizonY = 200;
  EXPECT_FALSE(tryBuild(byHand, b).ok());  // floor on the horizon

  for (double h : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    s = tryBuild(params(700, h), b);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.message().find("Object Height"), std::string::npos);
  }
  for (double fov : {1.0, 0.5, 170.0, 200.0, std::nan("")}) {
    CameraParams p = params(700, 1.0);
    p.fovDegrees = fov;
    s = tryBuild(p, b);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.message().find("Field of View"), std::string::npos);
  }
  EXPECT_FALSE(tryBuild(params(std::nan(""), 1.0), b).ok());
  EXPECT_FALSE(tryBuild(params(700, 1.0), Box2{}).ok());                   // empty mattes
  EXPECT_FALSE(tryBuild(params(700, 1.0), box(800, 300, 900, 300)).ok());  // no height
  CameraParams above = params(700, 1.0);
  above.floorFromMattes = false;
  above.floorY = 650;  // above the object's top
  EXPECT_FALSE(tryBuild(above, b).ok());
  Camera c;
  EXPECT_FALSE(buildCamera(params(700, 1.0), 0, kH, b, c).ok());
}

TEST(GroundView, DrawsHorizonFloorAndAPerspectiveGridOverThePlate) {
  const double scale = 0.5;
  const Camera c = solve(params(700, 1.0), box(800, 200, 1100, 600));
  Image plate(kW / 2, kH / 2, 4, 0.0f);
  for (float& v : plate.pixels) v = 0.25f;
  Image out(plate.width, plate.height, 4);
  drawGroundView(c, plate, scale, out.rect(), ImageView::of(out));

  // The horizon (image row 350, between pixel rows 349 and 350) is cyan; far above it the plate
  // is untouched.
  const float* h = out.at(100, 350);
  EXPECT_LT(h[0], 0.1f);
  EXPECT_GT(h[2], 0.7f);
  EXPECT_EQ(out.at(100, 349)[2], h[2]);
  EXPECT_EQ(out.at(100, 500)[0], 0.25f);
  // The floor row is yellow (a grid line runs along it too).
  EXPECT_GT(out.at(30, 100)[0], 0.7f);
  EXPECT_LT(out.at(30, 100)[2], 0.2f);
  // A grid line 1 m in front of the floor line, at the object's centre x: brighter than the plate;
  // 5 cm from any 0.1 m line: the plate.
  const double cx = c.onDepthPlane({950, 200}, c.floorDepth).x;
  const Vec2 onLine = c.project({cx + 0.5, 0, -(c.floorDepth - 1.0)}) * scale;
  const Vec2 offLine = c.project({cx + 0.55, 0, -(c.floorDepth - 1.55)}) * scale;
  EXPECT_GT(out.at(int(onLine.x), int(onLine.y))[0], 0.4f);
  EXPECT_NEAR(out.at(int(offLine.x), int(offLine.y))[0], 0.25f, 1e-6);
  // Antialiased: some pixels are partly covered.
  int partial = 0;
  for (std::size_t i = 0; i < out.pixels.size(); i += 4) {
    if (out.pixels[i + 1] > 0.3f && out.pixels[i + 1] < 0.6f) ++partial;
  }
  EXPECT_GT(partial, 100);
  // A window writes only its pixels, and the same values.
  Image part(plate.width, plate.height, 4, -1.0f);
  drawGroundView(c, plate, scale, {100, 50, 300, 200}, ImageView::of(part));
  EXPECT_EQ(part.at(99, 60)[0], -1.0f);
  for (int y = 50; y < 200; ++y) {
    for (int x = 100; x < 300; ++x) ASSERT_EQ(part.at(x, y)[1], out.at(x, y)[1]);
  }
}

}  // namespace
}  // namespace crackfx
