// The effect's outputs (Beauty, Fragments, Shadow, Crack Matte, Fragment ID, Depth, Motion) in
// both phases, computed together or one at a time, whole or tiled, and motion blur.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "effect_fixtures.h"

namespace crackfx {
namespace {

using test::Bowl;
using test::kBowlHeight;
using test::kBowlWidth;

const OutputPass kAll[] = {OutputPass::Beauty,     OutputPass::Fragments,  OutputPass::Shadow,
                           OutputPass::CrackMatte, OutputPass::FragmentId, OutputPass::Depth,
                           OutputPass::Motion};

// A bowl with a painted shadow and motion blur: every path of every output.
Bowl fullBowl() {
  Bowl b;
  test::paintShadow(b, -40, 40, 0.6);
  b.params.motionBlur.shutterDegrees = 180;
  b.params.motionBlur.samples = 3;
  return b;
}

// Times in the crack phase, at the release, during the fade, mid-fall and at rest.
std::vector<double> phaseTimes(const Bowl& b) {
  const double r = b.release();
  return {0.5 * (b.params.impacts[0].startTime + r), r, r + 0.1, r + 0.3, r + 10};
}

TEST(EffectOutputs, TheOutputChoiceNamesItsPasses) {
  const char* names[] = {"Beauty",      "Fragments", "Shadow", "Crack Matte",
                         "Fragment ID", "Depth",     "Motion"};
  for (int i = 0; i < kOutputPassCount; ++i) {
    EXPECT_STREQ(outputPassName(OutputPass(i)), names[i]);
  }
}

TEST(EffectOutputs, OutputsComputedTogetherEqualEachAloneBitForBit) {
  const Bowl b = fullBowl();
  for (double t : phaseTimes(b)) {
    const std::vector<Image> together = b.renderAll(t);
    for (OutputPass o : kAll) {
      EXPECT_TRUE(test::identical(together[int(o)], b.render(t, o)))
          << outputPassName(o) << " at " << t;
    }
  }
}

TEST(EffectOutputs, EveryOutputIsTheSameWholeTiledOrThreaded) {
  const Bowl b = fullBowl();
  for (double t : {b.release() + 0.1, b.release() + 0.3}) {
    const std::vector<Image> whole = b.renderAll(t);
    std::vector<Image> tiled(kOutputPassCount, Image(kBowlWidth, kBowlHeight, 4, -1.0f));
    for (PixelRect tile : {PixelRect{0, 0, 90, 70}, PixelRect{90, 0, 200, 70},
                           PixelRect{0, 70, 90, 160}, PixelRect{90, 70, 200, 160}}) {
      FrameOutputs outputs;
      for (int i = 0; i < kOutputPassCount; ++i) outputs.pass[i] = ImageView::of(tiled[i]);
      ASSERT_TRUE(renderFrameOutputs(b.inputs(), b.params, b.request(t, tile), outputs, nullptr));
    }
    const std::vector<Image> threaded = b.renderAll(t, {0, 0, kBowlWidth, kBowlHeight}, 2);
    for (OutputPass o : kAll) {
      EXPECT_TRUE(test::identical(whole[int(o)], tiled[int(o)])) << outputPassName(o);
      EXPECT_TRUE(test::identical(whole[int(o)], threaded[int(o)])) << outputPassName(o);
    }
  }
}

TEST(EffectOutputs, InTheCrackPhaseTheOutputsAreTheCrackFramesPasses) {
  Bowl b;
  test::paintShadow(b, -40, 40, 0.6);
  const double t = 0.5 * (b.params.impacts[0].startTime + b.release());
  const std::vector<Image> out = b.renderAll(t);
  const Image& beauty = out[int(OutputPass::Beauty)];
  const Image& fragments = out[int(OutputPass::Fragments)];
  const Image& crack = out[int(OutputPass::CrackMatte)];
  const Image& motion = out[int(OutputPass::Motion)];
  const Image& shadow = out[int(OutputPass::Shadow)];
  int inked = 0;
  for (int y = 0; y < kBowlHeight; ++y) {
    for (int x = 0; x < kBowlWidth; ++x) {
      const float object = b.plates.back.at(x, y)[0];
      const float* plate = b.painted.at(x, y);
      const float ink = crack.at(x, y)[0];
      for (int c = 1; c < 4; ++c) ASSERT_EQ(crack.at(x, y)[c], ink);
      for (int c = 0; c < 4; ++c) ASSERT_EQ(shadow.at(x, y)[c], b.shadowMatte.at(x, y)[0]);
      ASSERT_EQ(motion.at(x, y)[0], 0.0f);
      ASSERT_EQ(motion.at(x, y)[1], 0.0f);
      ASSERT_EQ(motion.at(x, y)[3], 1.0f);
      if (object == 0) {  // outside the object: no ink, no object
        ASSERT_EQ(ink, 0.0f);
        for (int c = 0; c < 4; ++c) ASSERT_EQ(fragments.at(x, y)[c], 0.0f);
        continue;
      }
      // The front half over the back half (the plate is opaque, the back half's texture
      // covers its whole matte).
      const float front = b.plates.front.at(x, y)[0];
      ASSERT_NEAR(fragments.at(x, y)[3], front + (1 - front) * object, 1e-5);
      // Beauty is the plate with ink of the ink's share: plate + share x (ink - plate).
      const float* inkColour = b.params.drawing.ink;
      for (int c = 0; c < 3; ++c) {
        ASSERT_NEAR(beauty.at(x, y)[c], plate[c] + ink * (inkColour[c] - plate[c]), 1e-5);
      }
      inked += ink > 0.5f;
    }
  }
  EXPECT_GT(inked, 300);
}

// The same without motion blur (which mixes in poses after the frame's time).
Bowl sharpBowl() {
  Bowl b = fullBowl();
  b.params.motionBlur.shutterDegrees = 0;
  return b;
}

TEST(EffectOutputs, FragmentIdAndDepthContinueAcrossTheRelease) {
  const Bowl b = sharpBowl();
  const double release = b.release();
  // The simulation's first poses are the rest poses to its float rounding (found: depths
  // within 7e-5 m, 3 of 128000 Fragment ID values at edges).
  for (OutputPass o : {OutputPass::FragmentId, OutputPass::Depth}) {
    const Image before = b.render(std::nextafter(release, 0.0), o);
    const Image after = b.render(release, o);
    int unequal = 0;
    for (std::size_t i = 0; i < before.pixels.size(); ++i) {
      const float u = before.pixels[i], v = after.pixels[i];
      if (u == v) continue;
      ++unequal;
      if (o == OutputPass::Depth) {
        ASSERT_NEAR(u, v, 1e-4 * std::fabs(v)) << i;
      }
    }
    EXPECT_LT(unequal, 200) << outputPassName(o);
  }
  // And so does the ink carried by the pieces, but for the outlines' antialiasing.
  const Image before = b.render(std::nextafter(release, 0.0), OutputPass::CrackMatte);
  const Image after = b.render(release, OutputPass::CrackMatte);
  int differing = 0;
  double sum = 0;
  for (int y = 0; y < kBowlHeight; ++y) {
    for (int x = 0; x < kBowlWidth; ++x) {
      const double d = std::fabs(before.at(x, y)[0] - after.at(x, y)[0]);
      sum += d;
      if (d > 0.02 && !test::nearOutline(b.plates, x, y)) ++differing;
    }
  }
  // Inside the layers the two mattes differ only where both halves' ink overlaps.
  EXPECT_LT(differing, 40);
  EXPECT_LT(sum / (kBowlWidth * kBowlHeight), 0.003);
}

TEST(EffectOutputs, DepthHoldsMetresAndTheFragmentIdTheirPieces) {
  const Bowl b = sharpBowl();
  const double t = b.release() + 0.3;
  const std::vector<Image> out = b.renderAll(t);
  const Image& depth = out[int(OutputPass::Depth)];
  const Image& ids = out[int(OutputPass::FragmentId)];
  std::set<float> pieceIds;  // the scene's pieces' ids, as the Depth output's G holds them
  for (const Cell& c : b.scene()->allCells()) pieceIds.insert(float(c.pieceId));
  int pieces = 0, sky = 0;
  for (int y = 0; y < kBowlHeight; ++y) {
    for (int x = 0; x < kBowlWidth; ++x) {
      const float* d = depth.at(x, y);
      const float id = d[1];
      ASSERT_EQ(id, std::round(id));
      ASSERT_GE(id, -1.0f);
      ASSERT_TRUE(id == -1.0f || pieceIds.count(id) == 1) << id;  // a piece's own id
      ASSERT_EQ(d[2], 0.0f);
      ASSERT_EQ(d[3], 1.0f);
      if (id >= 0) {
        ++pieces;
        ASSERT_GT(ids.at(x, y)[3], 0.0f);  // a piece seen has coverage
        ASSERT_TRUE(std::isfinite(d[0]));
        ASSERT_GT(d[0], 0.0f);
        // A pixel wholly inside one piece (as are its neighbours) has that piece's colour.
        bool inside =
            ids.at(x, y)[3] == 1.0f && x > 0 && y > 0 && x + 1 < kBowlWidth && y + 1 < kBowlHeight;
        for (int dy = -1; dy <= 1 && inside; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) inside = inside && depth.at(x + dx, y + dy)[1] == id;
        }
        if (inside) {
          float rgb[3];
          fragmentIdColour(std::uint32_t(id), rgb);
          for (int c = 0; c < 3; ++c) ASSERT_NEAR(ids.at(x, y)[c], rgb[c], 1e-6);
        }
      } else if (y > 0.6 * kBowlHeight) {
        sky += d[0] == std::numeric_limits<float>::infinity();  // above the horizon: the sky
      }
    }
  }
  EXPECT_GT(pieces, 1000);
  EXPECT_GT(sky, 1000);
}

// Mean vertical motion (canonical pixels per frame) over the pixels that see a piece.
double meanFall(const Bowl& b, double t) {
  const std::vector<Image> out = b.renderAll(t);
  double sum = 0;
  int n = 0;
  for (int y = 0; y < kBowlHeight; ++y) {
    for (int x = 0; x < kBowlWidth; ++x) {
      const float* m = out[int(OutputPass::Motion)].at(x, y);
      if (out[int(OutputPass::Depth)].at(x, y)[1] < 0) {
        EXPECT_EQ(m[0], 0.0f);
        EXPECT_EQ(m[1], 0.0f);
        continue;
      }
      sum += m[1];
      ++n;
    }
  }
  return n > 0 ? sum / n : 0;
}

TEST(EffectOutputs, MotionIsThePiecesScreenMotionInPixelsPerFrame) {
  Bowl b;
  const double t = b.release() + 0.12;  // falling
  const double at24 = meanFall(b, t);
  EXPECT_LT(at24, -0.5);  // y up: falling is negative
  b.frameDuration = 1.0 / 48;
  const double at48 = meanFall(b, t);
  // Half the frame duration, about half the motion per frame (the fall accelerates).
  EXPECT_GT(at48 / at24, 0.35);
  EXPECT_LT(at48 / at24, 0.6);
  EXPECT_EQ(meanFall(b, b.release() + 12.0), 0.0);  // at rest
}

TEST(EffectOutputs, OneMotionBlurSampleIsNoMotionBlurBitForBit) {
  const Bowl sharp = sharpBowl();
  Bowl one = sharp;
  one.params.motionBlur.shutterDegrees = 180;
  one.params.motionBlur.samples = 1;
  const double t = sharp.release() + 0.15;
  const std::vector<Image> a = sharp.renderAll(t), c = one.renderAll(t);
  for (OutputPass o : kAll) {
    EXPECT_TRUE(test::identical(a[int(o)], c[int(o)])) << outputPassName(o);
  }
}

TEST(EffectOutputs, MotionBlurSmearsTheFallAndKeepsWhatDoesNotMove) {
  const Bowl sharp = sharpBowl();
  Bowl blurred = sharp;
  blurred.params.motionBlur.shutterDegrees = 360;
  blurred.params.motionBlur.samples = 8;
  const double falling = sharp.release() + 0.15;
  const Image a = sharp.render(falling, OutputPass::Fragments);
  const Image c = blurred.render(falling, OutputPass::Fragments);
  // Partly covered pixels: antialiased edges only when sharp, whole smears when blurred.
  auto partial = [](const Image& im) {
    int n = 0;
    for (int y = 0; y < im.height; ++y) {
      for (int x = 0; x < im.width; ++x) n += im.at(x, y)[3] > 0.05f && im.at(x, y)[3] < 0.95f;
    }
    return n;
  };
  EXPECT_GT(partial(c), 2 * partial(a));
  // Geometric data is never blurred; pieces at rest are the same blurred or not.
  EXPECT_TRUE(test::identical(sharp.render(falling, OutputPass::Depth),
                              blurred.render(falling, OutputPass::Depth)));
  // (the mean of 8 equal values rounds: to float precision).
  const double rest = sharp.release() + 12;
  const Image still = sharp.render(rest, OutputPass::Beauty);
  const Image mean = blurred.render(rest, OutputPass::Beauty);
  for (std::size_t i = 0; i < still.pixels.size(); ++i) {
    ASSERT_NEAR(mean.pixels[i], still.pixels[i], 1e-6 * std::fabs(still.pixels[i]) + 1e-7);
  }
}

TEST(EffectOutputs, ABadFrameDurationOrOutputIsAnError) {
  Bowl b;
  b.frameDuration = 0;
  Image out(kBowlWidth, kBowlHeight, 4);
  Status s = renderFrame(b.inputs(), b.params, b.request(0.1), ImageView::of(out), nullptr);
  EXPECT_NE(s.message().find("frame duration"), std::string::npos) << s.message();
  Bowl blur;
  blur.params.motionBlur.samples = 17;
  s = renderFrame(blur.inputs(), blur.params, blur.request(0.1), ImageView::of(out), nullptr);
  EXPECT_NE(s.message().find("Motion Blur Samples is 17"), std::string::npos) << s.message();
  blur.params.motionBlur.samples = 4;
  blur.params.motionBlur.shutterDegrees = 400;
  s = renderFrame(blur.inputs(), blur.params, blur.request(0.1), ImageView::of(out), nullptr);
  EXPECT_NE(s.message().find("Shutter Angle is 400 degrees"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace crackfx
