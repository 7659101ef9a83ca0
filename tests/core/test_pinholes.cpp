// A bad key's pinholes: holes in a matte smaller than Minimum Island Area are filled, so that
// the pieces (which the outline, dropping such holes, covers there) show no dot of what lies
// behind them; larger holes, holes open to the frame's edge and specks outside stay as given.
#include <gtest/gtest.h>

#include "crackfx/layers.h"
#include "layers/pinholes.h"
#include "scene/scene_keys.h"

namespace crackfx {
namespace {

constexpr int kW = 64, kH = 40;

// A box of full cover (columns 10..49, rows 8..31) with a one-pixel pinhole at (20, 20), a soft
// one at (30, 20) (0.1 with a rim of 0.6 on its sides), a hole of 6 x 6 pixels at (40..45,
// 12..17), a notch open to the box's edge at column 49 and a speck outside at (5, 5).
Image keyed() {
  Image m(kW, kH, 1);
  for (int y = 8; y < 32; ++y) {
    for (int x = 10; x < 50; ++x) m.at(x, y)[0] = 1.0f;
  }
  m.at(20, 20)[0] = 0.0f;
  m.at(30, 20)[0] = 0.1f;
  for (int x : {29, 31}) m.at(x, 20)[0] = 0.6f;
  for (int y : {19, 21}) m.at(30, y)[0] = 0.6f;
  for (int y = 12; y < 18; ++y) {
    for (int x = 40; x < 46; ++x) m.at(x, y)[0] = 0.0f;
  }
  for (int y = 24; y < 26; ++y) m.at(49, y)[0] = 0.0f;
  m.at(5, 5)[0] = 1.0f;
  return m;
}

// An opaque grey plate.
Image plate() {
  Image p(kW, kH, 4, 0.5f);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) p.at(x, y)[3] = 1.0f;
  }
  return p;
}

Layers build(const Image& front, double pinholeArea) {
  static const Image plate = crackfx::plate();
  LayerInputs in;
  in.plate = &plate;
  in.frontMatte = &front;
  in.outline.mode = OutlineMode::Off;
  in.pinholeArea = pinholeArea;
  Layers l;
  EXPECT_TRUE(buildLayers(in, l).ok());
  return l;
}

TEST(Pinholes, SmallerThanTheMinimumAreaAreFilledWithTheirRim) {
  const Layers l = build(keyed(), 25.0);
  const Image& m = l.matte[kFrontLayer];
  EXPECT_EQ(m.at(20, 20)[0], 1.0f);
  EXPECT_EQ(m.at(30, 20)[0], 1.0f);
  EXPECT_EQ(m.at(29, 20)[0], 1.0f);
  EXPECT_EQ(m.at(30, 21)[0], 1.0f);
  // The piece's colours there are the plate's, opaque: no dot of what lies behind.
  const float* texel = l.texel(kFrontLayer, 20, 20);
  ASSERT_NE(texel, nullptr);
  EXPECT_EQ(texel[3], 1.0f);
  EXPECT_EQ(l.texel(kFrontLayer, 30, 20)[3], 1.0f);
}

TEST(Pinholes, HolesAsLargeAsTheMinimumAreaOrOpenToTheEdgeAndSpecksStay) {
  const Layers l = build(keyed(), 25.0);
  const Image& m = l.matte[kFrontLayer];
  EXPECT_EQ(m.at(42, 14)[0], 0.0f);  // 36 pixels
  EXPECT_EQ(m.at(49, 24)[0], 0.0f);  // the notch
  EXPECT_EQ(m.at(5, 5)[0], 1.0f);    // the speck
  EXPECT_EQ(m.at(60, 35)[0], 0.0f);  // the background
}

TEST(Pinholes, FaintOnesInsideFullCoverAreFilledToo) {
  // A pinhole under a pixel wide, at a proxy scale: its pixels dip to 0.75, never to the
  // threshold; a dip of 0.9 across 6 x 6 pixels (36, as large as the area) stays.
  Image m = keyed();
  m.at(15, 25)[0] = 0.75f;
  m.at(16, 25)[0] = 0.9f;
  for (int y = 12; y < 18; ++y) {
    for (int x = 40; x < 46; ++x) m.at(x, y)[0] = 0.9f;
  }
  const Layers l = build(m, 25.0);
  EXPECT_EQ(l.matte[kFrontLayer].at(15, 25)[0], 1.0f);
  EXPECT_EQ(l.matte[kFrontLayer].at(16, 25)[0], 1.0f);
  EXPECT_EQ(l.matte[kFrontLayer].at(42, 14)[0], 0.9f);
  EXPECT_EQ(l.texel(kFrontLayer, 15, 25)[3], 1.0f);
}

TEST(Pinholes, AreKeptWhenTheAreaIsZero) {
  const Layers l = build(keyed(), 0.0);
  EXPECT_EQ(l.matte[kFrontLayer].at(20, 20)[0], 0.0f);
  EXPECT_EQ(l.matte[kFrontLayer].at(30, 20)[0], 0.1f);
}

TEST(Pinholes, TheAreaIsInCanonicalPixels) {
  // 25 canonical square pixels: 6.25 image pixels at render scale 0.5 (the 36-pixel hole
  // stays), 100 at scale 2 (it is filled).
  const Image plate(kW, kH, 4, 0.5f), front = keyed();
  LayerInputs in;
  in.plate = &plate;
  in.frontMatte = &front;
  in.outline.mode = OutlineMode::Off;
  in.pinholeArea = 25.0;
  in.withTextures = false;
  for (double scale : {0.5, 2.0}) {
    in.scale = scale;
    Layers l;
    ASSERT_TRUE(buildLayers(in, l).ok());
    EXPECT_EQ(l.matte[kFrontLayer].at(20, 20)[0], 1.0f) << scale;
    EXPECT_EQ(l.matte[kFrontLayer].at(42, 14)[0], scale > 1 ? 1.0f : 0.0f) << scale;
  }
  Image m = keyed();
  EXPECT_EQ(detail::fillPinholes(m, 0.5f, 37.0), 3);  // the two pinholes and the 6 x 6 hole
}

TEST(Pinholes, TheMattesKeyFollowsTheMinimumAreaAndTheThreshold) {
  const Image plate(kW, kH, 4, 0.5f), front = keyed();
  EffectInputs in;
  in.source = &plate;
  in.frontMatte = &front;
  EffectParams p = defaultEffectParams(kW, kH);
  const std::uint64_t base = scene::mattesKeyOf(in, scene::matteParamsOf(p), 1);
  EffectParams area = p;
  area.contours.minArea += 1;
  EffectParams threshold = p;
  threshold.contours.threshold = 0.3;
  EXPECT_NE(scene::mattesKeyOf(in, scene::matteParamsOf(area), 1), base);
  EXPECT_NE(scene::mattesKeyOf(in, scene::matteParamsOf(threshold), 1), base);
}

}  // namespace
}  // namespace crackfx
