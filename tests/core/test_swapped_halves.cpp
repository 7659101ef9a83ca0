// The halves connected the wrong way round (FrontMatte the whole object, BackMatte the front
// part inside it) are said, naming both clips and the fix; mattes that are the same, a back
// matte that holds the front one, and halves side by side are not.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "crackfx/layers.h"
#include "effect/swapped_halves.h"

namespace crackfx {
namespace {

constexpr int kW = 64, kH = 40;

Image matte(const std::function<bool(int x, int y)>& in) {
  Image m(kW, kH, 1);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) m.at(x, y)[0] = in(x, y) ? 1.0f : 0.0f;
  }
  return m;
}

// What buildLayers records of the given mattes.
Layers::Overlap overlap(const Image& front, const Image& back) {
  Layers::Overlap o;
  for (std::size_t i = 0; i < front.pixels.size(); ++i) {
    const float f = front.pixels[i], b = back.pixels[i];
    o.front += f;
    o.back += b;
    o.frontAlone += std::max(f - b, 0.0f);
    o.backAlone += std::max(b - f, 0.0f);
  }
  return o;
}

std::string swappedHalvesWarning(const Image& front, const Image& back) {
  return crackfx::swappedHalvesWarning(overlap(front, back));
}

// A vase: the whole of it, and its front (the whole less the inside of its mouth, 4 x 3).
bool whole(int x, int y) {
  return x >= 20 && x < 44 && y >= 5 && y < 35;
}
bool frontPart(int x, int y) {
  return whole(x, y) && !(x >= 30 && x < 34 && y >= 31 && y < 34);
}

TEST(SwappedHalves, AFrontMatteHoldingASmallerBackMatteIsSaid) {
  const std::string w = swappedHalvesWarning(matte(whole), matte(frontPart));
  EXPECT_EQ(w.rfind("BackMatte lies inside FrontMatte (FrontMatte reaches 1.7% beyond it)", 0), 0u)
      << w;
  EXPECT_NE(w.find("the halves look swapped"), std::string::npos) << w;
  EXPECT_NE(w.find("connect each to the other input"), std::string::npos) << w;
}

TEST(SwappedHalves, TheHalvesTheRightWayRoundAreNot) {
  EXPECT_EQ(swappedHalvesWarning(matte(frontPart), matte(whole)), "");
}

TEST(SwappedHalves, TheSameMatteTwiceIsNot) {
  EXPECT_EQ(swappedHalvesWarning(matte(whole), matte(whole)), "");
}

TEST(SwappedHalves, HalvesSideBySideAreNot) {
  // A drum's shell below its head: each half shows where the other does not.
  EXPECT_EQ(swappedHalvesWarning(matte([](int x, int y) { return whole(x, y) && y < 25; }),
                                 matte([](int x, int y) { return whole(x, y) && y >= 25; })),
            "");
}

TEST(SwappedHalves, BuildLayersRecordsTheGivenMattesBeforeTheOutlineBand) {
  const Image plate(kW, kH, 4, 0.5f), front = matte(whole), back = matte(frontPart);
  LayerInputs in;
  in.plate = &plate;
  in.frontMatte = &front;
  in.backMatte = &back;
  in.withTextures = false;
  in.outline.mode = OutlineMode::Fixed;  // a band 10 px wide, added to the back half
  Layers l;
  ASSERT_TRUE(buildLayers(in, l).ok());
  EXPECT_EQ(l.overlap.front, 720.0);
  EXPECT_EQ(l.overlap.back, 708.0);
  EXPECT_EQ(l.overlap.frontAlone, 12.0);
  EXPECT_EQ(l.overlap.backAlone, 0.0);
  EXPECT_NE(crackfx::swappedHalvesWarning(l.overlap), "");
}

TEST(SwappedHalves, AFaintRimOfTheBackMatteAloneStillShowsTheSwap) {
  // The swapped front part with a faint antialiased row below the whole: the back matte alone
  // covers 0.03% of its area there, under 0.1%, so the back half still shows nowhere.
  Image back = matte(frontPart);
  for (int x = 20; x < 44; ++x) back.at(x, 4)[0] = 0.01f;
  EXPECT_NE(swappedHalvesWarning(matte(whole), back), "");
}

}  // namespace
}  // namespace crackfx
