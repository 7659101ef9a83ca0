// A matte handed over inverted (the object black on white) is said, naming its clip and the fix;
// an object that touches the frame's edges, or fills the frame, is not taken for one.
#include <gtest/gtest.h>

#include <functional>

#include "effect/inverted_matte.h"

namespace crackfx {
namespace {

constexpr int kW = 64, kH = 36;

Image matte(const std::function<bool(int x, int y)>& white) {
  Image m(kW, kH, 1);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) m.at(x, y)[0] = white(x, y) ? 1.0f : 0.0f;
  }
  return m;
}

bool inBox(int x, int y) {
  return x >= 20 && x < 44 && y >= 8 && y < 28;
}

TEST(InvertedMatte, AnObjectBlackOnWhiteIsSaidWithItsClipAndTheFix) {
  const std::string w =
      invertedMatteWarning(matte([](int x, int y) { return !inBox(x, y); }), "BackMatte");
  EXPECT_NE(w.find("BackMatte covers 100% of the frame's border"), std::string::npos) << w;
  EXPECT_NE(w.find("looks inverted"), std::string::npos) << w;
  EXPECT_NE(w.find("invert it"), std::string::npos) << w;
}

TEST(InvertedMatte, AnObjectWhiteOnBlackIsNot) {
  EXPECT_EQ(invertedMatteWarning(matte(inBox), "FrontMatte"), "");
}

TEST(InvertedMatte, AnObjectStandingOnTheFrameAndCutByItsSidesIsNot) {
  // The bottom row and both sides, up to two thirds of the height: about 70% of the border.
  EXPECT_EQ(invertedMatteWarning(matte([](int, int y) { return y < 24; }), "FrontMatte"), "");
}

TEST(InvertedMatte, AMatteThatFillsTheFrameIsNot) {
  // A pane of glass shattering the whole picture: the border covered, but no hole.
  EXPECT_EQ(invertedMatteWarning(matte([](int, int) { return true; }), "FrontMatte"), "");
}

TEST(InvertedMatte, ASoftMatteCountsFromHalfCover) {
  Image m = matte([](int x, int y) { return !inBox(x, y); });
  for (float& v : m.pixels) v *= 0.49f;  // everywhere under one half: no border covered
  EXPECT_EQ(invertedMatteWarning(m, "FrontMatte"), "");
}

}  // namespace
}  // namespace crackfx
