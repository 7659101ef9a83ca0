// The same art at 512 and 1024 lines, and in proxies of the 1024 render (its mattes box-filtered
// by 2 and 4), gets the same cells: the same sites, scaled, under the same keys (so the same
// piece ids), and a crack phase within a frame of the same length, on plates of tests/art with
// soft mattes, two islands, a hole in a hole and light ink. A hard (binary) matte drawn at two
// sizes is two different mattes (see sites_agreement --why): only the sites near its edges may
// change.
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "plates.h"
#include "site_layouts.h"

namespace crackfx::layouts {
namespace {

struct Layout {
  std::array<LayerLayout, 2> layers;
  double phase = 0;  // seconds, first crack to release
};

Layout layoutAt(const Drawing& d, double scale) {
  Layout out;
  EXPECT_TRUE(layoutOf(d, scale, out.layers, out.phase));
  return out;
}

// Every site of `a` is a site of `reference` with the same key, and none is missing.
void expectSameCells(const Layout& a, const Layout& reference, const std::string& what) {
  for (int l = 0; l < 2; ++l) {
    const Agreement g = compare(a.layers[std::size_t(l)], reference.layers[std::size_t(l)]);
    EXPECT_EQ(g.count, g.referenceCount) << what << " layer " << l;
    EXPECT_EQ(g.sites, 1.0) << what << " layer " << l;
    EXPECT_EQ(g.area, 1.0) << what << " layer " << l;
    EXPECT_EQ(g.ids, 1.0) << what << " layer " << l;
  }
  // The same crack graph cracks through in the same time, to a frame at 24 fps.
  EXPECT_NEAR(a.phase, reference.phase, 1.0 / 24) << what;
}

TEST(SitesAgreement, TheSameArtAtAnyResolutionAndProxyGetsTheSameCells) {
  for (const char* plate : {"pair", "rings", "snowman"}) {
    Drawing at1024, at512;
    ASSERT_TRUE(artAt(plate, 1024, at1024));
    ASSERT_TRUE(artAt(plate, 512, at512));
    const Layout reference = layoutAt(at1024, 1.0);
    expectSameCells(layoutAt(at512, 1.0), reference, std::string(plate) + " drawn at 512");
    expectSameCells(layoutAt(boxDownscaled(at1024, 2), 0.5), reference,
                    std::string(plate) + " proxy 1/2");
    expectSameCells(layoutAt(boxDownscaled(at1024, 4), 0.25), reference,
                    std::string(plate) + " proxy 1/4");
  }
}

// Hard (binary) mattes drawn at two sizes are two mattes, up to a pixel apart along their
// edges. The sites are the inside ones of disks laid over the island and its surroundings alike,
// so only the candidates an edge a little elsewhere puts on its other side change, and the sites
// near them: on every hard plate of tests/art, each layer, at least 90% of the sites and 85% of
// the object's cells the same, 98% of the sites over all of them (found at 512 and 1024 lines:
// 0.985 over all, the least 0.900, plank back, 3 of its 30 sites; the dice front 0.927, its
// three dice given 13, 14, 13 of the 40 sites at one size and 14, 13, 13 at the other; at 540
// and 1080: 0.985, the least 0.900, broom front, and 0.903, dice back). Before, with a block in
// or out by its cover: 0.974 and 0.955 over all, the broom 0.875 and 0.65, a block that flipped
// moving the sites around it, at 540 lines the whole column of 48 blocks its handle's edge runs
// down).
void expectHardMattesAgree(int large, int small) {
  int layers = 0;
  double sum = 0;
  for (const std::string& name : art::plateNames()) {
    art::Plate plate;
    ASSERT_TRUE(art::makePlate(name, &plate));
    if (plate.matte != "hard") continue;
    Drawing big, other;
    ASSERT_TRUE(artAt(name, large, big));
    ASSERT_TRUE(artAt(name, small, other));
    const Layout reference = layoutAt(big, 1.0), at = layoutAt(other, 1.0);
    for (int l = 0; l < 2; ++l) {
      const Agreement g = compare(at.layers[std::size_t(l)], reference.layers[std::size_t(l)]);
      const std::string what = name + " at " + std::to_string(small) + " and " +
                               std::to_string(large) + " layer " + std::to_string(l);
      EXPECT_EQ(g.count, g.referenceCount) << what;
      EXPECT_GE(g.sites, 0.9) << what;
      EXPECT_GE(g.area, 0.85) << what;
      sum += g.sites;
      ++layers;
    }
  }
  EXPECT_GE(layers, 20);  // the plates of tests/art with hard mattes, two layers each
  EXPECT_GE(sum / layers, 0.98) << "the share of the same sites over every hard plate";
}

TEST(SitesAgreement, HardMattesAt512And1024GetTheSameCellsButNearTheirEdges) {
  expectHardMattesAgree(1024, 512);
}

TEST(SitesAgreement, HardMattesAt540And1080GetTheSameCellsButNearTheirEdges) {
  expectHardMattesAgree(1080, 540);
}

// The measure sees a difference: another seed on one layer is other cells.
TEST(SitesAgreement, AnotherSeedIsOtherCells) {
  Drawing d;
  ASSERT_TRUE(artAt("pair", 512, d));
  const Layout reference = layoutAt(d, 1.0);
  d.sites[0].seed += 1;
  const Layout other = layoutAt(d, 1.0);
  const Agreement front = compare(other.layers[0], reference.layers[0]);
  EXPECT_LT(front.sites, 0.5);
  EXPECT_LT(front.ids, 0.5);
  const Agreement back = compare(other.layers[1], reference.layers[1]);
  EXPECT_EQ(back.sites, 1.0);
}

}  // namespace
}  // namespace crackfx::layouts
