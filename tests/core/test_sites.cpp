#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "cells/cover_field.h"
#include "crack_scenes.h"
#include "crackfx/cells.h"
#include "crackfx/contours.h"

namespace crackfx {
namespace {

std::vector<Polygon> islandsOf(const test::Shape& shape, int w, int h) {
  return traceContours(test::matteOf(shape, w, h), 1.0, defaultContourParams());
}

// Sites lie inside the island or at most a block (1/64 of the frame height) outside it.
bool withinABlock(const Polygon& island, Vec2 p, double frameHeight) {
  return contains(island, p) || distanceToBoundary(island, p) < frameHeight / 64;
}

// The sites' positions.
std::vector<Vec2> place(const std::vector<Polygon>& islands, double frameHeight, int layer,
                        const SiteParams& params, const std::vector<Vec2>& impacts) {
  return positionsOf(placeSites(islands, frameHeight, layer, params, impacts));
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
  const auto sites = place(islands, 300, 0, p, {});
  ASSERT_EQ(sites.size(), 300u);
  const double spacing = std::sqrt(area(islands[0]) / 300);
  double minNn = 1e9, meanNn = 0;
  for (std::size_t k = 0; k < sites.size(); ++k) {
    EXPECT_TRUE(withinABlock(islands[0], sites[k], 300));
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
  const auto a = place(islands, 200, 0, p, {});
  EXPECT_EQ(place(islands, 200, 0, p, {}), a);
  EXPECT_NE(place(islands, 200, 1, p, {}), a);
  p.seed = 2;
  const auto b = place(islands, 200, 0, p, {});
  // Another seed is another pattern, not the same one jittered: most sites move by more than a
  // tenth of the spacing.
  const double spacing = std::sqrt(area(islands[0]) / 50);
  int moved = 0;
  for (Vec2 s : b) {
    double nearest = 1e9;
    for (Vec2 t : a) nearest = std::min(nearest, distance(s, t));
    moved += nearest > 0.1 * spacing;
  }
  EXPECT_GT(moved, 25);
}

TEST(Sites, CentralGathersSitesAtTheImpact) {
  const auto islands = islandsOf(test::disc({150, 150}, 140), 300, 300);
  SiteParams p;
  p.count = 200;
  p.distribution = SiteDistribution::Central;
  p.falloff = 40;
  const Vec2 impact{100, 180};
  const auto sites = place(islands, 300, 0, p, {impact});
  ASSERT_EQ(sites.size(), 200u);
  auto nearImpact = [&](const std::vector<Vec2>& v) {
    int n = 0;
    for (Vec2 s : v) n += distance(s, impact) < 50 ? 1 : 0;
    return n;
  };
  // A disc of radius 50 is 13% of the object: an even spread puts ~26 of 200 sites there; the
  // density 2^(-d/40) puts ~21% of its mass there, and best-candidate spacing concentrates more.
  p.distribution = SiteDistribution::Even;
  const int even = nearImpact(place(islands, 300, 0, p, {impact}));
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
  const auto sites = place(islands, 120, 0, p, {});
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
  EXPECT_EQ(place(islands, 120, 0, p, {}).size(), 2u);  // each island has a cell
}

TEST(Sites, ThinSliverStillGetsItsSitesOrAtLeastOne) {
  Polygon sliver;
  sliver.outer = {{0, 0}, {400, 300}, {399, 301}};  // a needle across a big bounding box
  SiteParams p;
  p.count = 20;
  const auto sites = place({sliver}, 300, 0, p, {});
  ASSERT_GE(sites.size(), 1u);
  for (Vec2 s : sites) EXPECT_TRUE(contains(sliver, s));
}

// Sites of `shape` drawn on a frame `lines` tall (the shape given on a 300-line frame), in
// 300-line canonical pixels; `renderScale`: traced from a proxy matte of that scale.
std::vector<Vec2> sitesAt(const test::Shape& shape300, int lines, double renderScale,
                          const SiteParams& p, std::vector<Vec2> impacts300 = {}) {
  const double k = lines / 300.0;
  const test::Shape shape = [=](Vec2 q) { return shape300(q * (1 / k)); };
  const int w = int(std::lround(400 * k * renderScale)), h = int(std::lround(lines * renderScale));
  const auto islands =
      traceContours(test::matteOf(shape, w, h, renderScale), renderScale, defaultContourParams());
  for (Vec2& i : impacts300) i = i * k;
  SiteParams scaled = p;
  scaled.falloff *= k;  // a length
  std::vector<Vec2> sites = place(islands, lines, 0, scaled, impacts300);
  for (Vec2& s : sites) s = s * (1 / k);
  return sites;
}

// How many of `a` have no site of `b` within `tolerance`.
int unmatched(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double tolerance) {
  int n = 0;
  for (Vec2 s : a) {
    double nearest = 1e9;
    for (Vec2 t : b) nearest = std::min(nearest, distance(s, t));
    n += nearest > tolerance;
  }
  return n;
}

const test::Shape kVase =
    test::unite(test::ellipse({200, 130}, 90, 100),
                test::subtract(test::disc({200, 240}, 45), test::disc({200, 262}, 20)));

TEST(Sites, TheSameArtAtAnotherResolutionGetsTheSameSites) {
  SiteParams p;
  p.count = 60;
  const auto at300 = sitesAt(kVase, 300, 1.0, p);
  ASSERT_EQ(at300.size(), 60u);
  for (int lines : {600, 1080}) {
    const auto other = sitesAt(kVase, lines, 1.0, p);
    EXPECT_EQ(other.size(), at300.size()) << lines;
    EXPECT_EQ(unmatched(other, at300, 1e-6), 0) << lines << " lines";
  }
  // At 150 lines a block is 2.3 pixels: its covered share is only as good as the matte's
  // antialiasing, a few blocks flip, and the sites near them move (found: 5 of 60).
  EXPECT_LE(unmatched(sitesAt(kVase, 150, 1.0, p), at300, 1e-6), 8);
  p.distribution = SiteDistribution::Central;
  p.falloff = 40;
  const auto central = sitesAt(kVase, 300, 1.0, p, {{180, 150}});
  // Central: one flip of 60 found (the density's rounding between the two frames).
  EXPECT_LE(unmatched(sitesAt(kVase, 600, 1.0, p, {{180, 150}}), central, 1e-6), 2);
}

// Without a matte's cover the islands' own shares of the blocks make the cover field: a proxy's
// outline, traced from fewer pixels, moves its edge by a little, and the sites nearest it may
// change (found: 2 of 60 at 0.5, none at 0.25). With the matte's cover, as the effect places
// them, a proxy gets the same sites (ByTheMattesCoverAProxyGetsTheFullMattesSitesAndKeys).
TEST(Sites, AProxyRenderGetsTheFullRendersSites) {
  SiteParams p;
  p.count = 60;
  const auto full = sitesAt(kVase, 600, 1.0, p);
  for (double scale : {0.5, 0.25}) {
    EXPECT_LE(unmatched(sitesAt(kVase, 600, scale, p), full, 1e-6), 3) << "scale " << scale;
  }
}

// A matte's cover of the site grid is the exact mean of its pixels over each block: a block
// half covered reads one half, an empty one 0, and the same matte box-filtered by 2 (a proxy)
// gives the same covers, bit for bit, where blocks lie on pixel edges.
TEST(Sites, BlockCoverIsTheMattesMeanOverEachBlock) {
  Image matte(256, 128, 1);  // blocks of 2 pixels
  for (int y = 0; y < 128; ++y) {
    for (int x = 0; x < 256; ++x) matte.at(x, y)[0] = x % 4 == 0 ? 1.0f : (y < 64 ? 0.25f : 0.0f);
  }
  const BlockCover full = blockCover(matte);
  ASSERT_EQ(full.rows, kSiteBlocksPerFrameHeight);
  ASSERT_EQ(full.columns, 128);
  EXPECT_EQ(full.at(0, 0), 0.625f);  // columns 0 (1) and 1 (0.25), rows below the middle
  EXPECT_EQ(full.at(1, 40), 0.0f);   // columns 2 and 3, above it
  EXPECT_EQ(full.at(0, 40), 0.5f);   // columns 0 and 1 above it
  EXPECT_EQ(full.at(-1, 0), 0.0f);   // outside the frame
  EXPECT_EQ(full.at(128, 0), 0.0f);
  Image proxy(128, 64, 1);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 128; ++x) {
      float sum = 0;
      for (int k = 0; k < 4; ++k) sum += matte.at(2 * x + k % 2, 2 * y + k / 2)[0];
      proxy.at(x, y)[0] = sum / 4;
    }
  }
  EXPECT_EQ(blockCover(proxy).cover, full.cover);
}

// With the matte's covers, a proxy's sites are the full matte's, whatever the outline traced
// from fewer pixels: the vase at 600 lines and its proxies at 0.5 and 0.25, box-filtered.
TEST(Sites, ByTheMattesCoverAProxyGetsTheFullMattesSitesAndKeys) {
  const test::Shape shape = [](Vec2 q) { return kVase(q * 0.5); };
  const Image full = test::matteOf(shape, 800, 600);
  SiteParams p;
  p.count = 60;
  auto sitesOf = [&](const Image& matte, double scale) {
    const auto islands = traceContours(matte, scale, defaultContourParams());
    const BlockCover cover = blockCover(matte);
    return placeSites(islands, 600, 0, p, {}, &cover);
  };
  const std::vector<Site> reference = sitesOf(full, 1.0);
  ASSERT_EQ(reference.size(), 60u);
  for (int factor : {2, 4}) {
    Image small(800 / factor, 600 / factor, 1);
    for (int y = 0; y < small.height; ++y) {
      for (int x = 0; x < small.width; ++x) {
        double sum = 0;
        for (int dy = 0; dy < factor; ++dy) {
          for (int dx = 0; dx < factor; ++dx) sum += full.at(factor * x + dx, factor * y + dy)[0];
        }
        small.at(x, y)[0] = float(sum / (factor * factor));
      }
    }
    const std::vector<Site> proxy = sitesOf(small, 1.0 / factor);
    ASSERT_EQ(proxy.size(), reference.size()) << factor;
    for (std::size_t k = 0; k < proxy.size(); ++k) {
      EXPECT_EQ(proxy[k].key, reference[k].key) << factor;
      EXPECT_LT(distance(proxy[k].position, reference[k].position), 1e-9) << factor;
    }
  }
}

// The cover field of a half-covered frame (the left 40.3% of a 64-block-high frame): one half
// where the matte's edge runs, its contour along it, and a cover a little different moves the
// contour a little: by the change times the block, not by a block.
TEST(Sites, TheCoverFieldsEdgeRunsAlongTheMattesAndMovesWithItsCover) {
  const int lines = 640;  // blocks of 10 pixels
  const double edgeX = 0.403 * 640;
  Image matte(640, lines, 1);
  for (int y = 0; y < lines; ++y) {
    for (int x = 0; x < 640; ++x) {
      matte.at(x, y)[0] = float(std::clamp(edgeX - x, 0.0, 1.0));  // antialiased: exact cover
    }
  }
  BlockCover cover = blockCover(matte);
  const double block = double(lines) / kSiteBlocksPerFrameHeight;
  const detail::CoverField field(cover, block);
  EXPECT_NEAR(field.at({edgeX, 300}), 0.5, 0.1);
  EXPECT_EQ(field.at({100, 300}), 1.0);
  EXPECT_EQ(field.at({400, 300}), 0.0);
  auto edgeIsAt = [&](double x) {
    const std::vector<detail::Segment> edge = field.edge(0, 0, 63, 63);
    EXPECT_FALSE(edge.empty());
    for (const detail::Segment& s : edge) {
      for (Vec2 p : s) EXPECT_NEAR(p.x, x, 1e-9);
    }
  };
  // Between block centres the field is linear: its half level lies where the ramp of the
  // covers (one block wide) says, within a tenth of a block of the matte's edge.
  const int column = int(edgeX / block);  // the column the edge crosses
  const double crossing = cover.at(column, 10);
  const double left = (column - 0.5) * block, t = (1.0 - 0.5) / (1.0 - crossing);
  const double expected = crossing >= 0.5
                              ? (column + 0.5) * block + (crossing - 0.5) / crossing * block
                              : left + t * block;
  edgeIsAt(expected);
  EXPECT_NEAR(expected, edgeX, 0.1 * block);
  // The column's cover 0.05 lower (a binary matte drawn at another size): the edge moves by
  // less than a tenth of a block.
  for (int j = 0; j < cover.rows; ++j) {
    cover.cover[std::size_t(j) * cover.columns + column] -= 0.05f;
  }
  const std::vector<detail::Segment> moved = field.edge(0, 0, 63, 63);
  ASSERT_FALSE(moved.empty());
  for (const detail::Segment& s : moved) {
    for (Vec2 p : s) EXPECT_NEAR(p.x, expected, 0.1 * block);
  }
  // The nearest segment's distance from a place, on the segments' grid.
  Box2 box;
  box.extend({0, 0});
  box.extend({640, 640});
  detail::SegmentGrid grid(box, 20);
  EXPECT_EQ(grid.nearest({10, 10}), std::numeric_limits<double>::infinity());
  for (const detail::Segment& s : moved) grid.add(s);
  double x = 0;
  for (Vec2 p : moved.front()) x = p.x;
  EXPECT_NEAR(grid.nearest({100, 300}), x - 100, 1e-9);
  EXPECT_NEAR(grid.nearest({600, 300}), 600 - x, 1e-9);
}

TEST(Sites, ValidateRefusesZeroAndAbsurdCounts) {
  SiteParams p;
  p.count = 0;
  EXPECT_NE(validate(p).message().find("Cell Count is 0"), std::string::npos);
  p.count = kMaxSitesPerLayer;
  EXPECT_TRUE(validate(p).ok());
  p.count = kMaxSitesPerLayer + 1;
  const std::string tooMany = validate(p).message();
  EXPECT_NE(tooMany.find("Cell Count is " + std::to_string(kMaxSitesPerLayer + 1)),
            std::string::npos);
  EXPECT_NE(tooMany.find("at most " + std::to_string(kMaxSitesPerLayer)), std::string::npos);
  EXPECT_NE(tooMany.find("lower Cell Count"), std::string::npos);
  p.count = 40;
  p.falloff = std::nan("");
  EXPECT_FALSE(validate(p).ok());
  EXPECT_TRUE(validate(SiteParams()).ok());
}

}  // namespace
}  // namespace crackfx
