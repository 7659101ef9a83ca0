// The same art at 512 and 1024 lines, and in proxies of the 1024 render (its mattes box-filtered
// by 2 and 4), gets the same cells: the same sites, scaled, under the same keys (so the same
// piece ids), and a crack phase within a frame of the same length, on plates of tests/art with
// soft mattes (a hard matte drawn at two sizes is two
// different mattes: see sites_agreement --why), two islands, a hole in a hole and light ink.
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
