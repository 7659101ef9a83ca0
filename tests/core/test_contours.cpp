#include <gtest/gtest.h>

#include <cmath>

#include "crack_scenes.h"
#include "crackfx/contours.h"

namespace crackfx {
namespace {

using test::matteOf;

double maxRadiusError(const Ring& ring, Vec2 c, double r) {
  double worst = 0;
  for (Vec2 p : ring) worst = std::max(worst, std::fabs(distance(p, c) - r));
  return worst;
}

TEST(Contours, DiscIsOneCounterClockwiseRingOnTheCircle) {
  const Image m = matteOf(test::disc({50, 40}, 25), 100, 80);
  const auto islands = traceContours(m, 1.0, defaultContourParams());
  ASSERT_EQ(islands.size(), 1u);
  EXPECT_TRUE(islands[0].holes.empty());
  EXPECT_GT(signedArea(islands[0].outer), 0);
  EXPECT_LT(maxRadiusError(islands[0].outer, {50, 40}, 25), 0.6);  // sub-pixel + tolerance 0.5
  EXPECT_NEAR(area(islands[0]), M_PI * 25 * 25, 0.005 * M_PI * 25 * 25);
  EXPECT_NEAR(area(islands[0]), test::matteArea(m), 0.005 * test::matteArea(m));
  // Simplified: far fewer vertices than the ~160 marching-squares crossings.
  EXPECT_LT(islands[0].outer.size(), 80u);
  EXPECT_GT(islands[0].outer.size(), 12u);
}

TEST(Contours, RingHasAClockwiseHole) {
  const Image m = matteOf(test::ring({50, 50}, 15, 35), 100, 100);
  const auto islands = traceContours(m, 1.0, defaultContourParams());
  ASSERT_EQ(islands.size(), 1u);
  ASSERT_EQ(islands[0].holes.size(), 1u);
  EXPECT_LT(signedArea(islands[0].holes[0]), 0);
  EXPECT_LT(maxRadiusError(islands[0].holes[0], {50, 50}, 15), 0.6);
  EXPECT_NEAR(area(islands[0]), test::matteArea(m), 0.005 * test::matteArea(m));
  EXPECT_FALSE(contains(islands[0], {50, 50}));
  EXPECT_TRUE(contains(islands[0], {50, 75}));
}

TEST(Contours, SeparateObjectsAreIslandsSortedBottomThenLeft) {
  const auto shape = test::unite(test::unite(test::disc({80, 70}, 12), test::disc({25, 70}, 12)),
                                 test::disc({60, 20}, 12));
  const Image m = matteOf(shape, 110, 90);
  const auto islands = traceContours(m, 1.0, defaultContourParams());
  ASSERT_EQ(islands.size(), 3u);
  EXPECT_NEAR(centroid(islands[0]).x, 60, 0.2);  // lowest first
  EXPECT_NEAR(centroid(islands[1]).x, 25, 0.2);  // then left before right
  EXPECT_NEAR(centroid(islands[2]).x, 80, 0.2);
}

TEST(Contours, ConcaveStarKeepsItsPoints) {
  const Image m = matteOf(test::star({60, 60}, 20, 50), 120, 120);
  const auto islands = traceContours(m, 1.0, defaultContourParams());
  ASSERT_EQ(islands.size(), 1u);
  EXPECT_NEAR(area(islands[0]), test::matteArea(m), 0.005 * test::matteArea(m));
  double far = 0, near = 1e9;
  for (Vec2 p : islands[0].outer) {
    far = std::max(far, distance(p, {60, 60}));
    near = std::min(near, distance(p, {60, 60}));
  }
  EXPECT_GT(far, 48.5);
  EXPECT_LT(near, 21.5);
}

TEST(Contours, SpecksAndPinholesBelowMinAreaAreDropped) {
  auto shape = test::subtract(test::disc({50, 50}, 30), test::disc({50, 50}, 1.5));  // pinhole
  shape = test::unite(shape, test::disc({10, 10}, 2));                               // speck
  const Image m = matteOf(shape, 100, 100);
  ContourParams p = defaultContourParams();
  p.minArea = 25;
  auto islands = traceContours(m, 1.0, p);
  ASSERT_EQ(islands.size(), 1u);
  EXPECT_TRUE(islands[0].holes.empty());
  p.minArea = 1;
  islands = traceContours(m, 1.0, p);
  ASSERT_EQ(islands.size(), 2u);
  EXPECT_EQ(islands[1].holes.size(), 1u);
}

TEST(Contours, RenderScaleGivesCanonicalCoordinates) {
  const Image full = matteOf(test::disc({100, 80}, 50), 200, 160, 1.0);
  const Image half = matteOf(test::disc({100, 80}, 50), 100, 80, 0.5);
  const auto a = traceContours(full, 1.0, defaultContourParams());
  const auto b = traceContours(half, 0.5, defaultContourParams());
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_NEAR(area(a[0]), area(b[0]), 0.01 * area(a[0]));
  EXPECT_LT(maxRadiusError(b[0].outer, {100, 80}, 50), 1.2);
}

TEST(Contours, MatteTouchingTheFrameEdgeCloses) {
  const Image m(40, 30, 1, 1.0f);
  const auto islands = traceContours(m, 1.0, defaultContourParams());
  ASSERT_EQ(islands.size(), 1u);
  // The outline runs through the border pixel centres and half a sample beyond (the padding).
  EXPECT_NEAR(area(islands[0]), 40.0 * 30.0, 60.0);
}

TEST(Contours, ValidateNamesTheParameter) {
  ContourParams p;
  p.threshold = 1.5;
  EXPECT_NE(validate(p).message().find("Matte Threshold"), std::string::npos);
  p = ContourParams();
  p.simplifyTolerance = std::nan("");
  EXPECT_NE(validate(p).message().find("Outline Simplify"), std::string::npos);
  EXPECT_TRUE(validate(ContourParams()).ok());
}

}  // namespace
}  // namespace crackfx
