#include <gtest/gtest.h>

#include <cmath>

#include "crack_scenes.h"
#include "crackfx/cells.h"
#include "crackfx/contours.h"
#include "crackfx/crack_timing.h"

namespace crackfx {
namespace {

// A hand-made graph: nodes at `points`, edges between the listed pairs, all in island 0.
CrackGraph graphOf(const std::vector<Vec2>& points, const std::vector<std::pair<int, int>>& pairs) {
  CrackGraph g;
  for (Vec2 p : points) g.nodes.push_back({p, false, 0});
  g.adjacency.resize(points.size());
  for (auto [a, b] : pairs) {
    CrackEdge e;
    e.a = a;
    e.b = b;
    e.length = distance(points[a], points[b]);
    g.adjacency[a].push_back(int(g.edges.size()));
    g.adjacency[b].push_back(int(g.edges.size()));
    g.edges.push_back(e);
  }
  return g;
}

Polygon box(double x0, double y0, double x1, double y1) {
  return Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}};
}

ImpactPoint impactAt(Vec2 p, double t) {
  ImpactPoint i;
  i.enabled = true;
  i.position = p;
  i.startTime = t;
  return i;
}

CrackTimingParams params(double l0, double speed) {
  CrackTimingParams p;
  p.initialLength = l0;
  p.speed = speed;
  return p;
}

TEST(CrackTiming, ArrivalIsClosedFormAlongAChain) {
  const CrackGraph g = graphOf({{0, 0}, {10, 0}, {30, 0}, {60, 0}}, {{0, 1}, {1, 2}, {2, 3}});
  CrackTiming t;
  ASSERT_TRUE(
      computeCrackTiming(g, {box(-5, -5, 70, 5)}, {impactAt({1, 1}, 0.5)}, 0.25, params(15, 100), t)
          .ok());
  ASSERT_EQ(t.seeds.size(), 1u);
  EXPECT_EQ(t.seeds[0].node, 0);
  EXPECT_DOUBLE_EQ(t.start, 0.75);
  EXPECT_DOUBLE_EQ(t.nodeArrival(0), 0.75);
  EXPECT_DOUBLE_EQ(t.nodeArrival(1), 0.75);  // inside the 15 px burst
  EXPECT_DOUBLE_EQ(t.nodeArrival(2), 0.75 + 15.0 / 100);
  EXPECT_DOUBLE_EQ(t.nodeArrival(3), 0.75 + 45.0 / 100);
  EXPECT_DOUBLE_EQ(t.arrival(g, 1, 12.0), 0.75 + 7.0 / 100);  // 22 px from the seed
  EXPECT_DOUBLE_EQ(t.complete, 0.75 + 45.0 / 100);
  double a = 0, b = 0;
  t.reach(g, 2, 0.75 + 25.0 / 100, a, b);  // the front is 40 px out: 10 px into the last edge
  EXPECT_NEAR(a, 10.0, 1e-9);
  EXPECT_EQ(b, 0.0);
}

TEST(CrackTiming, FrontsFromTwoImpactsMeetAndStop) {
  const CrackGraph g = graphOf({{0, 0}, {100, 0}}, {{0, 1}});
  CrackTiming t;
  ASSERT_TRUE(computeCrackTiming(g, {box(-5, -5, 105, 5)},
                                 {impactAt({0, 0}, 0.0), impactAt({100, 0}, 0.2)}, 0.0,
                                 params(0, 100), t)
                  .ok());
  ASSERT_EQ(t.seeds.size(), 2u);
  // The first front runs 20 px before the second starts; they meet at 60 px, at t = 0.6.
  EXPECT_NEAR(t.edgeComplete(g, 0), 0.6, 1e-12);
  EXPECT_NEAR(t.arrival(g, 0, 60), 0.6, 1e-12);
  EXPECT_NEAR(t.arrival(g, 0, 80), 0.4, 1e-12);
  double a = 0, b = 0;
  t.reach(g, 0, 0.5, a, b);
  EXPECT_NEAR(a, 50, 1e-9);
  EXPECT_NEAR(b, 30, 1e-9);
}

TEST(CrackTiming, NoEnabledImpactIsAnError) {
  const CrackGraph g = graphOf({{0, 0}, {10, 0}}, {{0, 1}});
  ImpactPoint off = impactAt({0, 0}, 0);
  off.enabled = false;
  CrackTiming t;
  const Status s = computeCrackTiming(g, {box(-5, -5, 15, 5)}, {off}, 0, params(0, 10), t);
  EXPECT_NE(s.message().find("enable at least one impact point"), std::string::npos);
  ImpactPoint nan = impactAt({std::nan(""), 0}, 0);
  EXPECT_NE(computeCrackTiming(g, {box(-5, -5, 15, 5)}, {nan}, 0, params(0, 10), t)
                .message()
                .find("Impact 1"),
            std::string::npos);
}

struct Built {
  std::vector<Polygon> islands;
  LayerCells cells;
};

Built build(const test::Shape& shape, int w, int h, int count) {
  Built b;
  b.islands = traceContours(test::matteOf(shape, w, h), 1.0, defaultContourParams());
  SiteParams p;
  p.count = count;
  EXPECT_TRUE(buildCells(b.islands, placeSites(b.islands, h, 0, p, {}), 0, 0, b.cells).ok());
  return b;
}

// Arrival never decreases along a path from a seed: every node is reached from a neighbour that
// was reached no later, and no edge is crossed faster than the crack speed.
void expectConsistentArrivals(const CrackGraph& g, const CrackTiming& t) {
  const double slack = 1e-9;
  for (std::size_t n = 0; n < g.nodes.size(); ++n) {
    ASSERT_TRUE(std::isfinite(t.nodeArrival(int(n)))) << "node " << n << " never cracks";
    bool seed = false;
    for (const CrackSeed& s : t.seeds) seed = seed || s.node == int(n);
    bool fed = seed;
    for (int e : g.adjacency[n]) {
      const CrackEdge& edge = g.edges[e];
      const int m = edge.a == int(n) ? edge.b : edge.a;
      EXPECT_LE(std::fabs(t.nodeArrival(int(n)) - t.nodeArrival(m)), edge.length / t.speed + slack);
      fed = fed || t.nodeArrival(m) <= t.nodeArrival(int(n)) + slack;
    }
    EXPECT_TRUE(fed) << "node " << n;
  }
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const double len = g.edges[e].length, done = t.edgeComplete(g, int(e));
    for (int k = 0; k <= 16; ++k) {
      const double s = len * k / 16;
      EXPECT_LE(t.arrival(g, int(e), s), done + slack);
      EXPECT_GE(t.arrival(g, int(e), s),
                std::min(t.nodeArrival(g.edges[e].a), t.nodeArrival(g.edges[e].b)) - slack);
    }
    EXPECT_LE(done, t.complete + slack);
  }
}

TEST(CrackTiming, DiscArrivalsAreConsistentAndEverythingCracks) {
  const Built b = build(test::disc({150, 150}, 120), 300, 300, 80);
  CrackTiming t;
  ASSERT_TRUE(computeCrackTiming(b.cells.graph, b.islands, {impactAt({140, 170}, 0.1)}, 0,
                                 params(15, 1000), t)
                  .ok());
  ASSERT_EQ(t.seeds.size(), 1u);
  EXPECT_FALSE(b.cells.graph.nodes[t.seeds[0].node].onContour);  // interior vertex preferred
  EXPECT_LT(distance(b.cells.graph.nodes[t.seeds[0].node].position, {140, 170}), 30);
  EXPECT_EQ(t.impactIsland[0], 0);
  expectConsistentArrivals(b.cells.graph, t);
  // Radius 120, roughly straight paths: done within a few hundred pixels of crack travel.
  EXPECT_GT(t.complete, 0.1 + 0.1);
  EXPECT_LT(t.complete, 0.1 + 0.5);
}

TEST(CrackTiming, RingPiecesTheFrontsCannotReachAreLitByJumps) {
  const Built b = build(test::ring({150, 150}, 90, 130), 300, 300, 30);
  std::vector<int> comp;
  ASSERT_GT(graphComponents(b.cells.graph, comp), 1);  // spokes cut apart by the hole
  CrackTiming t;
  ASSERT_TRUE(
      computeCrackTiming(b.cells.graph, b.islands, {impactAt({150, 260}, 0)}, 0, params(10, 500), t)
          .ok());
  int jumps = 0;
  for (const CrackSeed& s : t.seeds) jumps += s.from >= 0;
  EXPECT_GT(jumps, 0);
  expectConsistentArrivals(b.cells.graph, t);
  EXPECT_TRUE(std::isfinite(t.complete));
}

TEST(CrackTiming, EveryIslandCracksAndOutsideImpactsAreFlagged) {
  const auto shape = test::unite(test::disc({70, 80}, 55), test::disc({230, 80}, 55));
  const Built b = build(shape, 300, 160, 30);
  CrackTiming t;
  // Outside both discs, nearer the left one.
  ASSERT_TRUE(computeCrackTiming(b.cells.graph, b.islands, {impactAt({10, 150}, 0.3)}, 0,
                                 params(10, 500), t)
                  .ok());
  EXPECT_EQ(t.impactIsland[0], -1);
  ASSERT_EQ(t.seeds.size(), 2u);
  for (const CrackSeed& s : t.seeds) EXPECT_DOUBLE_EQ(s.start, 0.3);
  EXPECT_NE(b.cells.graph.nodes[t.seeds[0].node].island,
            b.cells.graph.nodes[t.seeds[1].node].island);
  expectConsistentArrivals(b.cells.graph, t);
}

CrackTimingParams autoParams(double l0, double crackTime) {
  CrackTimingParams p = params(l0, 0);
  p.crackTime = crackTime;
  return p;
}

// Auto speed: a single impact's fronts reach the farthest point of the graph (here where the
// fronts from both ends of the triangle's far edge meet) exactly crackTime after the impact.
TEST(CrackTiming, AutoSpeedCracksTheGraphThroughInCrackTime) {
  const CrackGraph g = graphOf({{0, 0}, {40, 0}, {0, 30}}, {{0, 1}, {1, 2}, {0, 2}});
  CrackTiming t;
  ASSERT_TRUE(computeCrackTiming(g, {box(-5, -5, 45, 35)}, {impactAt({0, 0}, 0.5)}, 0,
                                 autoParams(10, 0.4), t)
                  .ok());
  EXPECT_NEAR(t.complete - t.start, 0.4, 1e-12);
  // Along the far edge the fronts meet (40 + 50 + 30) / 2 = 60 px out, 50 px past the burst.
  EXPECT_NEAR(t.speed, 50 / 0.4, 1e-9);
  expectConsistentArrivals(g, t);
}

// The same art at another size, or hit off the object, takes the same time at Auto.
TEST(CrackTiming, AutoTimingIsTheSameAtAnySizeAndForAnImpactOffTheObject) {
  const Built small = build(test::disc({100, 100}, 80), 200, 200, 40);
  const Built big = build(test::disc({200, 200}, 160), 400, 400, 40);
  CrackTiming ts, tb, off;
  ASSERT_TRUE(computeCrackTiming(small.cells.graph, small.islands, {impactAt({90, 110}, 0)}, 0,
                                 autoParams(5, 0.35), ts)
                  .ok());
  ASSERT_TRUE(computeCrackTiming(big.cells.graph, big.islands, {impactAt({180, 220}, 0)}, 0,
                                 autoParams(10, 0.35), tb)
                  .ok());
  ASSERT_TRUE(computeCrackTiming(small.cells.graph, small.islands, {impactAt({100, 195}, 0)}, 0,
                                 autoParams(5, 0.35), off)
                  .ok());
  EXPECT_EQ(off.impactIsland[0], -1);  // snapped from outside to the nearest vertex
  for (const CrackTiming* t : {&ts, &tb, &off}) EXPECT_NEAR(t->complete - t->start, 0.35, 1e-9);
  expectConsistentArrivals(small.cells.graph, off);
}

// A ring whose spokes the hole cuts apart: at Auto the cracks that jump on to the parts the
// impact's fronts cannot reach count too, and the whole ring cracks through in crackTime (it
// took three times as long when the speed was chosen from the impact's part alone).
TEST(CrackTiming, AutoTimingCountsThePartsReachedByJumps) {
  const Built b = build(test::ring({150, 150}, 90, 130), 300, 300, 30);
  CrackTiming t;
  ASSERT_TRUE(computeCrackTiming(b.cells.graph, b.islands, {impactAt({150, 260}, 0.2)}, 0,
                                 autoParams(10, 0.35), t)
                  .ok());
  int jumps = 0;
  for (const CrackSeed& s : t.seeds) jumps += s.from >= 0;
  EXPECT_GT(jumps, 0);
  EXPECT_NEAR(t.complete - t.start, 0.35, 1e-9);
  expectConsistentArrivals(b.cells.graph, t);
}

TEST(CrackTiming, ValidateNamesTheParameter) {
  CrackTimingParams p;
  p.speed = -1;
  EXPECT_NE(validate(p).message().find("Crack Speed"), std::string::npos);
  p.speed = 0;  // Auto
  EXPECT_TRUE(validate(p).ok());
  p.crackTime = 0;
  EXPECT_NE(validate(p).message().find("Crack Time"), std::string::npos);
  p = CrackTimingParams();
  p.backDelay = std::nan("");
  EXPECT_NE(validate(p).message().find("Back Half Delay"), std::string::npos);
  EXPECT_TRUE(validate(CrackTimingParams()).ok());
}

}  // namespace
}  // namespace crackfx
