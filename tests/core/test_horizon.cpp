// Horizon From Plate (camera/horizon_find.h, effect/plate_horizon.h): the horizon painted in
// the plate, found only where a sky meets the ground; and the plates of tests/art at the
// effect's defaults: a painted horizon found at 512 and 1024 lines alike, and a banner hung
// high in the frame falling to a floor below it instead of being refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "camera/horizon_find.h"
#include "crackfx/effect.h"
#include "effect/plate_horizon.h"
#include "scene/scene.h"
#include "site_layouts.h"

namespace crackfx {
namespace {

using detail::findPaintedHorizon;
using detail::HorizonSearch;

double linear(double srgb) {
  return srgb <= 0.04045 ? srgb / 12.92 : std::pow((srgb + 0.055) / 1.055, 2.4);
}

struct Colour {
  double r, g, b;  // sRGB
};
const Colour kSky{0.69, 0.86, 0.95}, kPaleSky{0.80, 0.92, 0.98}, kGrass{0.57, 0.75, 0.41};
const Colour kWall{0.91, 0.87, 0.80}, kFloor{0.72, 0.62, 0.48};

void put(Image& plate, int x, int y, const double rgb[3]) {
  float* px = plate.at(x, y);
  for (int k = 0; k < 3; ++k) px[k] = float(rgb[k]);
  px[3] = 1.0f;
}

// A band of the background: `colour` from `from` frame heights up to the band above it.
struct Band {
  double from;
  Colour colour;
};

// A 16:9 plate `height` lines high of `bands` (top one first, the last from 0), each pixel
// the mean of the bands over it (antialiased edges); a red disc in the middle and its matte.
struct Painted {
  Image plate, matte;
};
Painted paint(int height, const std::vector<Band>& bands) {
  const int width = int(std::lround(height * 16.0 / 9.0));
  Painted p{Image(width, height, 4), Image(width, height, 1)};
  const double cx = 0.5 * width, cy = 0.3 * height, r = 0.2 * height;
  for (int y = 0; y < height; ++y) {
    double rgb[3] = {0, 0, 0};
    double top = 1.0;
    for (const Band& b : bands) {
      const double share =
          std::max(0.0, std::min(top * height, y + 1.0) - std::max(b.from * height, double(y)));
      const double c[3] = {linear(b.colour.r), linear(b.colour.g), linear(b.colour.b)};
      for (int k = 0; k < 3; ++k) rgb[k] += std::min(share, 1.0) * c[k];
      top = b.from;
    }
    for (int x = 0; x < width; ++x) {
      if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) < r) {
        const double red[3] = {0.6, 0.08, 0.03};
        put(p.plate, x, y, red);
        p.matte.at(x, y)[0] = 1.0f;
      } else {
        put(p.plate, x, y, rgb);
      }
    }
  }
  return p;
}
Painted paint(int height, double edge, Colour above, Colour below) {
  return paint(height, {{edge, above}, {0.0, below}});
}

std::optional<double> found(const Painted& p, double floorShare = 0.1, int threads = 1) {
  HorizonSearch s;
  s.plate = &p.plate;
  s.masks = {&p.matte};
  s.floorRow = floorShare * p.plate.height;
  s.threads = threads;
  const std::optional<double> row = findPaintedHorizon(s);
  if (!row) return row;
  return *row / p.plate.height;  // frame heights
}

TEST(HorizonFromPlate, ASkyOverGroundIsFoundAtItsHeightAtAnyResolution) {
  for (double edge : {0.35, 0.5, 0.25}) {
    for (int height : {270, 512, 1024}) {
      const std::optional<double> h = found(paint(height, edge, kSky, kGrass));
      ASSERT_TRUE(h.has_value()) << edge << " at " << height;
      EXPECT_NEAR(*h, edge, 1e-9) << height;
    }
  }
  // Between two steps of the rounding, the antialiased row places it.
  const std::optional<double> between = found(paint(1024, 0.3512, kSky, kGrass));
  ASSERT_TRUE(between.has_value());
  EXPECT_NEAR(*between, 0.35, 1e-9);
}

TEST(HorizonFromPlate, TheSameForAnyThreadCount) {
  const Painted p = paint(300, 0.41, kSky, kGrass);
  EXPECT_EQ(found(p, 0.1, 1), found(p, 0.1, 3));
}

TEST(HorizonFromPlate, AWallOverAFloorIsNoHorizon) {
  EXPECT_FALSE(found(paint(512, 0.35, kWall, kFloor)).has_value());
  // A grey sky, a sunset sky: not blue, no horizon either.
  EXPECT_FALSE(found(paint(512, 0.35, {0.8, 0.8, 0.8}, kGrass)).has_value());
  EXPECT_FALSE(found(paint(512, 0.35, {0.98, 0.7, 0.45}, kGrass)).has_value());
}

TEST(HorizonFromPlate, AnEdgeBelowTheFloorLineIsNotTheHorizon) {
  EXPECT_TRUE(found(paint(512, 0.35, kSky, kGrass), 0.3).has_value());
  EXPECT_FALSE(found(paint(512, 0.35, kSky, kGrass), 0.36).has_value());
}

TEST(HorizonFromPlate, AnEdgeWithinTheSkyIsNoHorizon) {
  // A pale band of sky along the horizon, the horizon itself hidden by hills: the band's top
  // edge is not the horizon. A sea under the sky is darker: its edge is.
  EXPECT_FALSE(found(paint(512, 0.40, kSky, kPaleSky)).has_value());
  const std::optional<double> sea = found(paint(512, 0.45, kSky, {0.25, 0.56, 0.75}));
  ASSERT_TRUE(sea.has_value());
  EXPECT_NEAR(*sea, 0.45, 1e-9);
}

TEST(HorizonFromPlate, ASkyPaintedInBandsGivesItsLowestEdge) {
  // A pale band of sky over the horizon: its top edge is between two blues, not the horizon.
  const std::optional<double> h =
      found(paint(512, {{0.40, kSky}, {0.30, kPaleSky}, {0.0, kGrass}}));
  ASSERT_TRUE(h.has_value());
  EXPECT_NEAR(*h, 0.30, 1e-9);
  // Far fields between the sky and the ground: the sky meets them, higher up.
  const std::optional<double> fields =
      found(paint(512, {{0.45, kSky}, {0.40, kGrass}, {0.0, kFloor}}));
  ASSERT_TRUE(fields.has_value());
  EXPECT_NEAR(*fields, 0.45, 1e-9);
}

TEST(HorizonFromPlate, AnEdgeSeenOnOneSideOfTheFrameOnlyIsNoHorizon) {
  Painted p = paint(256, 0.35, kSky, kGrass);
  const int w = p.plate.width;
  for (int y = 0; y < int(0.8 * p.plate.height); ++y) {
    for (int x = 0; x < int(0.7 * w); ++x) p.matte.at(x, y)[0] = 1.0f;  // hides the left
  }
  EXPECT_FALSE(found(p).has_value());
}

// The plates of tests/art through the effect's scene, at its defaults.
struct ArtFrame {
  layouts::Drawing art;
  EffectParams params;
  EffectInputs inputs() const {
    EffectInputs in;
    in.source = &art.plate;
    in.frontMatte = &art.front;
    in.backMatte = &art.back;
    if (!art.shadow.empty()) in.shadowMatte = &art.shadow;
    return in;
  }
};

ArtFrame artFrame(const std::string& name, int height) {
  ArtFrame f;
  EXPECT_TRUE(layouts::artAt(name, height, f.art)) << name;
  f.params = defaultEffectParams(f.art.plate.width, f.art.plate.height);
  return f;
}

// The horizon the effect's camera is set up with, in frame heights; `diagnostics` its warnings.
double horizonOf(const ArtFrame& f, Diagnostics* diagnostics = nullptr) {
  std::shared_ptr<const scene::Scene> sc;
  EXPECT_TRUE(scene::acquireScene(f.inputs(), f.params, 2, sc).ok());
  if (!sc) return -1;
  const EffectParams set = ground::withPlateHorizon(*sc, f.inputs(), f.params, 2, diagnostics);
  EXPECT_FALSE(set.camera.horizonFromPlate);
  return set.camera.horizonY / f.art.plate.height;
}

TEST(HorizonFromPlate, ThePaintedHorizonOfThePlatesIsFoundAt512And1024Lines) {
  const std::pair<const char*, double> painted[] = {{"jug", 0.35}, {"bus", 0.25}, {"pot", 0.50}};
  for (const auto& [name, horizon] : painted) {
    for (int height : {512, 1024}) {
      EXPECT_NEAR(horizonOf(artFrame(name, height)), horizon, 1e-9) << name << " " << height;
    }
  }
}

TEST(HorizonFromPlate, AWallOverAFloorKeepsTheHorizonHandle) {
  for (const char* name : {"ball", "cup", "star", "mug"}) {
    EXPECT_NEAR(horizonOf(artFrame(name, 512)), 0.6, 1e-9) << name;
  }
}

TEST(HorizonFromPlate, OffTheHorizonHandleRules) {
  ArtFrame f = artFrame("jug", 512);
  f.params.camera.horizonFromPlate = false;
  EXPECT_NEAR(horizonOf(f), 0.6, 1e-9);
}

TEST(HorizonFromPlate, AHandleMovedFromItsDefaultIsNotUsedAndSaysSo) {
  ArtFrame f = artFrame("jug", 512);
  Diagnostics quiet;
  horizonOf(f, &quiet);
  EXPECT_TRUE(quiet.warnings.empty());
  f.params.camera.horizonY = 0.48 * f.art.plate.height;
  Diagnostics warned;
  EXPECT_NEAR(horizonOf(f, &warned), 0.35, 1e-9);
  ASSERT_EQ(warned.warnings.size(), 1u);
  EXPECT_NE(warned.warnings[0].find("35% up"), std::string::npos) << warned.warnings[0];
  EXPECT_NE(warned.warnings[0].find("48% up"), std::string::npos) << warned.warnings[0];
  EXPECT_NE(warned.warnings[0].find("untick Horizon From Plate"), std::string::npos);
}

// Rows of `image` (bottom to top) where any pixel's alpha is above 0: the lowest, or -1.
int lowestCoveredRow(const Image& image) {
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (image.at(x, y)[3] > 0) return y;
    }
  }
  return -1;
}

Image renderArt(const ArtFrame& f, double t, OutputPass output) {
  EffectParams p = f.params;
  p.output = output;
  Image out(f.art.plate.width, f.art.plate.height, 4, -1.0f);
  FrameRequest r;
  r.time = t;
  r.window = {0, 0, out.width, out.height};
  r.threads = 2;
  r.frameDuration = 1.0 / 24;
  const Status s = renderFrame(f.inputs(), p, r, ImageView::of(out), nullptr);
  EXPECT_TRUE(s.ok()) << s.message();
  return out;
}

TEST(HorizonFromPlate, TheBannerHungHighRendersAtTheDefaultsAndItsPiecesFallBelowIt) {
  const ArtFrame f = artFrame("banner", 256);
  const double hem = 0.62 * f.art.plate.height;
  const Image intact = renderArt(f, 0.0, OutputPass::Fragments);
  EXPECT_GT(lowestCoveredRow(intact), hem - 0.01 * f.art.plate.height);
  // At 4.5 s the pieces lie on the floor a quarter of the way up to the horizon (60%: 15%).
  const Image fallen = renderArt(f, 4.5, OutputPass::Fragments);
  const int lowest = lowestCoveredRow(fallen);
  ASSERT_GE(lowest, 0);
  EXPECT_LT(lowest, 0.2 * f.art.plate.height);
}

TEST(HorizonFromPlate, TheJugsPiecesFallOntoTheGroundUnderItsPaintedHorizon) {
  // The virtual ground (the Depth output's finite values) ends where the sky is painted.
  const ArtFrame f = artFrame("jug", 256);
  const Image depth = renderArt(f, 0.0, OutputPass::Depth);
  int firstSky = -1;
  for (int y = 0; y < depth.height && firstSky < 0; ++y) {
    if (std::isinf(depth.at(2, y)[0])) firstSky = y;
  }
  EXPECT_EQ(firstSky, int(std::lround(0.35 * depth.height)));
}

}  // namespace
}  // namespace crackfx
