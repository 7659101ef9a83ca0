// The measures on images whose answer is known.
#include <gtest/gtest.h>

#include <cmath>

#include "measures.h"

namespace crackfx::art {
namespace {

Plane rgba(int w, int h, float r, float g, float b) {
  Plane p(w, h, 4);
  for (std::size_t i = 0; i < p.pixelCount(); ++i) {
    float* s = p.samples.data() + 4 * i;
    s[0] = r, s[1] = g, s[2] = b, s[3] = 1;
  }
  return p;
}

// A clean background that is not flat: every pixel its own colour.
Plane gradientBackground(int w, int h) {
  Plane p(w, h, 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float* s = p.at(x, y);
      s[0] = 0.2f + 0.01f * x, s[1] = 0.3f + 0.005f * y, s[2] = 0.5f, s[3] = 1;
    }
  }
  return p;
}

Plane box(int w, int h, int x1, int y1, int x2, int y2, float value = 1) {
  Plane p(w, h, 1);
  for (int y = y1; y < y2; ++y) {
    for (int x = x1; x < x2; ++x) *p.at(x, y) = value;
  }
  return p;
}

long long count(const Plane& mask) {
  long long n = 0;
  for (float v : mask.samples) n += v > 0 ? 1 : 0;
  return n;
}

TEST(HoleMask, OnePixelGrowsToTheLatticePointsOfADisc) {
  const Plane dot = box(40, 40, 20, 20, 21, 21);
  const Plane none(40, 40, 1);
  // Lattice points within 6 of a point: 113 (the Gauss circle count N(6)).
  EXPECT_EQ(count(holeMask(dot, none, 6.0)), 113);
  EXPECT_EQ(count(holeMask(none, dot, 6.0)), 113);
  EXPECT_EQ(count(holeMask(dot, none, 0.0)), 1);
}

TEST(HoleMask, GrowingTheBorderEqualsGrowingEveryPixel) {
  // A blob with a hole, soft values included: grown from its border it must be what growing
  // every covered pixel gives.
  Plane front(48, 36, 1), back(48, 36, 1);
  for (int y = 0; y < 36; ++y) {
    for (int x = 0; x < 48; ++x) {
      const double r = std::hypot(x - 20.0, y - 17.0);
      if (r < 12 && r > 4) *front.at(x, y) = r > 11 ? 0.3f : 1.0f;
      if (x > 30 && x < 36 && y > 5 && y < 9) *back.at(x, y) = 0.01f;
    }
  }
  const double radius = 3.5;
  const Plane grown = holeMask(front, back, radius);
  for (int y = 0; y < 36; ++y) {
    for (int x = 0; x < 48; ++x) {
      bool near = false;
      for (int v = 0; v < 36 && !near; ++v) {
        for (int u = 0; u < 48 && !near; ++u) {
          const bool covered = *front.at(u, v) > 0 || *back.at(u, v) > 0;
          near = covered && (u - x) * (u - x) + (v - y) * (v - y) <= radius * radius;
        }
      }
      ASSERT_EQ(*grown.at(x, y) > 0, near) << x << "," << y;
    }
  }
}

TEST(HoleMask, AddsThePaintedShadowAfterGrowing) {
  const Plane dot = box(40, 40, 5, 5, 6, 6), none(40, 40, 1);
  const Plane shadow = box(40, 40, 30, 30, 35, 32, 0.2f);
  EXPECT_EQ(count(holeMask(dot, none, 2.0, &shadow)), 13 + 10);
}

TEST(HoleMask, RadiusIsSixPixelsAtFiveTwelveLines) {
  EXPECT_DOUBLE_EQ(holeRadius(512), 6.0);
  EXPECT_DOUBLE_EQ(holeRadius(1024), 12.0);
}

TEST(HoleShareTest, AFrameEqualToTheCleanBackgroundMeasuresZero) {
  const Plane clean = gradientBackground(32, 24);
  const Plane hole = box(32, 24, 4, 4, 28, 20);
  const HoleShare s = holeShare(hole, clean, clean, Plane(), Plane());
  EXPECT_EQ(s.hole, 24 * 16);
  EXPECT_EQ(s.counted, 24 * 16);
  EXPECT_EQ(s.differing, 0);
  EXPECT_EQ(s.share(), 0.0);
}

TEST(HoleShareTest, AKnownWrongPatchMeasuresItsShare) {
  const Plane clean = gradientBackground(32, 24);
  const Plane hole = box(32, 24, 4, 4, 24, 24);  // 20 x 20 = 400 pixels
  Plane frame = clean;
  // 6 x 5 pixels off by 0.07 (summed over RGB), 10 more off by 0.05 (not visible), and a
  // patch outside the hole that must not count.
  for (int y = 10; y < 15; ++y) {
    for (int x = 8; x < 14; ++x) frame.at(x, y)[1] += 0.07f;
  }
  for (int x = 4; x < 14; ++x) frame.at(x, 20)[0] += 0.05f;
  for (int y = 0; y < 4; ++y) frame.at(30, y)[2] = 0;
  const HoleShare s = holeShare(hole, frame, clean, Plane(), Plane());
  EXPECT_EQ(s.counted, 400);
  EXPECT_EQ(s.differing, 30);
  EXPECT_DOUBLE_EQ(s.share(), 30.0 / 400.0);
}

TEST(HoleShareTest, DifferencesAddOverTheThreeChannels) {
  const Plane clean = rgba(4, 4, 0.5f, 0.5f, 0.5f);
  const Plane hole = box(4, 4, 0, 0, 4, 4);
  Plane frame = clean;
  float* p = frame.at(1, 1);
  p[0] += 0.025f, p[1] -= 0.025f, p[2] += 0.025f;  // 0.075 in all: visible
  frame.at(2, 2)[3] = 0;                           // alpha is not compared
  EXPECT_EQ(holeShare(hole, frame, clean, Plane(), Plane()).differing, 1);
}

TEST(HoleShareTest, PixelsUnderPiecesOrComputedShadowsAreLeftOut) {
  const Plane clean = gradientBackground(32, 24);
  const Plane hole = box(32, 24, 0, 0, 20, 20);  // 400 pixels
  Plane frame = clean;
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 10; ++x) frame.at(x, y)[0] = 0;  // 200 wrong pixels
  }
  // A piece over 50 of them (any coverage leaves a pixel out), a computed shadow over 30
  // others and 20 right ones.
  const Plane pieces = box(32, 24, 0, 0, 10, 5, 0.004f);
  Plane shadow = box(32, 24, 0, 5, 10, 8, 0.5f);
  for (int x = 10; x < 30; ++x) *shadow.at(x, 19) = 1;
  const HoleShare s = holeShare(hole, frame, clean, pieces, shadow);
  EXPECT_EQ(s.hole, 400);
  EXPECT_EQ(s.counted, 400 - 50 - 30 - 10);  // the shadow row covers 10 hole pixels
  EXPECT_EQ(s.differing, 200 - 50 - 30);
  EXPECT_DOUBLE_EQ(s.leftOut(), 90.0 / 400.0);
}

TEST(HoleShareTest, AHoleThatIsAllCoveredMeasuresZeroOfNothing) {
  const Plane clean = gradientBackground(8, 8), hole = box(8, 8, 0, 0, 8, 8);
  const Plane pieces = box(8, 8, 0, 0, 8, 8);
  const HoleShare s = holeShare(hole, rgba(8, 8, 0, 0, 0), clean, pieces, Plane());
  EXPECT_EQ(s.counted, 0);
  EXPECT_EQ(s.share(), 0.0);
  EXPECT_EQ(s.leftOut(), 1.0);
}

TEST(CrackPhaseTest, FirstChangedAndFirstMovingFrames) {
  const Plane plate = gradientBackground(8, 8);
  Plane cracked = plate;
  cracked.at(3, 3)[2] += 1e-3f;  // one sample is enough
  EXPECT_FALSE(differs(plate, plate));
  EXPECT_TRUE(differs(plate, cracked));
  Plane still(8, 8, 2), moving(8, 8, 2);
  moving.at(7, 0)[0] = 3, moving.at(7, 0)[1] = -4;
  EXPECT_EQ(largestMotion(still), 0.0f);
  EXPECT_EQ(largestMotion(moving), 5.0f);

  CrackPhase p;
  for (int f = 10; f < 30; ++f) {
    p.see(f, differs(plate, f >= 13 ? cracked : plate),
          largestMotion(f >= 21 ? moving : still) > 0);
  }
  ASSERT_TRUE(p.complete());
  EXPECT_EQ(p.firstCracked, 13);
  EXPECT_EQ(p.firstMoving, 21);
  EXPECT_EQ(p.length(), 8);
}

TEST(CrackPhaseTest, NoMotionInTheSweepIsIncomplete) {
  CrackPhase p;
  for (int f = 0; f < 5; ++f) p.see(f, f >= 1, false);
  EXPECT_EQ(p.firstCracked, 1);
  EXPECT_EQ(p.firstMoving, -1);
  EXPECT_FALSE(p.complete());
}

// Each pixel of `p` as a 2 x 2 block.
Plane doubled(const Plane& p) {
  Plane out(2 * p.width, 2 * p.height, p.channels);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      std::copy_n(p.at(x / 2, y / 2), p.channels, out.at(x, y));
    }
  }
  return out;
}

TEST(Resolution, ABlockDoubledPictureDownsizesToItself) {
  const Plane p = gradientBackground(10, 6);
  const Plane back = boxDownsize2(doubled(p));
  ASSERT_TRUE(back.sameSize(p));
  const PictureDifference d = comparePictures(back, p);
  EXPECT_EQ(d.meanAbsolute, 0.0);
  EXPECT_EQ(d.shareOver, 0.0);
  EXPECT_FLOAT_EQ(boxDownsize2(box(4, 4, 0, 0, 1, 1)).at(0, 0)[0], 0.25f);
}

TEST(Resolution, AKnownDifferenceMeasuresItsMeanAndShare) {
  const Plane a = rgba(10, 10, 0.5f, 0.5f, 0.5f);
  Plane b = a;
  b.at(2, 3)[0] += 0.3f;   // visible
  b.at(4, 4)[1] += 0.03f;  // not
  const PictureDifference d = comparePictures(a, b);
  EXPECT_NEAR(d.meanAbsolute, (0.3 + 0.03) / 300.0, 1e-9);
  EXPECT_DOUBLE_EQ(d.shareOver, 0.01);
}

TEST(Resolution, CropKeepsTheBottomLeftPixels) {
  const Plane p = gradientBackground(9, 5);
  const Plane c = crop(p, 4, 3);
  EXPECT_EQ(c.width, 4);
  EXPECT_EQ(c.at(3, 2)[0], p.at(3, 2)[0]);
  EXPECT_EQ(c.at(3, 2)[1], p.at(3, 2)[1]);
}

// Piece ids: -1 left of x = 2, then cells of four columns, numbered from `first`.
Plane cellIds(int w, int h, int first) {
  Plane p(w, h, 1, -1.0f);
  for (int y = 0; y < h; ++y) {
    for (int x = 2; x < w; ++x) *p.at(x, y) = float(first + (x - 2) / 4);
  }
  return p;
}

TEST(Resolution, TheSameCellsAgreeAndRenumberedCellsMatch) {
  const Plane small = cellIds(14, 6, 0);
  const CellAgreement same = compareCells(small, doubled(small));
  EXPECT_EQ(same.compared, 12 * 6);
  EXPECT_EQ(same.sameIds, 1.0);
  EXPECT_EQ(same.matched, 1.0);
  const CellAgreement renumbered = compareCells(small, doubled(cellIds(14, 6, 7)));
  EXPECT_EQ(renumbered.sameIds, 0.0);
  EXPECT_EQ(renumbered.matched, 1.0);
}

TEST(Resolution, OtherCellsDisagreeAndBordersAreSkipped) {
  const Plane small = cellIds(14, 6, 0);
  // The larger's cells four large pixels (two small ones) to the right: blocks at small
  // columns 4, 8 and 12 hold two ids and are skipped; of the 9 compared columns (2, 3, 5, 6, 7,
  // 9, 10, 11, 13) three have the same id, and matching each small cell to the large one it
  // overlaps most makes five agree.
  Plane large(28, 12, 1, -1.0f);
  for (int y = 0; y < 12; ++y) {
    for (int x = 9; x < 28; ++x) *large.at(x, y) = float((x - 9) / 8);
  }
  const CellAgreement c = compareCells(small, large);
  EXPECT_EQ(c.compared, 9 * 6);
  EXPECT_DOUBLE_EQ(c.sameIds, 3.0 / 9.0);
  EXPECT_DOUBLE_EQ(c.matched, 5.0 / 9.0);
  // A piece on one side only never agrees.
  Plane none(14, 6, 1, -1.0f);
  const CellAgreement missing = compareCells(none, doubled(small));
  EXPECT_EQ(missing.compared, 12 * 6);
  EXPECT_EQ(missing.sameIds, 0.0);
  EXPECT_EQ(missing.matched, 0.0);
}

}  // namespace
}  // namespace crackfx::art
