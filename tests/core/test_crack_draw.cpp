#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "crack_scenes.h"
#include "crackfx/cells.h"
#include "crackfx/contours.h"
#include "crackfx/crack_draw.h"

namespace crackfx {
namespace {

struct Cracked {
  std::vector<Polygon> islands;
  LayerCells cells;
  CrackTiming timing;
  std::vector<CrackPath> paths;
  CrackDrawParams style;
};

// A disc of radius 80 (canonical) cracking from near its centre from t = 0.1 at 400 px/s.
Cracked disc() {
  Cracked c;
  c.islands = traceContours(test::matteOf(test::disc({100, 100}, 80), 200, 200), 1.0,
                            defaultContourParams());
  SiteParams sp;
  sp.count = 30;
  EXPECT_TRUE(buildCells(c.islands, placeSites(c.islands, 200, 0, sp, {}), 0, 0, c.cells).ok());
  ImpactPoint i;
  i.enabled = true;
  i.position = {105, 95};
  i.startTime = 0.1;
  CrackTimingParams tp;
  tp.initialLength = 10;
  tp.speed = 400;
  EXPECT_TRUE(computeCrackTiming(c.cells.graph, c.islands, {i}, 0, tp, c.timing).ok());
  c.style = defaultCrackDrawParams();
  c.style.width0 = 1.5;
  c.style.widthSpeed = 8;
  c.style.widthMax = 4;
  c.style.zigAmplitude = 2;
  c.style.zigWavelength = 10;
  c.paths = buildCrackPaths(c.cells.graph, c.style, 0);
  return c;
}

Image coverageAt(const Cracked& c, double t, double scale, const PixelRect& window) {
  Image cov;
  rasterizeCracks(c.cells.graph, c.paths, c.timing, c.style, t, scale, window, cov);
  return cov;
}

double total(const Image& img) {
  double s = 0;
  for (float v : img.pixels) s += v;
  return s;
}

TEST(CrackDraw, PathsZigAlongTheirEdgeAndEndExactlyAtTheNodes) {
  const Cracked c = disc();
  ASSERT_EQ(c.paths.size(), c.cells.graph.edges.size());
  bool anyZig = false;
  for (const CrackPath& p : c.paths) {
    const CrackEdge& e = c.cells.graph.edges[p.edge];
    const Vec2 a = c.cells.graph.nodes[e.a].position, b = c.cells.graph.nodes[e.b].position;
    EXPECT_EQ(p.points.front(), a);  // bit for bit: paths of neighbouring edges join
    EXPECT_EQ(p.points.back(), b);
    EXPECT_EQ(p.along.front(), 0.0);
    EXPECT_EQ(p.along.back(), e.length);
    const Vec2 dir = (b - a) * (1.0 / e.length);
    for (std::size_t k = 0; k < p.points.size(); ++k) {
      if (k > 0) {
        EXPECT_GT(p.along[k], p.along[k - 1]);
      }
      const double off = std::fabs(cross(dir, p.points[k] - a));
      EXPECT_LE(off, c.style.zigAmplitude + 1e-9);
      anyZig = anyZig || off > 0.5;
    }
  }
  EXPECT_TRUE(anyZig);
  EXPECT_EQ(buildCrackPaths(c.cells.graph, c.style, 0)[3].points, c.paths[3].points);
  CrackDrawParams other = c.style;
  other.seed = 9;
  bool differs = false;
  const auto o = buildCrackPaths(c.cells.graph, other, 0);
  for (std::size_t k = 0; k < o.size(); ++k) differs = differs || o[k].points != c.paths[k].points;
  EXPECT_TRUE(differs);
}

TEST(CrackDraw, NoInkBeforeTheStartAndCoverageNeverDecreases) {
  const Cracked c = disc();
  const PixelRect w{0, 0, 200, 200};
  EXPECT_EQ(total(coverageAt(c, 0.099, 1.0, w)), 0.0);
  EXPECT_EQ(total(coverageAt(c, 0.1, 1.0, w)), 0.0);  // age 0: the tip has no width yet
  Image previous = coverageAt(c, 0.1, 1.0, w);
  double previousTotal = 0;
  for (double t : {0.11, 0.15, 0.2, 0.3, 0.5, 0.8, 2.0}) {
    const Image cov = coverageAt(c, t, 1.0, w);
    for (std::size_t i = 0; i < cov.pixels.size(); ++i) {
      ASSERT_GE(cov.pixels[i], previous.pixels[i]) << "t=" << t << " pixel " << i;
      ASSERT_LE(cov.pixels[i], 1.0f);
    }
    if (t <= 0.3) {  // still growing and widening
      EXPECT_GT(total(cov), previousTotal) << t;
    }
    previousTotal = total(cov);
    previous = cov;
  }
  // Fully cracked and widened: ink along every edge, about width x length in all.
  double length = 0;
  for (const CrackEdge& e : c.cells.graph.edges) length += e.length;
  EXPECT_NEAR(previousTotal, 4.0 * length, 0.25 * 4.0 * length);
}

// From inkSettledAt on the ink is the same at every time, to the bit; just before, it is not.
TEST(CrackDraw, InkIsTheSameAtEveryTimeFromItsSettlingTime) {
  const Cracked c = disc();
  const PixelRect w{0, 0, 200, 200};
  const double settled = inkSettledAt(c.timing, c.style);
  ASSERT_LT(settled, kNever);
  EXPECT_GT(settled, c.timing.complete);
  // (4 - 1.5) / 8 = 0.3125 s of widening, more than the tip taper's 10 / 400 s.
  EXPECT_NEAR(settled, c.timing.complete + 0.3125, 0.001);
  const Image at = coverageAt(c, settled, 1.0, w);
  for (double later : {settled + 1e-3, settled + 0.5, settled + 60.0}) {
    const Image cov = coverageAt(c, later, 1.0, w);
    EXPECT_EQ(std::memcmp(cov.pixels.data(), at.pixels.data(), at.pixels.size() * 4), 0) << later;
  }
  const Image before = coverageAt(c, c.timing.complete + 0.2, 1.0, w);
  EXPECT_NE(std::memcmp(before.pixels.data(), at.pixels.data(), at.pixels.size() * 4), 0);
  // Without widening or taper only the cracks' completion counts; a layer that never cracks
  // through never settles.
  CrackDrawParams fixed = c.style;
  fixed.widthSpeed = 0;
  fixed.tipTaper = 0;
  EXPECT_NEAR(inkSettledAt(c.timing, fixed), c.timing.complete, 1e-5);
  CrackTiming never = c.timing;
  never.complete = kNever;
  EXPECT_EQ(inkSettledAt(never, c.style), kNever);
}

TEST(CrackDraw, WindowsAndTilesAgreeBitForBit) {
  const Cracked c = disc();
  const Image whole = coverageAt(c, 0.3, 1.0, {0, 0, 200, 200});
  for (const PixelRect& tile : {PixelRect{0, 0, 67, 131}, PixelRect{67, 0, 200, 131},
                                PixelRect{0, 131, 113, 200}, PixelRect{113, 131, 200, 200}}) {
    const Image part = coverageAt(c, 0.3, 1.0, tile);
    for (int y = tile.y1; y < tile.y2; ++y) {
      for (int x = tile.x1; x < tile.x2; ++x) {
        ASSERT_EQ(part.at(x - tile.x1, y - tile.y1)[0], whole.at(x, y)[0]) << x << "," << y;
      }
    }
  }
}

TEST(CrackDraw, HalfScaleLooksLikeTheFullFrameDownsampled) {
  const Cracked c = disc();
  const Image full = coverageAt(c, 0.35, 1.0, {0, 0, 200, 200});
  const Image half = coverageAt(c, 0.35, 0.5, {0, 0, 100, 100});
  double diff = 0, mass = 0;
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 100; ++x) {
      const double down = 0.25 * (full.at(2 * x, 2 * y)[0] + full.at(2 * x + 1, 2 * y)[0] +
                                  full.at(2 * x, 2 * y + 1)[0] + full.at(2 * x + 1, 2 * y + 1)[0]);
      diff += std::fabs(down - half.at(x, y)[0]);
      mass += down;
    }
  }
  // Loose: the same ink in the same places (a box-filtered line is not exactly the mean of four
  // box-filtered half-pixels along diagonals).
  EXPECT_NEAR(total(half) * 4, total(full), 0.1 * total(full));
  EXPECT_LT(diff, 0.2 * mass);
}

TEST(CrackDraw, AnOldStraightCrackIsASolidAntialiasedBand) {
  for (Vec2 b : {Vec2{90, 31}, Vec2{70, 85}, Vec2{12.5, 90}, Vec2{88, 88}}) {
    CrackGraph g;
    g.nodes = {{{10.25, 10.5}, true, 0}, {b, true, 0}};
    g.edges.push_back({0, 1, distance(g.nodes[0].position, b), -1, -1});
    g.adjacency = {{0}, {0}};
    ImpactPoint i;
    i.enabled = true;
    i.position = {10, 10};
    CrackTiming timing;
    ASSERT_TRUE(computeCrackTiming(g, {Polygon{{{0, 0}, {100, 0}, {100, 100}, {0, 100}}, {}}}, {i},
                                   0, CrackTimingParams(), timing)
                    .ok());
    CrackDrawParams style;
    style.zigAmplitude = 0;
    style.widthMax = 4;
    const auto paths = buildCrackPaths(g, style, 0);
    Image cov;
    rasterizeCracks(g, paths, timing, style, 100.0, 1.0, {0, 0, 100, 100}, cov);
    for (int y = 0; y < 100; ++y) {
      for (int x = 0; x < 100; ++x) {
        const Vec2 c{x + 0.5, y + 0.5}, a = g.nodes[0].position;
        const Vec2 d = b - a;
        const double l = std::clamp(dot(c - a, d) / dot(d, d), 0.0, 1.0);
        const double dist = distance(c, a + d * l);
        const float expected = dist < 1.5 ? 1.0f : dist > 2.5 ? 0.0f : cov.at(x, y)[0];
        ASSERT_EQ(cov.at(x, y)[0], expected) << x << "," << y << " at " << dist;
      }
    }
  }
}

TEST(CrackDraw, WidthGrowsWithAgeClampsAndTapersAtTheTip) {
  CrackDrawParams s = defaultCrackDrawParams();
  s.width0 = 2;
  s.widthSpeed = 10;
  s.widthMax = 5;
  s.tipTaper = 10;
  EXPECT_EQ(crackWidth(s, -0.1, 100), 0.0);
  EXPECT_EQ(crackWidth(s, 0.0, 100), 0.0);
  EXPECT_NEAR(crackWidth(s, 0.05, 100), 0.5 * (2 + 0.5), 1e-12);  // 5 px behind the tip
  EXPECT_NEAR(crackWidth(s, 0.2, 100), 4.0, 1e-12);
  EXPECT_NEAR(crackWidth(s, 5.0, 100), 5.0, 1e-12);
}

TEST(CrackDraw, ValidateNamesTheParameter) {
  CrackDrawParams s;
  s.opacity = 2;
  EXPECT_NE(validate(s).message().find("Ink Opacity"), std::string::npos);
  s = CrackDrawParams();
  s.zigWavelength = std::nan("");
  EXPECT_NE(validate(s).message().find("Zigzag Spacing"), std::string::npos);
  s = CrackDrawParams();
  s.ink[1] = std::nanf("");
  EXPECT_NE(validate(s).message().find("Ink Colour"), std::string::npos);
  EXPECT_TRUE(validate(CrackDrawParams()).ok());
}

}  // namespace
}  // namespace crackfx
