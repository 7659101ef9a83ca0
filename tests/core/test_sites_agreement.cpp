// The same art at 512 and 1024 lines, and in proxies of the 1024 render (its mattes box-filtered
// by 2 and 4), gets the same cells: the same sites, scaled, under the same keys (so the same
// piece ids), and a crack phase within a frame of the same length, on plates of tests/art with
// soft mattes, two islands, a hole in a hole and light ink. A hard (binary) matte drawn at two
// sizes is two different mattes (see sites_agreement --why): the blocks its edges cross near
// their middle flip, and only the sites near them may change.
#include <gtest/gtest.h>

#include <array>
#include <string>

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

// Hard mattes at 512 and 1024 lines: the same cells where no block flips (a thin letter, a long
// plank), and where blocks flip (the mug: a row along a straight edge) the sites near them only,
// at most 1 of 10 (found: 1 of 40 front, 3 of 30 back, 0.96 and 0.88 of the area in the same
// cell; a selection in one global order moved 29 of 40 and 24 of 30).
TEST(SitesAgreement, HardMattesAtTwoSizesChangeOnlyTheSitesNearTheBlocksThatFlip) {
  struct Expected {
    const char* plate;
    double sites, area;  // the least shares of the same sites and the same cells, each layer
  };
  for (const Expected e :
       {Expected{"letter", 1.0, 1.0}, Expected{"plank", 1.0, 1.0}, Expected{"mug", 0.9, 0.85}}) {
    Drawing at1024, at512;
    ASSERT_TRUE(artAt(e.plate, 1024, at1024));
    ASSERT_TRUE(artAt(e.plate, 512, at512));
    const Layout reference = layoutAt(at1024, 1.0), other = layoutAt(at512, 1.0);
    for (int l = 0; l < 2; ++l) {
      const Agreement g = compare(other.layers[std::size_t(l)], reference.layers[std::size_t(l)]);
      EXPECT_EQ(g.count, g.referenceCount) << e.plate << " layer " << l;
      EXPECT_GE(g.sites, e.sites) << e.plate << " layer " << l;
      EXPECT_GE(g.area, e.area) << e.plate << " layer " << l;
    }
  }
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
