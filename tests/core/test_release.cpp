#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "fragments/release.h"
#include "sim_fixtures.h"

namespace crackfx {
namespace {

constexpr int kCols = 8, kRows = 5;
constexpr double kSize = 60, kX0 = 700, kY0 = 200;

// A grid of square cells, its interior crack edges, and when each edge completes: a front from
// the bottom-left corner at 1000 px/s, from t = 1 s.
struct Grid {
  std::vector<Cell> cells;
  Camera camera;
  std::vector<Fragment> fragments;
  CrackGraph graph;
  LayerEdgeTimes layers[2];
  std::vector<ImpactPoint> impacts;

  explicit Grid(double objectHeight = 0.3) {
    cells = fixtures::squareCells(kX0, kY0, kCols, kRows, kSize, kFrontLayer, 0);
    camera = fixtures::frameCamera(fixtures::cellBounds(cells), objectHeight);
    const Image* textures[2] = {nullptr, nullptr};
    buildFragments(cells, camera, defaultFragmentParams(), textures, 1.0, fragments);
    auto node = [&](int i, int j) { return j * (kCols + 1) + i; };
    for (int j = 0; j <= kRows; ++j) {
      for (int i = 0; i <= kCols; ++i) graph.nodes.push_back({{kX0 + i * kSize, kY0 + j * kSize}});
    }
    auto addEdge = [&](int a, int b, int left, int right) {
      CrackEdge e;
      e.a = a;
      e.b = b;
      e.cellLeft = left;
      e.cellRight = right;
      e.length = kSize;
      graph.edges.push_back(e);
      const double far = std::max(length(graph.nodes[a].position - Vec2{kX0, kY0}),
                                  length(graph.nodes[b].position - Vec2{kX0, kY0}));
      layers[kFrontLayer].complete.push_back(1.0 + far / 1000.0);
    };
    for (int j = 0; j < kRows; ++j) {
      for (int i = 0; i < kCols; ++i) {
        const int id = j * kCols + i;
        if (i + 1 < kCols) addEdge(node(i + 1, j), node(i + 1, j + 1), id + 1, id);
        if (j + 1 < kRows) addEdge(node(i, j + 1), node(i + 1, j + 1), id, id + kCols);
      }
    }
    layers[kFrontLayer].graph = &graph;
    impacts.resize(1);
    impacts[0].enabled = true;
    impacts[0].position = {kX0, kY0};
  }

  ReleaseSchedule schedule(const ReleaseParams& p) const {
    ReleaseSchedule s;
    const Status st = scheduleFromEdgeTimes(fragments, layers, camera, impacts, p, s);
    EXPECT_TRUE(st.ok()) << st.message();
    return s;
  }
};

double latest(const Grid& g) {
  double t = 0;
  for (double c : g.layers[kFrontLayer].complete) t = std::max(t, c);
  return t;
}

TEST(Release, WholeObjectLetsGoOnceTheLastCrackHasRun) {
  const Grid g;
  const ReleaseSchedule s = g.schedule(defaultReleaseParams());
  ASSERT_EQ(s.time.size(), g.fragments.size());
  for (double t : s.time) EXPECT_DOUBLE_EQ(t, latest(g) + defaultReleaseParams().delay);
}

TEST(Release, PerFragmentLetsGoWhenItsOwnCracksAreDoneAndIsMonotone) {
  const Grid g;
  ReleaseParams p = defaultReleaseParams();
  p.mode = ReleaseMode::PerFragment;
  p.delay = 0.1;
  const ReleaseSchedule s = g.schedule(p);
  for (std::size_t f = 0; f < g.fragments.size(); ++f) {
    double own = 0;
    for (std::size_t e = 0; e < g.graph.edges.size(); ++e) {
      if (g.graph.edges[e].cellLeft == int(f) || g.graph.edges[e].cellRight == int(f)) {
        own = std::max(own, g.layers[kFrontLayer].complete[e]);
      }
    }
    EXPECT_DOUBLE_EQ(s.time[f], own + 0.1);
    EXPECT_LE(s.time[f], latest(g) + 0.1);
  }
  // Farther from the impact, later: along every row and every column.
  for (int j = 0; j < kRows; ++j) {
    for (int i = 0; i + 1 < kCols; ++i) EXPECT_LE(s.time[j * kCols + i], s.time[j * kCols + i + 1]);
  }
  for (int i = 0; i < kCols; ++i) {
    for (int j = 0; j + 1 < kRows; ++j)
      EXPECT_LE(s.time[j * kCols + i], s.time[(j + 1) * kCols + i]);
  }
  EXPECT_LT(s.time.front(), s.time.back());
}

TEST(Release, UncrackedFragmentsStayAndCracklessOnesGoWithTheObject) {
  Grid g;
  // Cut fragment 0 loose from the graph; make every edge of the top row never crack.
  for (CrackEdge& e : g.graph.edges) {
    if (e.cellLeft == 0) e.cellLeft = -1;
    if (e.cellRight == 0) e.cellRight = -1;
  }
  for (std::size_t e = 0; e < g.graph.edges.size(); ++e) {
    const CrackEdge& edge = g.graph.edges[e];
    for (int cell : {edge.cellLeft, edge.cellRight}) {
      if (cell >= (kRows - 1) * kCols) g.layers[kFrontLayer].complete[e] = kNever;
    }
  }
  for (ReleaseMode mode : {ReleaseMode::WholeObject, ReleaseMode::PerFragment}) {
    ReleaseParams p = defaultReleaseParams();
    p.mode = mode;
    const ReleaseSchedule s = g.schedule(p);
    EXPECT_TRUE(std::isfinite(s.time[0]));  // no crack of its own: with the object
    for (int i = 0; i < kCols; ++i) EXPECT_EQ(s.time[(kRows - 1) * kCols + i], kNever);
    EXPECT_TRUE(std::isfinite(s.time[kCols]));
  }
  for (double& c : g.layers[kFrontLayer].complete) c = kNever;  // nothing ever cracks
  for (double t : g.schedule(defaultReleaseParams()).time) EXPECT_EQ(t, kNever);
}

TEST(Release, BurstGoesOutwardFromTheImpactAndALittleUp) {
  const Grid g;
  const ReleaseParams p = defaultReleaseParams();
  const ReleaseSchedule s = g.schedule(p);
  const double unit = std::sqrt(9.81 * 0.3);
  const Vec3 impact = g.camera.onDepthPlane(g.impacts[0].position, g.fragments[0].planeDepth);
  for (std::size_t f = 0; f < g.fragments.size(); ++f) {
    const Vec3 v = s.linearVelocity[f];
    const Vec3 out = g.fragments[f].rest.translation - impact;
    EXPECT_GT(v.x * out.x + v.z * out.z, 0) << "fragment " << f;  // away from the impact
    EXPECT_GT(v.y, 0);
    EXPECT_GE(length(v), 0.5 * p.burst * unit - 1e-12);
    EXPECT_LE(length(v), 1.5 * p.burst * unit + 1e-12);
    const double spin = length(s.angularVelocity[f]);
    EXPECT_GE(spin, 0.5 * p.spin * std::sqrt(9.81 / 0.3) - 1e-12);
    EXPECT_LE(spin, 1.5 * p.spin * std::sqrt(9.81 / 0.3) + 1e-12);
  }
}

TEST(Release, SpeedsScaleWithTheObjectSoACupAndAHouseLookAlike) {
  const ReleaseSchedule cup = Grid(0.3).schedule(defaultReleaseParams());
  const ReleaseSchedule house = Grid(6.0).schedule(defaultReleaseParams());
  for (std::size_t f = 0; f < cup.time.size(); ++f) {
    EXPECT_NEAR(length(house.linearVelocity[f]) / length(cup.linearVelocity[f]), std::sqrt(20.0),
                1e-9);
    EXPECT_NEAR(length(cup.angularVelocity[f]) / length(house.angularVelocity[f]), std::sqrt(20.0),
                1e-9);
  }
}

TEST(Release, RandomnessIsKeyedBySeedAndFragmentId) {
  const Grid g;
  ReleaseParams p = defaultReleaseParams();
  const ReleaseSchedule a = g.schedule(p), b = g.schedule(p);
  EXPECT_EQ(std::memcmp(a.linearVelocity.data(), b.linearVelocity.data(),
                        a.linearVelocity.size() * sizeof(Vec3)),
            0);
  p.seed = 2;
  const ReleaseSchedule c = g.schedule(p);
  EXPECT_NE(a.linearVelocity[5].x, c.linearVelocity[5].x);
  EXPECT_NE(a.angularVelocity[5].y, c.angularVelocity[5].y);
  // Dropping fragment 0 changes nobody else's draw.
  Grid fewer;
  fewer.fragments.erase(fewer.fragments.begin());
  const ReleaseSchedule d = fewer.schedule(defaultReleaseParams());
  for (std::size_t f = 0; f < d.time.size(); ++f) {
    EXPECT_EQ(std::memcmp(&d.angularVelocity[f], &a.angularVelocity[f + 1], sizeof(Vec3)), 0);
  }
}

TEST(Release, FromTheCrackModelsTimingTheWholeObjectGoesWhenItsCracksAreComplete) {
  Grid g;
  g.graph.adjacency.assign(g.graph.nodes.size(), {});
  for (std::size_t e = 0; e < g.graph.edges.size(); ++e) {
    g.graph.adjacency[g.graph.edges[e].a].push_back(int(e));
    g.graph.adjacency[g.graph.edges[e].b].push_back(int(e));
  }
  for (CrackNode& n : g.graph.nodes) {
    const Vec2 p = n.position;
    n.onContour =
        p.x == kX0 || p.y == kY0 || p.x == kX0 + kCols * kSize || p.y == kY0 + kRows * kSize;
  }
  Polygon outline;
  outline.outer = {{kX0, kY0},
                   {kX0 + kCols * kSize, kY0},
                   {kX0 + kCols * kSize, kY0 + kRows * kSize},
                   {kX0, kY0 + kRows * kSize}};
  std::vector<ImpactPoint> impacts(1);
  impacts[0].enabled = true;
  impacts[0].position = {kX0 + 2.2 * kSize, kY0 + 1.9 * kSize};
  CrackTiming timing;
  ASSERT_TRUE(
      computeCrackTiming(g.graph, {outline}, impacts, 0.5, defaultCrackTimingParams(), timing)
          .ok());
  ASSERT_TRUE(std::isfinite(timing.complete));
  const LayerCracks cracks[2] = {{&g.graph, &timing}, {}};
  ReleaseSchedule whole, each;
  ASSERT_TRUE(
      computeReleaseSchedule(g.fragments, cracks, g.camera, impacts, defaultReleaseParams(), whole)
          .ok());
  ReleaseParams per = defaultReleaseParams();
  per.mode = ReleaseMode::PerFragment;
  ASSERT_TRUE(computeReleaseSchedule(g.fragments, cracks, g.camera, impacts, per, each).ok());
  for (std::size_t f = 0; f < g.fragments.size(); ++f) {
    EXPECT_NEAR(whole.time[f], timing.complete + per.delay, 1e-9);
    EXPECT_LE(each.time[f], whole.time[f]);
    EXPECT_GT(each.time[f], 0.5 + per.delay);  // not before the impact
  }
  // The cell hit first goes first; the far corner last.
  const int hit = 1 * kCols + 2, far = (kRows - 1) * kCols + kCols - 1;
  EXPECT_LT(each.time[hit], each.time[far]);
  EXPECT_EQ(*std::max_element(each.time.begin(), each.time.end()), whole.time[far]);
}

TEST(Release, BadParametersGiveAClearMessage) {
  const Grid g;
  ReleaseSchedule s;
  for (double burst : {-1.0, std::nan(""), 11.0}) {
    ReleaseParams p = defaultReleaseParams();
    p.burst = burst;
    const Status st = scheduleFromEdgeTimes(g.fragments, g.layers, g.camera, g.impacts, p, s);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.message().find("Burst"), std::string::npos);
  }
  ReleaseParams p = defaultReleaseParams();
  p.delay = std::nan("");
  EXPECT_FALSE(scheduleFromEdgeTimes(g.fragments, g.layers, g.camera, g.impacts, p, s).ok());
  p = defaultReleaseParams();
  p.spin = -2;
  EXPECT_FALSE(scheduleFromEdgeTimes(g.fragments, g.layers, g.camera, g.impacts, p, s).ok());
  EXPECT_FALSE(
      scheduleFromEdgeTimes(g.fragments, g.layers, Camera{}, g.impacts, defaultReleaseParams(), s)
          .ok());
}

}  // namespace
}  // namespace crackfx
