// The painted shadow and the computed ones across the release (paper §7): the painted shadow is
// kept while the object only cracks, then fades out while the computed shadows fade in, so that
// nothing pops; the light comes from the painted shadow when there is one.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "effect_fixtures.h"

namespace crackfx {
namespace {

using test::Bowl;
using test::kBowlHeight;
using test::kBowlWidth;

constexpr double kPaintedDarkness = 0.6;

Bowl paintedBowl() {
  Bowl b;
  test::paintShadow(b, -40, 40, kPaintedDarkness);
  return b;
}

// Pixels of the painted shadow that the object does not cover.
template <class Fn>
void forPaintedShadow(const Bowl& b, float above, Fn fn) {
  for (int y = 0; y < kBowlHeight; ++y) {
    for (int x = 0; x < kBowlWidth; ++x) {
      if (b.plates.back.at(x, y)[0] > 0 || b.plates.front.at(x, y)[0] > 0) continue;
      if (b.shadowMatte.at(x, y)[0] > above) fn(x, y);
    }
  }
}

TEST(EffectShadows, ThePaintedShadowIsWhatWasPaintedAndBigEnoughToTest) {
  const Bowl b = paintedBowl();
  int umbra = 0;
  forPaintedShadow(b, 0.99f, [&](int x, int y) {
    ++umbra;
    EXPECT_NEAR(b.painted.at(x, y)[1], b.plates.plate.at(x, y)[1] * (1 - kPaintedDarkness), 1e-6);
  });
  EXPECT_GT(umbra, 300);
}

TEST(EffectShadows, WhileTheObjectCracksThePaintedShadowStaysAsPainted) {
  const Bowl b = paintedBowl();
  const double t = 0.5 * (b.params.impacts[0].startTime + b.release());
  const Image beauty = b.render(t, OutputPass::Beauty);
  const Image shadow = b.render(t, OutputPass::Shadow);
  forPaintedShadow(b, 0.0f, [&](int x, int y) {
    for (int c = 0; c < 4; ++c) ASSERT_EQ(beauty.at(x, y)[c], b.painted.at(x, y)[c]);
    for (int c = 0; c < 4; ++c) ASSERT_EQ(shadow.at(x, y)[c], b.shadowMatte.at(x, y)[0]);
  });
}

TEST(EffectShadows, AtTheReleaseOnlyTheOutlinesDifferFromTheLastCrackFrame) {
  const Bowl b = paintedBowl();
  const double release = b.release();
  const Image before = b.render(std::nextafter(release, 0.0), OutputPass::Beauty);
  const Image after = b.render(release, OutputPass::Beauty);
  int differing = 0;
  for (int y = 0; y < kBowlHeight; ++y) {
    for (int x = 0; x < kBowlWidth; ++x) {
      if (test::maxChannelDifference(before, after, x, y) <= 0.02) continue;
      ++differing;
      EXPECT_TRUE(test::nearOutline(b.plates, x, y)) << "pixel " << x << ", " << y << " differs";
    }
  }
  EXPECT_GT(differing, 0) << "the release frame should be the 3D render";
  EXPECT_LT(differing, std::sqrt(2.0) * test::bowlOutlineLength() + 2);
  // The painted shadow, away from the object, is the painting's bits.
  const Image shadow = b.render(release, OutputPass::Shadow);
  forPaintedShadow(b, 0.0f, [&](int x, int y) {
    if (test::nearOutline(b.plates, x, y)) return;
    for (int c = 0; c < 4; ++c) ASSERT_EQ(after.at(x, y)[c], b.painted.at(x, y)[c]);
    for (int c = 0; c < 4; ++c) ASSERT_EQ(shadow.at(x, y)[c], b.shadowMatte.at(x, y)[0]);
  });
}

// After the fade, wherever no piece is: Beauty = clean x (1 - darkness x Shadow).
void expectOnlyComputedShadows(const Bowl& b, double t, double darkness, int* shadowed) {
  const std::vector<Image> out = b.renderAll(t);
  const Image& beauty = out[int(OutputPass::Beauty)];
  const Image& fragments = out[int(OutputPass::Fragments)];
  const Image& shadow = out[int(OutputPass::Shadow)];
  const Image clean = b.cleanBackground();
  *shadowed = 0;
  for (int y = 0; y < kBowlHeight; ++y) {
    for (int x = 0; x < kBowlWidth; ++x) {
      if (fragments.at(x, y)[3] != 0.0f) continue;
      const float s = shadow.at(x, y)[0];
      *shadowed += s >= 0.5f;
      for (int c = 0; c < 3; ++c) {
        ASSERT_NEAR(beauty.at(x, y)[c], clean.at(x, y)[c] * (1 - darkness * s), 2e-6)
            << x << ", " << y;
      }
    }
  }
}

TEST(EffectShadows, AfterTheFadeThePaintedShadowIsGoneAndTheComputedShadowsAreThere) {
  Bowl b = paintedBowl();
  // The light from the parameters, high and from the right: the computed shadows fall
  // elsewhere than the painted one.
  b.params.shadows.lightFromPaintedShadow = false;
  b.params.render.light.azimuthDegrees = 60;
  b.params.render.light.elevationDegrees = 70;
  b.params.render.light.shadowDarkness = 0.5;
  b.params.shadows.fadeSeconds = 0.05;  // over before the pieces have moved far
  int shadowed = 0;
  expectOnlyComputedShadows(b, b.release() + 0.85, 0.5, &shadowed);  // pieces on the ground
  EXPECT_GT(shadowed, 50);  // how much of it the pieces hide depends on the pile
  const double t = b.release() + 0.06;
  expectOnlyComputedShadows(b, t, 0.5, &shadowed);
  EXPECT_GT(shadowed, 100);
  // Where the painted shadow was and no computed shadow falls: the clean background.
  const Image beauty = b.render(t, OutputPass::Beauty);
  const Image shadow = b.render(t, OutputPass::Shadow);
  const Image fragments = b.render(t, OutputPass::Fragments);
  const Image clean = b.cleanBackground();
  int cleaned = 0;
  forPaintedShadow(b, 0.5f, [&](int x, int y) {
    if (shadow.at(x, y)[0] != 0 || fragments.at(x, y)[3] != 0) return;
    ++cleaned;
    for (int c = 0; c < 4; ++c) ASSERT_EQ(beauty.at(x, y)[c], clean.at(x, y)[c]);
    // At least half of the painted darkening is gone (the fill is close to the unshadowed
    // plate, not equal to it).
    const double s = b.shadowMatte.at(x, y)[0];
    EXPECT_GT(beauty.at(x, y)[1] * (1 - 0.5 * kPaintedDarkness * s), b.painted.at(x, y)[1]);
  });
  EXPECT_GT(cleaned, 50);
}

TEST(EffectShadows, HalfwayThroughTheFadeThePaintedShadowIsHalfGone) {
  Bowl b = paintedBowl();
  b.params.shadows.lightFromPaintedShadow = false;  // computed shadows elsewhere, as above
  b.params.render.light.azimuthDegrees = 60;
  b.params.render.light.elevationDegrees = 70;
  // A short fade: halfway through it the pieces have not yet fallen over the painted shadow.
  b.params.shadows.fadeSeconds = 0.04;
  const double fade = b.params.shadows.fadeSeconds;
  const double t = b.release() + 0.5 * fade;
  const std::vector<Image> out = b.renderAll(t);
  const Image& beauty = out[int(OutputPass::Beauty)];
  const Image& shadow = out[int(OutputPass::Shadow)];
  const Image& fragments = out[int(OutputPass::Fragments)];
  const Image clean = b.cleanBackground();
  int halfway = 0;
  forPaintedShadow(b, 0.5f, [&](int x, int y) {
    const float painted = b.shadowMatte.at(x, y)[0];
    // No computed shadow and no piece here: the Shadow output is the painted matte's half.
    if (fragments.at(x, y)[3] != 0 || std::fabs(shadow.at(x, y)[0] - 0.5f * painted) > 1e-5f) {
      return;
    }
    ++halfway;
    for (int c = 0; c < 3; ++c) {
      const float expected = 0.5f * (b.painted.at(x, y)[c] + clean.at(x, y)[c]);
      ASSERT_NEAR(beauty.at(x, y)[c], expected, 1e-5) << x << ", " << y;
    }
  });
  EXPECT_GT(halfway, 50);
}

TEST(EffectShadows, WithoutAShadowMatteTheComputedShadowsFadeIn) {
  Bowl b;
  const double release = b.release(), fade = b.params.shadows.fadeSeconds;
  const Image atRelease = b.render(release, OutputPass::Shadow);
  EXPECT_TRUE(std::all_of(atRelease.pixels.begin(), atRelease.pixels.end(),
                          [](float v) { return v == 0.0f; }));
  Bowl atOnce = b;
  atOnce.params.shadows.fadeSeconds = 0;
  const double mid = release + 0.5 * fade;
  const Image half = b.render(mid, OutputPass::Shadow);
  const Image full = atOnce.render(mid, OutputPass::Shadow);
  double total = 0;
  for (std::size_t i = 0; i < full.pixels.size(); ++i) {
    ASSERT_NEAR(half.pixels[i], 0.5f * full.pixels[i], 1e-5);
    total += full.pixels[i];
  }
  EXPECT_GT(total, 100.0);
  const double after = release + fade + 0.1;
  EXPECT_TRUE(test::identical(b.render(after, OutputPass::Beauty),
                              atOnce.render(after, OutputPass::Beauty)));
}

TEST(EffectShadows, TheLightIsTakenFromThePaintedShadow) {
  Bowl b = paintedBowl();
  // Parameters that would cast the shadow elsewhere: the painted shadow overrides them.
  b.params.render.light.azimuthDegrees = 60;
  b.params.render.light.elevationDegrees = 70;
  b.params.shadows.fadeSeconds = 0;
  const double release = b.release();
  const Image computed = b.render(release, OutputPass::Shadow);
  Bowl ruled = b;
  ruled.params.shadows.lightFromPaintedShadow = false;
  const Image elsewhere = ruled.render(release, OutputPass::Shadow);
  // The intact object's computed shadow overlaps the painted one (the estimate is close, not
  // exact: the object hides part of its painted shadow).
  auto overlap = [&](const Image& s) {
    double both = 0, either = 0;
    for (int y = 0; y < kBowlHeight; ++y) {
      for (int x = 0; x < kBowlWidth; ++x) {
        const double p = b.shadowMatte.at(x, y)[0], c = s.at(x, y)[0];
        both += std::min(p, c);
        either += std::max(p, c);
      }
    }
    return both / either;
  };
  EXPECT_GT(overlap(computed), 0.6);
  EXPECT_LT(overlap(elsewhere), 0.3);
  // As dark as painted: in the computed umbra outside the object, Beauty / clean = 1 - darkness.
  const Image beauty = b.render(release + 0.01, OutputPass::Beauty);
  const Image shadow = b.render(release + 0.01, OutputPass::Shadow);
  const Image clean = b.cleanBackground();
  double ratio = 0;
  int n = 0;
  forPaintedShadow(b, 0.99f, [&](int x, int y) {
    if (shadow.at(x, y)[0] < 1.0f) return;
    ratio += beauty.at(x, y)[1] / clean.at(x, y)[1];
    ++n;
  });
  ASSERT_GT(n, 50);
  EXPECT_NEAR(1 - ratio / n, kPaintedDarkness, 0.08);
}

TEST(EffectShadows, AShadowMatteOffTheGroundWarnsAndTheLightParametersRule) {
  Bowl b;
  b.shadowMatte = test::matteOf(test::ellipse({40, 140}, 20, 8), kBowlWidth, kBowlHeight);
  b.painted = b.plates.plate;
  const double t = b.release() + 0.3;
  Diagnostics diagnostics;
  const Image estimated = b.render(t, OutputPass::Beauty, &diagnostics);
  ASSERT_EQ(diagnostics.warnings.size(), 1u);
  EXPECT_NE(diagnostics.warnings[0].find("ShadowMatte does not touch the ground"),
            std::string::npos)
      << diagnostics.warnings[0];
  Bowl ruled = b;
  ruled.params.shadows.lightFromPaintedShadow = false;
  Diagnostics none;
  EXPECT_TRUE(test::identical(estimated, ruled.render(t, OutputPass::Beauty, &none)));
  EXPECT_TRUE(none.warnings.empty());
}

std::string errorOf(const Bowl& b, double t) {
  Image out(kBowlWidth, kBowlHeight, 4);
  const Status s = renderFrame(b.inputs(), b.params, b.request(t), ImageView::of(out), nullptr);
  return s.ok() ? "ok" : s.message();
}

TEST(EffectShadows, BadLightsAndMattesAreErrorsThatNameThem) {
  Bowl b;
  b.params.render.light.elevationDegrees = -5;
  EXPECT_NE(errorOf(b, 0.0).find("Light Elevation is -5 degrees"), std::string::npos)
      << errorOf(b, 0.0);
  b.params.render.light.elevationDegrees = 0;
  EXPECT_NE(errorOf(b, 0.0).find("above the horizon"), std::string::npos) << errorOf(b, 0.0);
  Bowl small;
  small.shadowMatte = Image(100, 80, 1, 0.5f);
  EXPECT_NE(errorOf(small, 0.0).find("ShadowMatte is 100x80 but Source is 200x160"),
            std::string::npos)
      << errorOf(small, 0.0);
  Bowl fade;
  fade.params.shadows.fadeSeconds = -1;
  EXPECT_NE(errorOf(fade, 0.0).find("Shadow Fade is -1 seconds"), std::string::npos)
      << errorOf(fade, 0.0);
}

}  // namespace
}  // namespace crackfx
