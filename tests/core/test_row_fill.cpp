// The clean background's row fill: bands run on across the hole, unlike sides meet halfway, a
// vignette bulges across it as around it, a thin outline at the hole's edge does not streak,
// known pixels keep their bits.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <vector>

#include "layers/push_pull.h"
#include "layers/row_fill.h"

namespace crackfx::detail {
namespace {

using Rgba = std::array<float, 4>;

// The fill of the whole frame.
Image filledFrame(const Image& plate, const Image& weight, int threads) {
  Image filled;
  rowFill(filled, plate, weight, plate.rect(), threads);
  return filled;
}

void paint(Image& image, int x, int y, const Rgba& c) {
  std::copy(c.begin(), c.end(), image.at(x, y));
}

bool same(const float* p, const Rgba& c) {
  return std::memcmp(p, c.data(), sizeof(float) * 4) == 0;
}

// Weight 1 everywhere but the rectangle [x1, x2) x [y1, y2), which is 0.
Image holeWeight(int w, int h, int x1, int y1, int x2, int y2) {
  Image weight(w, h, 1, 1.0f);
  for (int y = y1; y < y2; ++y) {
    for (int x = x1; x < x2; ++x) weight.at(x, y)[0] = 0.0f;
  }
  return weight;
}

const Rgba kSky = {0.4f, 0.6f, 0.9f, 1.0f};
const Rgba kLine = {0.02f, 0.02f, 0.03f, 1.0f};
const Rgba kGrass = {0.2f, 0.55f, 0.15f, 1.0f};
const Rgba kObject = {0.9f, 0.5f, 0.1f, 1.0f};

// Sky above a one-pixel horizon line above grass; an object (orange) in the middle.
Image landscape(int w, int h, int horizon) {
  Image plate(w, h, 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      paint(plate, x, y, y > horizon ? kSky : y == horizon ? kLine : kGrass);
    }
  }
  return plate;
}

TEST(RowFill, BandsAndTheHorizonRunOnAcrossTheHole) {
  Image plate = landscape(40, 30, 12);
  for (int y = 5; y < 25; ++y) {
    for (int x = 10; x < 30; ++x) paint(plate, x, y, kObject);
  }
  const Image filled = filledFrame(plate, holeWeight(40, 30, 10, 5, 30, 25), 1);
  for (int y = 0; y < 30; ++y) {
    const Rgba& band = y > 12 ? kSky : y == 12 ? kLine : kGrass;
    for (int x = 0; x < 40; ++x) EXPECT_TRUE(same(filled.at(x, y), band)) << x << "," << y;
  }
}

TEST(RowFill, UnlikeSidesMeetHalfwayWithOnePixelEdge) {
  Image plate(21, 3, 4);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 21; ++x) paint(plate, x, y, x < 10 ? kSky : kGrass);
  }
  // The hole [4, 17): sides sky and grass, halfway at x = 10.5, the pixel centred on it shared.
  const Image filled = filledFrame(plate, holeWeight(21, 3, 4, 0, 17, 3), 1);
  for (int x = 0; x < 10; ++x) EXPECT_TRUE(same(filled.at(x, 1), kSky)) << x;
  for (int x = 11; x < 21; ++x) EXPECT_TRUE(same(filled.at(x, 1), kGrass)) << x;
  for (int c = 0; c < 3; ++c) {
    EXPECT_FLOAT_EQ(filled.at(10, 1)[c], 0.5f * (kSky[c] + kGrass[c])) << c;
  }
}

// A wall with a soft vignette (light in the middle, darker outward by the square of the
// distance): along a row the background bulges across the hole, and the fill follows it from
// the way the row runs at either side, where a straight ramp between the sides would leave the
// middle too dark.
TEST(RowFill, AVignetteBulgesAcrossTheHoleAsAroundIt) {
  const int w = 120, h = 9;
  auto vignette = [](int x, int y) {
    const double dx = (x + 0.5 - 62.0) / 60.0, dy = (y + 0.5 - 4.5) / 60.0;
    const float v = float(0.85 - 0.6 * (dx * dx + dy * dy));
    return Rgba{v, 0.9f * v, 0.7f * v, 1.0f};
  };
  Image plate(w, h, 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) paint(plate, x, y, vignette(x, y));
  }
  const Image filled = filledFrame(plate, holeWeight(w, h, 35, 0, 85, h), 1);
  float worst = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 35; x < 85; ++x) {
      for (int c = 0; c < 3; ++c) {
        worst = std::max(worst, std::fabs(filled.at(x, y)[c] - vignette(x, y)[c]));
      }
    }
  }
  // A straight ramp would miss the middle by 0.6 x (25 / 60)^2 = 0.1; the sides' colours and
  // trends are medians a few pixels out, so the curve is near it, not on it.
  EXPECT_LT(worst, 0.025f);
}

// Beside a step (an edge of the background, a line) the row does not run on smoothly: the
// fill between flat sides stays the straight ramp, whatever lies beyond them.
TEST(RowFill, AStepBesideTheHoleBendsNothing) {
  Image plate(60, 1, 4);
  for (int x = 0; x < 60; ++x) paint(plate, x, 0, x < 15 ? kGrass : kSky);  // 7 px beyond
  const Image filled = filledFrame(plate, holeWeight(60, 1, 22, 0, 40, 1), 1);
  for (int x = 22; x < 40; ++x) EXPECT_TRUE(same(filled.at(x, 0), kSky)) << x;
}

TEST(RowFill, AThinOutlineAtTheEdgeOfTheHoleDoesNotStreak) {
  Image plate(30, 2, 4);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 30; ++x) paint(plate, x, y, x == 8 || x == 9 ? kLine : kSky);
  }
  const Image filled = filledFrame(plate, holeWeight(30, 2, 10, 0, 20, 2), 1);
  for (int x = 10; x < 20; ++x) EXPECT_TRUE(same(filled.at(x, 0), kSky)) << x;
  EXPECT_TRUE(same(filled.at(9, 0), kLine));  // known pixels keep their bits
}

TEST(RowFill, PartialWeightsBlendThePlateWithTheFill) {
  Image plate = landscape(12, 1, -1);  // one row of sky
  paint(plate, 5, 0, kObject);
  paint(plate, 6, 0, kObject);
  Image weight(12, 1, 1, 1.0f);
  weight.at(5, 0)[0] = 0.25f;
  weight.at(6, 0)[0] = 0.0f;
  const Image filled = filledFrame(plate, weight, 1);
  for (int c = 0; c < 4; ++c) {
    EXPECT_FLOAT_EQ(filled.at(5, 0)[c], kObject[c] * 0.25f + 0.75f * kSky[c]) << c;
  }
  EXPECT_TRUE(same(filled.at(6, 0), kSky));
}

// A wall graded darker downwards, each column its own ramp, and a banner hung from the top
// across the whole width: its rows have no known pixel, and their columns continue the wall's
// gradient up to the frame's top (the row fill alone would have had nothing to fill them with).
TEST(RowFill, RowsWithoutAKnownPixelGoOnDownTheirColumns) {
  const int w = 12, h = 160, hem = 90;
  Image plate(w, h, 4);
  auto wall = [&](int x, int y) {
    const float v = 0.8f - 0.002f * float(y) + 0.001f * float(x);
    return Rgba{v, 0.9f * v, 0.7f * v, 1.0f};
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) paint(plate, x, y, y < hem ? kObject : wall(x, y));
  }
  const Image weight = holeWeight(w, h, 0, 0, w, hem);
  const Image filled = filledFrame(plate, weight, 1);
  for (int y = 0; y < hem; ++y) {
    for (int x = 0; x < w; ++x) {
      const Rgba expected = wall(x, y);
      for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(filled.at(x, y)[c], expected[c], 1e-4) << x << "," << y;
    }
  }
}

// A column without any known pixel leaves the push-pull fill to the pixels of such rows in it.
TEST(RowFill, ColumnsWithoutAKnownPixelTakeThePushPullFill) {
  Image plate = landscape(16, 12, 5);
  Image weight = holeWeight(16, 12, 0, 3, 16, 8);          // rows 3..7 wholly unknown
  for (int y = 0; y < 12; ++y) weight.at(4, y)[0] = 0.0f;  // and column 4
  const Image filled = filledFrame(plate, weight, 1);
  const Image smooth = pushPullFill(plate, weight, 1);
  for (int y = 3; y < 8; ++y) {
    EXPECT_EQ(std::memcmp(filled.at(4, y), smooth.at(4, y), 16), 0) << y;
  }
  EXPECT_TRUE(same(filled.at(9, 4), kGrass));  // down the column from the grass beside it
  EXPECT_TRUE(same(filled.at(9, 7), kSky));
  EXPECT_TRUE(same(filled.at(3, 10), kSky));  // the other rows are the row fill's
}

TEST(RowFill, ThreadsChangeNoBit) {
  Image plate = landscape(101, 77, 40);
  Image weight(101, 77, 1, 1.0f);
  for (int y = 0; y < 77; ++y) {
    for (int x = 0; x < 101; ++x) {
      const int dx = x - 50, dy = y - 38;
      if (dx * dx + dy * dy < 900) weight.at(x, y)[0] = float((dx * dx + dy * dy) % 7) / 7.0f;
      if (y % 5 == 0) paint(plate, x, y, kObject);
    }
  }
  const Image one = filledFrame(plate, weight, 1);
  const Image four = filledFrame(plate, weight, 4);
  EXPECT_EQ(std::memcmp(one.pixels.data(), four.pixels.data(), one.pixels.size() * 4), 0);
}

// The fill of a window: the box of the unknown pixels is found, and any window holding it gives
// rowFill's pixels there, bit for bit (rows wholly unknown included); outside it rowFill is the
// plate.
TEST(RowFill, AWindowHoldingTheHoleGivesTheSameFill) {
  Image plate = landscape(40, 30, 12);
  Image weight = holeWeight(40, 30, 10, 5, 30, 25);
  for (int x = 0; x < 40; ++x) weight.at(x, 20)[0] = 0.0f;  // a row without a known pixel
  weight.at(12, 26)[0] = 0.5f;
  EXPECT_TRUE(unknownBox(weight) == (PixelRect{0, 5, 40, 27}));
  EXPECT_TRUE(unknownBox(Image(5, 4, 1, 1.0f)) == (PixelRect{0, 0, 1, 1}));
  const Image whole = filledFrame(plate, weight, 1);
  for (const PixelRect& w : {unknownBox(weight), PixelRect{0, 3, 40, 29}, plate.rect()}) {
    Image patch;
    rowFill(patch, plate, weight, w, 2);
    ASSERT_TRUE(patch.rect() == w);
    for (int y = 0; y < 30; ++y) {
      for (int x = 0; x < 40; ++x) {
        const float* expected = patch.covers(x, y) ? patch.atFrame(x, y) : plate.at(x, y);
        ASSERT_EQ(std::memcmp(whole.at(x, y), expected, 16), 0) << x << "," << y;
      }
    }
  }
}

}  // namespace
}  // namespace crackfx::detail
