#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim_fixtures.h"
#include "simulation/sim_internal.h"
#include "simulation/sim_shapes.h"

namespace crackfx {
namespace {

using fixtures::FallingScene;

// Largest distance any vertex has moved from its rest position at time t, in object heights.
double largestDrift(const FallingScene& s, const SimParams& params, double t, double height) {
  std::vector<Pose> poses;
  auto timeline = acquireTimeline(s.fragments, s.schedule, params, {});
  EXPECT_TRUE(timeline->posesAt(t, poses).ok());
  double drift = 0;
  for (std::size_t i = 0; i < s.fragments.size(); ++i) {
    const Fragment& f = s.fragments[i];
    for (const Vec3& v : f.vertices) {
      drift = std::max(drift, length(transform(poses[i], v) - transform(f.rest, v)) / height);
    }
  }
  return drift;
}

// Without gravity, burst or spin nothing should move at all: pieces touching along whole edges
// at rest (rings around their centres, Ls around the squares in their notches) must not push
// each other apart. Convex hulls of the rings and Ls overlap their neighbours and fly apart.
TEST(SimShapes, ConcavePiecesTouchingAtRestStayPutWhenReleasedWithoutForces) {
  ReleaseParams still = defaultReleaseParams();
  still.burst = 0;
  still.spin = 0;
  const double height = 0.3;
  const FallingScene s = fixtures::sceneOfCells(fixtures::concaveCells(), height, 1.0, still);
  ASSERT_EQ(s.fragments.size(), 16u);
  SimParams p = defaultSimParams();
  p.gravity = 0;
  p.restSpeed = 1e-6;  // nothing is frozen for being slow: any drift shows
  p.restSpin = 1e-6;
  const double t0 = *std::min_element(s.schedule.time.begin(), s.schedule.time.end());
  EXPECT_LT(largestDrift(s, p, t0 + 1.0, height), 1e-5);
}

// The same with convex Voronoi cells, and with the paper's boxes (which overlap by design: only
// the pieces' own hulls are expected to keep still).
TEST(SimShapes, ConvexPiecesTouchingAtRestStayPutWhenReleasedWithoutForces) {
  ReleaseParams still = defaultReleaseParams();
  still.burst = 0;
  still.spin = 0;
  const double height = 6.0;
  const FallingScene s = fixtures::fallingScene(8, 6, height, 1.0, still);
  SimParams p = defaultSimParams();
  p.gravity = 0;
  p.restSpeed = 1e-6;
  p.restSpin = 1e-6;
  const double t0 = *std::min_element(s.schedule.time.begin(), s.schedule.time.end());
  EXPECT_LT(largestDrift(s, p, t0 + 1.0, height), 1e-5);
}

// An L's face triangles merge into convex parts that cover exactly the face.
TEST(SimShapes, ConvexPartsAreConvexAndCoverTheFace) {
  const FallingScene s = fixtures::sceneOfCells(fixtures::concaveCells(), 0.3);
  for (const Fragment& f : s.fragments) {
    std::vector<std::array<int, 3>> face;
    for (std::size_t t = 0; t < f.triangles.size(); ++t) {
      if (f.faceKinds[t] == kFaceFront) face.push_back(f.triangles[t]);
    }
    double faceArea = 0;
    for (const auto& t : face) {
      const Vec3 a = f.vertices[t[0]], b = f.vertices[t[1]], c = f.vertices[t[2]];
      faceArea += 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
    }
    const std::vector<std::vector<int>> parts = convexParts(f.vertices, face);
    ASSERT_FALSE(parts.empty());
    // Squares are one part; rings (8 squares around a hole) and Ls need several.
    EXPECT_EQ(parts.size() == 1, f.vertices.size() == 8) << "fragment " << f.id;
    double partsArea = 0;
    for (const std::vector<int>& loop : parts) {
      const std::size_t n = loop.size();
      for (std::size_t i = 0; i < n; ++i) {
        const Vec3 a = f.vertices[loop[i]], b = f.vertices[loop[(i + 1) % n]];
        const Vec3 c = f.vertices[loop[(i + 2) % n]];
        const double turn = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
        EXPECT_GE(turn, -1e-9 * length(b - a) * length(c - b)) << "fragment " << f.id;
        partsArea += 0.5 * (a.x * b.y - b.x * a.y);
      }
    }
    EXPECT_NEAR(partsArea, faceArea, 1e-9 * faceArea) << "fragment " << f.id;
  }
}

// A 2 x 1 x 0.2 box slab turned 30 degrees in its plane: inertia per kilogram (b^2 + c^2) / 12
// about each principal axis, the first axis along its long side (up to sign).
struct BoxSlab {
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> face{{0, 1, 2}, {0, 2, 3}};
  BoxSlab() {
    const double c = std::cos(0.5236), s = std::sin(0.5236);
    const double corner[4][2] = {{-1, -0.5}, {1, -0.5}, {1, 0.5}, {-1, 0.5}};
    for (double z : {0.1, -0.1}) {
      for (const auto& q : corner) points.push_back({c * q[0] - s * q[1], s * q[0] + c * q[1], z});
    }
  }
};

TEST(SimShapes, MassPropertiesOfABoxSlabAreTheBoxFormulas) {
  const BoxSlab box;
  const BodyGeometry g = bodyGeometry(box.points, box.face, CollisionShape::ConvexHull, 0.0);
  std::vector<double> got{g.inertia.x, g.inertia.y, g.inertia.z};
  std::sort(got.begin(), got.end());
  const double want[3] = {(1 + 0.04) / 12, (4 + 0.04) / 12, (4 + 1) / 12.0};
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-9);
  // The axis of least inertia is the long side.
  const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const double values[3] = {g.inertia.x, g.inertia.y, g.inertia.z};
  const int least = int(std::min_element(values, values + 3) - values);
  const Vec3 along = rotate(g.principal, axes[least]);
  EXPECT_NEAR(std::abs(along.x), std::cos(0.5236), 1e-9);
  EXPECT_NEAR(std::abs(along.y), std::sin(0.5236), 1e-9);
}

// Every collision part lies `inset` inside the slab's faces, and reaches that close to them.
TEST(SimShapes, PartsAreInsetByTheGivenDistance) {
  const BoxSlab box;
  const double inset = 0.01;
  for (CollisionShape kind : {CollisionShape::ConvexHull, CollisionShape::Box}) {
    const BodyGeometry g = bodyGeometry(box.points, box.face, kind, inset);
    ASSERT_EQ(g.parts.size(), 1u);
    const double c = std::cos(0.5236), s = std::sin(0.5236);
    double nearest = 1e300;
    for (const Vec3& q : g.parts[0]) {
      const Vec3 p = rotate(g.principal, q);  // body space
      const double u = c * p.x + s * p.y, v = -s * p.x + c * p.y;
      const double gap = std::min({1 - std::abs(u), 0.5 - std::abs(v), 0.1 - std::abs(p.z)});
      EXPECT_GE(gap, inset * (1 - 1e-6));
      nearest = std::min(nearest, gap);
    }
    EXPECT_LE(nearest, inset * (1 + 1e-6));
    EXPECT_EQ(g.groundPoints.size(), 8u);
  }
}

}  // namespace
}  // namespace crackfx
