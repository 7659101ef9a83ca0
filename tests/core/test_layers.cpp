#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#include "crack_scenes.h"
#include "crackfx/layers.h"
#include "layers/push_pull.h"

namespace crackfx {
namespace {

using test::disc;
using test::matteOf;
using test::plateOf;

TEST(PushPull, KeepsKnownPixelsAndFillsTheRestWithNearbyColours) {
  Image colour(64, 32, 1);
  Image weight(64, 32, 1);
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 64; ++x) {
      const bool known = x < 10 || x >= 54;
      colour.at(x, y)[0] = known ? (x < 10 ? 0.2f : 0.8f) : 123.0f;  // unknown: garbage
      weight.at(x, y)[0] = known ? 1.0f : 0.0f;
    }
  }
  const Image f = detail::pushPullFill(colour, weight, 1);
  for (int y = 0; y < 32; ++y) {
    EXPECT_EQ(f.at(3, y)[0], 0.2f);
    EXPECT_EQ(f.at(60, y)[0], 0.8f);
    for (int x = 10; x < 54; ++x) {
      ASSERT_GE(f.at(x, y)[0], 0.2f - 1e-5f);
      ASSERT_LE(f.at(x, y)[0], 0.8f + 1e-5f);
    }
  }
  // Close to each side, the fill takes that side's colour.
  EXPECT_LT(f.at(12, 16)[0], 0.5f);
  EXPECT_GT(f.at(51, 16)[0], 0.5f);
  EXPECT_EQ(detail::pushPullFill(colour, weight, 4).pixels, f.pixels);
}

// One pixel at a time, the fill is pushPullFill's, bit for bit (odd sizes, partial weights).
TEST(PushPull, OnePixelAtATimeIsTheWholeFill) {
  Image colour(37, 23, 4), weight(37, 23, 1);
  for (int y = 0; y < 23; ++y) {
    for (int x = 0; x < 37; ++x) {
      for (int c = 0; c < 4; ++c) colour.at(x, y)[c] = float((x * 13 + y * 7 + c * 5) % 17) / 9.0f;
      weight.at(x, y)[0] = std::clamp(float((x * 3 + y * 11) % 23) / 10.0f - 0.6f, 0.0f, 1.0f);
    }
  }
  const Image f = detail::pushPullFill(colour, weight, 2);
  const Image above = detail::pushPullAbove(colour, weight, 2);
  for (int y = 0; y < 23; ++y) {
    for (int x = 0; x < 37; ++x) {
      float px[4];
      detail::pushPullPixel(colour, weight, above, x, y, px);
      ASSERT_EQ(std::memcmp(px, f.at(x, y), sizeof px), 0) << x << "," << y;
    }
  }
}

struct Bowl {
  Image front, back, plate;
  LayerInputs inputs() const {
    LayerInputs in;
    in.plate = &plate;
    in.frontMatte = &front;
    in.backMatte = &back;
    return in;
  }
};

// A hollow bowl: BH is the whole bowl silhouette, FH its lower front wall.
Bowl bowl() {
  Bowl b;
  const auto back = test::ellipse({48, 40}, 36, 26);
  const auto front = test::subtract(back, test::ellipse({48, 48}, 30, 16));
  b.back = matteOf(back, 96, 80);
  b.front = matteOf(front, 96, 80);
  b.plate = plateOf(b.back);
  return b;
}

// Layer `layer`'s texture at (x, y): transparent black outside its window.
std::array<float, 4> texelOf(const Layers& l, int layer, int x, int y) {
  std::array<float, 4> out{0, 0, 0, 0};
  if (const float* t = l.texel(layer, x, y)) std::copy(t, t + 4, out.begin());
  return out;
}

// The box of the pixels a matte covers, found the plain way.
PixelRect boxOf(const Image& matte) {
  PixelRect box{matte.width, matte.height, 0, 0};
  for (int y = 0; y < matte.height; ++y) {
    for (int x = 0; x < matte.width; ++x) {
      if (!(matte.at(x, y)[0] > 0)) continue;
      box = {std::min(box.x1, x), std::min(box.y1, y), std::max(box.x2, x + 1),
             std::max(box.y2, y + 1)};
    }
  }
  return box;
}

TEST(Layers, FrontTextureIsPlateTimesMatteAndBackFillsTheHiddenPart) {
  const Bowl b = bowl();
  Layers l;
  ASSERT_TRUE(buildLayers(b.inputs(), l).ok());
  ASSERT_TRUE(l.hasBack());
  // Each texture covers exactly the box of its matte.
  for (int layer : {kFrontLayer, kBackLayer}) {
    const PixelRect box = boxOf(layer == kFrontLayer ? b.front : b.back);
    EXPECT_TRUE(l.texture[layer].rect() == box) << layerName(layer);
    EXPECT_LT(box.width() * box.height(), l.width * l.height);
  }
  for (int y = 0; y < l.height; ++y) {
    for (int x = 0; x < l.width; ++x) {
      const float fh = b.front.at(x, y)[0], bh = b.back.at(x, y)[0];
      const std::array<float, 4> front = texelOf(l, kFrontLayer, x, y);
      for (int c = 0; c < 4; ++c) ASSERT_EQ(front[c], b.plate.at(x, y)[c] * fh);
      EXPECT_FLOAT_EQ(l.backVisible.at(x, y)[0], bh * (1 - fh));
      // The back half's alpha is its whole matte, hidden part included (the plate is opaque).
      EXPECT_NEAR(texelOf(l, kBackLayer, x, y)[3], bh, 1e-5);
    }
  }
  // Behind the front wall, the back texture carries the object's colours, not the background's.
  const std::array<float, 4> hidden = texelOf(l, kBackLayer, 48, 20);
  EXPECT_GT(hidden[0], 0.5f);
  EXPECT_LT(hidden[2], 0.3f);
}

// The back texture is plate x visible + fill x hidden, bit for bit, the fill being the push-pull
// fill of the back matte's box alone (computed only where it is needed); where the front half
// hides nothing it is plate x visible to the bit, the -0 of negative plate values included.
TEST(Layers, BackTextureIsTheFormulaWithTheFillOfItsWindow) {
  Bowl b = bowl();
  for (int y = 0; y < b.plate.height; ++y) {
    for (int x = 0; x < b.plate.width; x += 3) b.plate.at(x, y)[1] = -b.plate.at(x, y)[1] - 0.01f;
  }
  Layers l;
  ASSERT_TRUE(buildLayers(b.inputs(), l).ok());
  const PixelRect w = l.texture[kBackLayer].rect();
  Image colour(w.width(), w.height(), 4), weight(w.width(), w.height(), 1);
  for (int y = 0; y < w.height(); ++y) {
    for (int x = 0; x < w.width(); ++x) {
      std::copy_n(b.plate.at(x + w.x1, y + w.y1), 4, colour.at(x, y));
      weight.at(x, y)[0] =
          std::clamp((l.backVisible.at(x + w.x1, y + w.y1)[0] - 0.9f) * 10.0f, 0.0f, 1.0f);
    }
  }
  const Image fill = detail::pushPullFill(colour, weight, 1);
  int negativeZeros = 0, filled = 0;
  for (int y = 0; y < l.height; ++y) {
    for (int x = 0; x < l.width; ++x) {
      const float visible = l.backVisible.at(x, y)[0];
      const float hidden = l.matte[kBackLayer].at(x, y)[0] * l.matte[kFrontLayer].at(x, y)[0];
      const std::array<float, 4> texel = texelOf(l, kBackLayer, x, y);
      if (!w.contains(x, y)) {
        EXPECT_TRUE(visible == 0 && hidden == 0) << x << "," << y << ": outside the window";
        continue;
      }
      filled += hidden != 0.0f;
      for (int c = 0; c < 4; ++c) {
        const float shown = b.plate.at(x, y)[c] * visible;
        const float expected =
            hidden != 0.0f ? shown + fill.at(x - w.x1, y - w.y1)[c] * hidden : shown;
        negativeZeros += shown == 0.0f && std::signbit(shown);
        ASSERT_EQ(std::memcmp(&expected, &texel[c], sizeof expected), 0)
            << x << "," << y << " channel " << c;
      }
    }
  }
  EXPECT_GT(negativeZeros, 0);  // the sign case is exercised
  EXPECT_GT(filled, 100);       // and the fill
}

// The painted background at (x, y): its fill, or the plate around it.
const float* paintedAt(const Layers& l, const Image& plate, int x, int y) {
  const Image& painted = l.paintedBackground;
  return painted.covers(x, y) ? painted.atFrame(x, y) : plate.at(x, y);
}

TEST(Layers, BackgroundFillsTheObjectFromOutside) {
  const Bowl b = bowl();
  Layers l;
  ASSERT_TRUE(buildLayers(b.inputs(), l).ok());
  // The fill covers the box of the object grown by a pixel, not the frame; it is the row fill
  // there, and the plate is the background around it.
  const PixelRect box = boxOf(b.back);
  const PixelRect w = l.background.rect();
  EXPECT_TRUE(w == (PixelRect{box.x1 - 1, box.y1 - 1, box.x2 + 1, box.y2 + 1}))
      << w.x1 << " " << w.y1;
  EXPECT_EQ(l.backgroundAt(b.plate, 1, 1), b.plate.at(1, 1));
  // Far from the object the background is the plate, bit for bit.
  EXPECT_EQ(l.backgroundAt(b.plate, w.x1, w.y1)[0], b.plate.at(w.x1, w.y1)[0]);
  // Inside the object it looks like the surrounding background (blue-ish, not orange).
  const float* in = l.backgroundAt(b.plate, 48, 40);
  EXPECT_GT(in[2], in[0] * 0.8f);
  EXPECT_NEAR(in[1], 0.4f, 0.05f);
}

// The bowl with a painted shadow on its right: the plate darkened under a shadow matte.
struct ShadowedBowl {
  Bowl bowl_ = bowl();
  Image shadow = matteOf(test::ellipse({80, 14}, 14, 6), 96, 80);
  Image plate = bowl_.plate;
  ShadowedBowl() {
    for (std::size_t i = 0; i < shadow.pixels.size(); ++i) {
      for (int c = 0; c < 3; ++c) plate.pixels[i * 4 + c] *= 1.0f - 0.5f * shadow.pixels[i];
    }
  }
  LayerInputs inputs() const {
    LayerInputs in = bowl_.inputs();
    in.plate = &plate;
    in.shadowMatte = &shadow;
    return in;
  }
};

TEST(Layers, ThePaintedBackgroundKeepsThePaintedShadowTheCleanOneFillsIt) {
  const ShadowedBowl b;
  Layers l;
  ASSERT_TRUE(buildLayers(b.inputs(), l).ok());
  ASSERT_FALSE(l.paintedBackground.empty());
  // In the shadow's middle: the painted background is the plate, the clean one is lighter,
  // close to the unshadowed plate around it.
  const float* plate = b.plate.at(80, 14);
  EXPECT_EQ(paintedAt(l, b.plate, 80, 14)[0], plate[0]);
  EXPECT_GT(l.backgroundAt(b.plate, 80, 14)[0], plate[0] * 1.5f);
  EXPECT_NEAR(l.backgroundAt(b.plate, 80, 14)[0], b.bowl_.plate.at(80, 14)[0], 0.05f);
  // The painted fill leaves the shadow out of its window.
  const PixelRect painted = l.paintedBackground.rect(), clean = l.background.rect();
  EXPECT_LT(painted.width() * painted.height(), clean.width() * clean.height());
  // Both fill the object the same way from what surrounds it, and keep the plate far from it.
  EXPECT_EQ(paintedAt(l, b.plate, 2, 70)[1], b.plate.at(2, 70)[1]);
  EXPECT_EQ(l.backgroundAt(b.plate, 2, 70)[1], b.plate.at(2, 70)[1]);
  EXPECT_NEAR(paintedAt(l, b.plate, 48, 40)[1], 0.4f, 0.05f);
}

TEST(Layers, WithoutShadowMatteOrBackgroundThereIsNoSeparatePaintedBackground) {
  const Bowl b = bowl();
  Layers l;
  ASSERT_TRUE(buildLayers(b.inputs(), l).ok());
  EXPECT_TRUE(l.paintedBackground.empty());
  // With a Background clip, the painted background is the plate with the object filled.
  const Image clean(96, 80, 4, 0.25f);
  LayerInputs in = b.inputs();
  in.background = &clean;
  ASSERT_TRUE(buildLayers(in, l).ok());
  // An RGBA clip is read in place: the layers keep no copy of it.
  EXPECT_TRUE(l.background.empty());
  EXPECT_EQ(l.backgroundAt(backgroundBase(b.plate, &clean), 2, 70), clean.at(2, 70));
  ASSERT_FALSE(l.paintedBackground.empty());
  EXPECT_EQ(paintedAt(l, b.plate, 2, 70)[0], b.plate.at(2, 70)[0]);
}

TEST(Layers, AnRgbBackgroundClipBecomesAnOpaqueRgbaBackgroundOverTheFrame) {
  const Bowl b = bowl();
  Image clean(96, 80, 3, 0.25f);
  clean.at(5, 7)[1] = 0.75f;
  LayerInputs in = b.inputs();
  in.background = &clean;
  Layers l;
  ASSERT_TRUE(buildLayers(in, l).ok());
  ASSERT_TRUE(l.background.rect() == clean.rect());
  ASSERT_EQ(l.background.channels, 4);
  const float* p = l.backgroundAt(backgroundBase(b.plate, &clean), 5, 7);
  EXPECT_EQ(p[0], 0.25f);
  EXPECT_EQ(p[1], 0.75f);
  EXPECT_EQ(p[3], 1.0f);
}

TEST(Layers, BackHalfHiddenEverywhereIsFilledFromThePlateInsideIt) {
  Bowl b;
  b.front = matteOf(disc({48, 40}, 34), 96, 80);
  b.back = matteOf(disc({48, 40}, 20), 96, 80);
  b.plate = plateOf(b.front);
  Layers l;
  ASSERT_TRUE(buildLayers(b.inputs(), l).ok());
  const std::array<float, 4> c = texelOf(l, kBackLayer, 48, 40);
  const float* p = b.plate.at(48, 40);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], p[k], 0.05f);
  EXPECT_FLOAT_EQ(c[3], 1.0f);
}

TEST(Layers, WithoutBackMatteThereIsOneLayer) {
  const Bowl b = bowl();
  LayerInputs in = b.inputs();
  in.backMatte = nullptr;
  Layers l;
  ASSERT_TRUE(buildLayers(in, l).ok());
  EXPECT_FALSE(l.hasBack());
  EXPECT_TRUE(l.texture[kBackLayer].empty());
}

TEST(Layers, RgbaMatteUsesAlpha) {
  Bowl b = bowl();
  Image rgba(b.front.width, b.front.height, 4, 0.0f);
  for (std::size_t i = 0; i < b.front.pixels.size(); ++i)
    rgba.pixels[i * 4 + 3] = b.front.pixels[i];
  LayerInputs in = b.inputs();
  in.frontMatte = &rgba;
  Layers l;
  ASSERT_TRUE(buildLayers(in, l).ok());
  EXPECT_EQ(l.matte[kFrontLayer].pixels, b.front.pixels);
}

// On several threads the backgrounds are built beside the textures: every output is the same.
TEST(Layers, ThreadsChangeNoBit) {
  const Bowl b = bowl();
  const Image shadow = test::ellipseMatte({48, 70}, 30, 6, b.front.width, b.front.height);
  LayerInputs in = b.inputs();
  in.shadowMatte = &shadow;  // the painted background is built too
  Layers one;
  ASSERT_TRUE(buildLayers(in, one).ok());
  ASSERT_FALSE(one.paintedBackground.empty());
  for (int threads : {2, 4}) {
    in.threads = threads;
    Layers many;
    ASSERT_TRUE(buildLayers(in, many).ok());
    for (int layer : {kFrontLayer, kBackLayer}) {
      EXPECT_EQ(one.texture[layer].pixels, many.texture[layer].pixels) << threads;
      EXPECT_EQ(one.texture[layer].rect(), many.texture[layer].rect()) << threads;
    }
    EXPECT_EQ(one.background.pixels, many.background.pixels) << threads;
    EXPECT_EQ(one.background.rect(), many.background.rect()) << threads;
    EXPECT_EQ(one.paintedBackground.pixels, many.paintedBackground.pixels) << threads;
    EXPECT_EQ(one.paintedBackground.rect(), many.paintedBackground.rect()) << threads;
  }
}

std::string errorOf(const LayerInputs& in) {
  Layers l;
  const Status s = buildLayers(in, l);
  return s.ok() ? std::string("ok") : s.message();
}

// A matte of integer code values stored as floats (0 to 255: an 8-bit file converted without
// scaling) is refused, naming the clip and the divisor; values a grade or a Plus merge leaves a
// little past 0 and 1 are clamped, as before.
TEST(Layers, AMatteOfCodeValuesIsRefusedWithTheDivisor) {
  const Bowl b = bowl();
  Image coded = b.front, graded = b.back;
  for (float& v : coded.pixels) v *= 255.0f;
  for (float& v : graded.pixels) v = v * 1.05f - 0.02f;
  LayerInputs in = b.inputs();
  in.frontMatte = &coded;
  const std::string e = errorOf(in);
  EXPECT_EQ(e.rfind("FrontMatte has values up to 255 (first at pixel ", 0), 0u) << e;
  EXPECT_NE(e.find("integer code values (0 to 255)"), std::string::npos) << e;
  EXPECT_NE(e.find("divide FrontMatte by 255"), std::string::npos) << e;
  in = b.inputs();
  in.backMatte = &graded;
  EXPECT_EQ(errorOf(in), "ok");
  Image sixteen = b.back;
  for (float& v : sixteen.pixels) v *= 65535.0f;
  in.backMatte = &sixteen;
  EXPECT_NE(errorOf(in).find("BackMatte has values up to 65535"), std::string::npos) << errorOf(in);
  EXPECT_NE(errorOf(in).find("divide BackMatte by 65535"), std::string::npos) << errorOf(in);
  Image summed = b.back;  // three rotos merged with a Plus: 3 where they overlap
  for (float& v : summed.pixels) v *= 3.0f;
  in.backMatte = &summed;
  EXPECT_EQ(errorOf(in), "ok");
}

TEST(Layers, BadInputsNameTheClipAndTheFix) {
  const Bowl b = bowl();
  LayerInputs in = b.inputs();

  const Image empty(96, 80, 1, 0.0f);
  in.frontMatte = &empty;
  EXPECT_EQ(errorOf(in).rfind("FrontMatte is empty: ", 0), 0u) << errorOf(in);
  in = b.inputs();
  in.backMatte = &empty;
  EXPECT_NE(errorOf(in).find("BackMatte is connected but empty"), std::string::npos);
  EXPECT_NE(errorOf(in).find("disconnect BackMatte"), std::string::npos);

  const Image small(48, 40, 1, 1.0f);
  in = b.inputs();
  in.frontMatte = &small;
  EXPECT_NE(errorOf(in).find("FrontMatte is 48x40 but Source is 96x80"), std::string::npos)
      << errorOf(in);

  Image nan = b.back;
  nan.at(5, 7)[0] = std::numeric_limits<float>::quiet_NaN();
  in = b.inputs();
  in.backMatte = &nan;
  EXPECT_NE(errorOf(in).find("BackMatte has NaN or infinite values (first at pixel 5, 7)"),
            std::string::npos)
      << errorOf(in);
  // Rows are searched on several threads: the first in row-major order is still the one named.
  nan.at(60, 70)[0] = std::numeric_limits<float>::infinity();
  nan.at(90, 7)[0] = std::numeric_limits<float>::infinity();
  in.threads = 4;
  EXPECT_NE(errorOf(in).find("BackMatte has NaN or infinite values (first at pixel 5, 7)"),
            std::string::npos)
      << errorOf(in);

  Image infPlate = b.plate;
  infPlate.at(1, 2)[1] = std::numeric_limits<float>::infinity();
  in = b.inputs();
  in.plate = &infPlate;
  EXPECT_NE(errorOf(in).find("Source has NaN or infinite values"), std::string::npos);
  // A host builds the mattes first (no textures) and the textures at the first fracture frame.
  in.withTextures = false;
  Layers mattes;
  ASSERT_TRUE(buildLayers(in, mattes).ok());
  in.withTextures = true;
  const Status textures = buildLayerTextures(in, mattes);
  EXPECT_EQ(textures.message().rfind("Source has NaN or infinite values (first at pixel 1, 2)", 0),
            0u)
      << textures.message();

  in = b.inputs();
  in.frontMatte = nullptr;
  EXPECT_NE(errorOf(in).find("FrontMatte is not connected"), std::string::npos);

  const Image strip(3300, 100, 4, 0.5f), stripMatte(3300, 100, 1, 1.0f);
  in = b.inputs();
  in.plate = &strip;
  in.frontMatte = &stripMatte;
  in.backMatte = nullptr;
  in.background = nullptr;
  in.shadowMatte = nullptr;
  EXPECT_EQ(errorOf(in).rfind("Source is 3300x100: more than 32 times wider than tall", 0), 0u)
      << errorOf(in);

  const Image shadowSmall(10, 10, 1, 0.0f);
  in = b.inputs();
  in.shadowMatte = &shadowSmall;
  EXPECT_NE(errorOf(in).find("ShadowMatte is 10x10"), std::string::npos);
}

}  // namespace
}  // namespace crackfx
