// The seam between the halves: a gap of a few pixels that hand-traced mattes leave between the
// front and the back half belongs to the object, and is closed into the back half.
#include <gtest/gtest.h>

#include <functional>

#include "crackfx/layers.h"
#include "layers/matte_gap.h"

namespace crackfx {
namespace {

constexpr int kW = 48, kH = 32;
constexpr int kBottom = 6, kTop = 26;  // the object's rows, kTop exclusive
constexpr int kSeam = 20;              // the front half is the columns left of it

using Coverage = std::function<float(int x, int y)>;

Image matte(const Coverage& coverage) {
  Image m(kW, kH, 1);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) m.at(x, y)[0] = coverage(x, y);
  }
  return m;
}

bool inRows(int y) {
  return y >= kBottom && y < kTop;
}

// The mattes after the layers are built (ink outline off: the mattes alone).
struct Built {
  Image front, back;
};
Built build(const Image& front, const Image& back, int threads = 1) {
  const Image plate(kW, kH, 4, 0.5f);
  LayerInputs in;
  in.plate = &plate;
  in.frontMatte = &front;
  in.backMatte = &back;
  in.withTextures = false;
  in.outline.mode = OutlineMode::Off;
  in.threads = threads;
  Layers l;
  EXPECT_TRUE(buildLayers(in, l).ok());
  return {l.matte[kFrontLayer], l.matte[kBackLayer]};
}

Image frontHalf() {
  return matte([](int x, int y) { return inRows(y) && x < kSeam ? 1.0f : 0.0f; });
}
Image backHalfFrom(int firstColumn) {
  return matte([=](int x, int y) { return inRows(y) && x >= firstColumn ? 1.0f : 0.0f; });
}

TEST(MatteGap, AGapOfUpToThreePixelsBetweenTheHalvesGoesToTheBackHalf) {
  for (int gap = 1; gap <= 3; ++gap) {
    const Image front = frontHalf(), back = backHalfFrom(kSeam + gap);
    const Built b = build(front, back);
    EXPECT_EQ(b.front.pixels, front.pixels) << gap;
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        const bool gapPixel = inRows(y) && x >= kSeam && x < kSeam + gap;
        const float expected = gapPixel ? 1.0f : back.at(x, y)[0];
        ASSERT_EQ(b.back.at(x, y)[0], expected) << "gap " << gap << " at " << x << "," << y;
      }
    }
  }
}

TEST(MatteGap, WiderGapsOverlapsAndSlitsInOneMatteAreLeftAsTheyAre) {
  const Image front = frontHalf();
  const Image apart = backHalfFrom(kSeam + 4);
  EXPECT_EQ(build(front, apart).back.pixels, apart.pixels);  // two objects standing apart
  const Image overlapping = backHalfFrom(kSeam - 3);
  const Built o = build(front, overlapping);
  EXPECT_EQ(o.front.pixels, front.pixels);
  EXPECT_EQ(o.back.pixels, overlapping.pixels);
  // A slit through both mattes at once is the drawing's (two dice a pixel apart), no seam.
  const Image both =
      matte([](int x, int y) { return inRows(y) && (x < kSeam || x >= kSeam + 2) ? 1.0f : 0.0f; });
  const Built s = build(both, both);
  EXPECT_EQ(s.front.pixels, both.pixels);
  EXPECT_EQ(s.back.pixels, both.pixels);
  // The back half the whole object, the front half a part of it: a slit between the front
  // part and the rest is outside the object (an arm a pixel from the body), as in the statue.
  const Built w = build(front, both);
  EXPECT_EQ(w.back.pixels, both.pixels);
}

// Soft mattes: each gap pixel is raised to the coverage of the halves around it, the rise in the
// back half (which lies behind, so the front over it covers that much): inside the object to 1,
// on its antialiased top row to that row's coverage, and nothing outside it.
TEST(MatteGap, AntialiasedEdgesCloseToTheCoverageAroundThem) {
  auto rows = [](int y) { return inRows(y) ? 1.0f : y == kTop ? 0.5f : 0.0f; };
  const Image front = matte([&](int x, int y) {
    return rows(y) * (x < kSeam ? 1.0f : x == kSeam ? 0.4f : 0.0f);
  });
  const Image back = matte([&](int x, int y) {
    return rows(y) * (x > kSeam + 2 ? 1.0f : x == kSeam + 2 ? 0.25f : 0.0f);
  });
  const Built b = build(front, back);
  EXPECT_EQ(b.front.pixels, front.pixels);
  const int y = kBottom + 5;
  EXPECT_FLOAT_EQ(b.back.at(kSeam, y)[0], 1.0f);  // whole behind the front's edge
  EXPECT_FLOAT_EQ(b.back.at(kSeam + 1, y)[0], 1.0f);
  EXPECT_FLOAT_EQ(b.back.at(kSeam + 2, y)[0], 1.0f);
  EXPECT_FLOAT_EQ(b.back.at(kSeam + 1, kTop)[0], 0.5f);
  const float f = b.front.at(kSeam, kTop)[0];  // 0.2: over the back, the row's 0.5
  EXPECT_FLOAT_EQ(f + b.back.at(kSeam, kTop)[0] * (1 - f), 0.5f);
  for (int x = 0; x < kW; ++x) {
    EXPECT_EQ(b.back.at(x, kTop + 1)[0], 0.0f) << x;
    EXPECT_EQ(b.back.at(x, kBottom - 1)[0], 0.0f) << x;
  }
}

TEST(MatteGap, AreClosedAlongEveryDirectionAndOnAnyNumberOfThreads) {
  // A diagonal seam: the front half below the line x + y = 40, a 2 px wide gap above it.
  const Image front = matte([](int x, int y) { return x + y < 40 ? 1.0f : 0.0f; });
  const Image back = matte([](int x, int y) { return x + y >= 42 ? 1.0f : 0.0f; });
  const Built one = build(front, back, 1), three = build(front, back, 3);
  EXPECT_EQ(one.back.pixels, three.back.pixels);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      ASSERT_EQ(one.back.at(x, y)[0], x + y >= 40 ? 1.0f : 0.0f) << x << "," << y;
    }
  }
}

// 3 pixels of the full-size plate up to 1080 lines, 3 pixels at 1080 lines above; a proxy
// scales them.
TEST(MatteGap, TheWidestGapFollowsThePlateAndTheRenderScale) {
  EXPECT_EQ(detail::matteGapPixels(1.0, 512), 3);
  EXPECT_EQ(detail::matteGapPixels(1.0, 1080), 3);
  EXPECT_EQ(detail::matteGapPixels(1.0, 2160), 6);
  EXPECT_EQ(detail::matteGapPixels(0.5, 540), 2);   // a 1080-line plate at half size
  EXPECT_EQ(detail::matteGapPixels(0.5, 1080), 3);  // a 2160-line one
  EXPECT_EQ(detail::matteGapPixels(0.1, 108), 1);
}

// The seam's antialiased edge pixel is in its matte (0.75) but not whole: the gap closes to the
// coverage beyond it, 1, not to the edge's, and so does the edge.
TEST(MatteGap, AGapClosesToTheCoverageBeyondAnAntialiasedEdge) {
  const Image front = frontHalf();
  const Image back = matte([](int x, int y) {
    return inRows(y) ? (x > kSeam + 2 ? 1.0f : x == kSeam + 2 ? 0.75f : 0.0f) : 0.0f;
  });
  const Built b = build(front, back);
  const int y = kBottom + 5;
  EXPECT_EQ(b.back.at(kSeam, y)[0], 1.0f);
  EXPECT_EQ(b.back.at(kSeam + 1, y)[0], 1.0f);
  EXPECT_EQ(b.back.at(kSeam + 2, y)[0], 1.0f);  // the edge faces the gap: whole too
}

// Edges that fall inside pixels: the gap's width is the share of the pixels between the halves
// that neither covers. 0.4 + 1 + 1 (the back edge, 0.5, in its matte) closes whole; 0.8 + 1 + 1
// + 0.6 (the back edge, 0.4, short of half) is 3.4 pixels: two objects apart.
TEST(MatteGap, AGapIsMeasuredByTheShareOfThePixelsItLeaves) {
  struct Case {
    float frontEdge, backEdge;
    bool closes;
  };
  for (const Case c : {Case{0.6f, 0.5f, true}, Case{0.2f, 0.4f, false}}) {
    const Image front = matte([&](int x, int y) {
      return inRows(y) ? (x < kSeam ? 1.0f : x == kSeam ? c.frontEdge : 0.0f) : 0.0f;
    });
    const Image back = matte([&](int x, int y) {
      return inRows(y) ? (x > kSeam + 3 ? 1.0f : x == kSeam + 3 ? c.backEdge : 0.0f) : 0.0f;
    });
    const Built b = build(front, back);
    if (!c.closes) {
      EXPECT_EQ(b.back.pixels, back.pixels);
      continue;
    }
    const int y = kBottom + 7;
    for (int x = kSeam; x <= kSeam + 3; ++x) {
      const float f = b.front.at(x, y)[0];
      EXPECT_FLOAT_EQ(f + b.back.at(x, y)[0] * (1 - f), 1.0f) << x;  // front over back
    }
  }
}

}  // namespace
}  // namespace crackfx
