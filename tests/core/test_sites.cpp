#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "crack_scenes.h"
#include "crackfx/cells.h"
#include "crackfx/contours.h"

namespace crackfx {
namespace {

std::vector<Polygon> islandsOf(const test::Shape& shape, int w, int h) {
  return traceContours(test::matteOf(shape, w, h), 1.0, defaultContourParams());
}

double nearestNeighbour(const std::vector<Vec2>& sites, std::size_t k) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < sites.size(); ++j) {
    if (j != k) best = std::min(best, distance(sites[k], sites[j]));
  }
  return best;
}

TEST(Sites, EvenGivesTheCountInsideWithBlueNoiseSpacing) {
  const auto islands = islandsOf(test::disc({150, 150}, 120), 300, 300);
  SiteParams p;
  p.count = 300;
  const auto sites = placeSites(islands, 0, p, {});
  ASSERT_EQ(sites.size(), 300u);
  const double spacing = std::sqrt(area(islands[0]) / 300);
  double minNn = 1e9, meanNn = 0;
  for (std::size_t k = 0; k < sites.size(); ++k) {
    EXPECT_TRUE(contains(islands[0], sites[k]));
    const double nn = nearestNeighbour(sites, k);
    minNn = std::min(minNn, nn);
    meanNn += nn / sites.size();
  }
  // White noise would give a mean nearest neighbour of 0.5 spacing and minima near 0.
  EXPECT_GT(meanNn, 0.75 * spacing);
  EXPECT_GT(minNn, 0.35 * spacing);
}

TEST(Sites, KeyedBySeedAndLayerAndReproducible) {
  const auto islands = islandsOf(test::disc({100, 100}, 80), 200, 200);
  SiteParams p;
  p.count = 50;
  const auto a = placeSites(islands, 0, p, {});
  EXPECT_EQ(placeSites(islands, 0, p, {}), a);
  EXPECT_NE(placeSites(islands, 1, p, {}), a);
  p.seed = 2;
  EXPECT_NE(placeSites(islands, 0, p, {}), a);
}

TEST(Sites, CentralGathersSitesAtTheImpact) {
  const auto islands = islandsOf(test::disc({150, 150}, 140), 300, 300);
  SiteParams p;
  p.count = 200;
  p.distribution = SiteDistribution::Central;
  p.falloff = 40;
  const Vec2 impact{100, 180};
  const auto sites = placeSites(islands, 0, p, {impact});
  ASSERT_EQ(sites.size(), 200u);
  auto nearImpact = [&](const std::vector<Vec2>& v) {
    int n = 0;
    for (Vec2 s : v) n += distance(s, impact) < 50 ? 1 : 0;
    return n;
  };
  // A disc of radius 50 is 13% of the object: an even spread puts ~26 of 200 sites there; the
  // density 2^(-d/40) puts ~21% of its mass there, and best-candidate spacing concentrates more.
  p.distribution = SiteDistribution::Even;
  const int even = nearImpact(placeSites(islands, 0, p, {impact}));
  EXPECT_NEAR(even, 26, 6);
  EXPECT_GT(nearImpact(sites), 2 * even);
  // Still a minimum spacing: no two sites on top of each other.
  for (std::size_t k = 0; k < sites.size(); ++k) EXPECT_GT(nearestNeighbour(sites, k), 1.0);
}

TEST(Sites, IslandsShareTheCountByAreaWithAtLeastOneEach) {
  const auto shape = test::unite(test::disc({60, 60}, 50), test::disc({160, 60}, 10));
  const auto islands = islandsOf(shape, 200, 120);
  ASSERT_EQ(islands.size(), 2u);
  SiteParams p;
  p.count = 40;
  const auto sites = placeSites(islands, 0, p, {});
  int inBig = 0, inSmall = 0;
  for (Vec2 s : sites) {
    inBig +=
        contains(islands[1].outer.size() > islands[0].outer.size() ? islands[1] : islands[0], s);
    inSmall += distance(s, {160, 60}) < 10.5;
  }
  EXPECT_EQ(sites.size(), 40u);
  EXPECT_EQ(inSmall, 2);  // 100/2600 of the area: 1.5 sites, rounded by largest remainder
  EXPECT_EQ(inBig + inSmall, 40);
  p.count = 1;
  EXPECT_EQ(placeSites(islands, 0, p, {}).size(), 2u);  // each island has a cell
}

TEST(Sites, ThinSliverStillGetsItsSitesOrAtLeastOne) {
  Polygon sliver;
  sliver.outer = {{0, 0}, {400, 300}, {399, 301}};  // a needle across a big bounding box
  SiteParams p;
  p.count = 20;
  const auto sites = placeSites({sliver}, 0, p, {});
  ASSERT_GE(sites.size(), 1u);
  for (Vec2 s : sites) EXPECT_TRUE(contains(sliver, s));
}

TEST(Sites, ValidateRefusesZeroAndAbsurdCounts) {
  SiteParams p;
  p.count = 0;
  EXPECT_NE(validate(p).message().find("Cell Count is 0"), std::string::npos);
  p.count = 100000;
  EXPECT_NE(validate(p).message().find("at most 5000"), std::string::npos);
  p.count = 40;
  p.falloff = std::nan("");
  EXPECT_FALSE(validate(p).ok());
  EXPECT_TRUE(validate(SiteParams()).ok());
}

}  // namespace
}  // namespace crackfx
