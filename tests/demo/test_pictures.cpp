// Unit tests of the demo's pictures: sRGB encoding, area resampling, labels, sheet layout.
#include <gtest/gtest.h>

#include <numeric>

#include "pictures.h"

namespace crackfx::demo {
namespace {

LinearRgb ramp(int w, int h) {
  LinearRgb image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float* p = image.at(x, y);
      p[0] = float(x) / w;
      p[1] = float(y) / h;
      p[2] = float((x * 7 + y * 3) % 5) / 4;
    }
  }
  return image;
}

double mean(const LinearRgb& image, int channel) {
  double sum = 0;
  for (std::size_t i = channel; i < image.rgb.size(); i += 3) sum += image.rgb[i];
  return sum / (double(image.width) * image.height);
}

TEST(DemoPictures, SrgbEncodingFollowsTheStandardCurve) {
  EXPECT_EQ(encodeSrgb(0.0f), 0);
  EXPECT_EQ(encodeSrgb(1.0f), 255);
  EXPECT_EQ(encodeSrgb(-3.0f), 0);
  EXPECT_EQ(encodeSrgb(7.0f), 255);
  EXPECT_EQ(encodeSrgb(0.18f), 118);      // mid grey
  EXPECT_EQ(encodeSrgb(0.0031308f), 10);  // the end of the linear toe: 12.92 x 0.0031308 x 255
  EXPECT_EQ(encodeSrgb(0.5f), 188);
}

TEST(DemoPictures, AreaResampleKeepsTheMeanAndConstants) {
  const LinearRgb image = ramp(97, 61);
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{48, 30}, {13, 7}, {97, 61}, {1, 1}}) {
    const LinearRgb small = resample(image, w, h);
    ASSERT_EQ(small.width, w);
    ASSERT_EQ(small.height, h);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean(small, c), mean(image, c), 1e-5) << w;
  }
  LinearRgb flat(40, 20);
  std::fill(flat.rgb.begin(), flat.rgb.end(), 0.25f);
  for (float v : resample(flat, 7, 3).rgb) EXPECT_NEAR(v, 0.25f, 1e-6);
}

TEST(DemoPictures, HalvingAveragesPixelPairs) {
  LinearRgb image(4, 2);
  for (int x = 0; x < 4; ++x) {
    for (int y = 0; y < 2; ++y) image.at(x, y)[0] = float(x + 4 * y);
  }
  const LinearRgb half = resample(image, 2, 1);
  EXPECT_FLOAT_EQ(half.at(0, 0)[0], (0 + 1 + 4 + 5) / 4.0f);
  EXPECT_FLOAT_EQ(half.at(1, 0)[0], (2 + 3 + 6 + 7) / 4.0f);
}

TEST(DemoPictures, FitWidthKeepsTheAspectAndNeverEnlarges) {
  int w = 0, h = 0;
  fitWidth(960, 540, 480, &w, &h);
  EXPECT_EQ(w, 480);
  EXPECT_EQ(h, 270);
  fitWidth(320, 180, 480, &w, &h);
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 180);
}

TEST(DemoPictures, LabelDrawsWhiteDigitsOnADarkBox) {
  Picture p(60, 30, 128);
  drawLabel(p, 2, 3, 2, "108");
  int white = 0, dark = 0, untouched = 0;
  for (int y = 0; y < p.height; ++y) {
    for (int x = 0; x < p.width; ++x) {
      const std::uint8_t v = p.at(x, y)[0];
      const bool inBox = x >= 2 && x < 2 + 3 * 12 - 2 + 4 && y >= 3 && y < 3 + 14 + 4;
      if (!inBox) {
        untouched += v == 128;
        EXPECT_EQ(v, 128) << x << "," << y;
      } else {
        white += v == 255;
        dark += v == 0x1f;
      }
    }
  }
  // "1" lights 10 cells of the 5x7 grid, "0" (slashed) 19, "8" 17; each cell is 2x2 pixels.
  EXPECT_EQ(white, 4 * (10 + 19 + 17));
  EXPECT_GT(dark, white);
  EXPECT_GT(untouched, 0);
  // Different numbers look different.
  Picture q(60, 30, 128);
  drawLabel(q, 2, 3, 2, "109");
  EXPECT_NE(p.bytes, q.bytes);
}

TEST(DemoPictures, SheetLayoutFoldsNineFramesIntoThreeRows) {
  const SheetLayout l = layoutSheet(9, 960, 540, 1440);
  EXPECT_EQ(l.columns, 3);
  EXPECT_EQ(l.rows, 3);
  EXPECT_LE(l.width, 1440);
  EXPECT_GE(l.width, 1440 - 3);
  EXPECT_NEAR(double(l.cellWidth) / l.cellHeight, 960.0 / 540.0, 0.02);
  EXPECT_EQ(l.height, 3 * l.cellHeight + 4 * l.gutter);
  EXPECT_EQ(l.cellX(4), l.gutter + l.cellWidth + l.gutter);
  EXPECT_EQ(l.cellY(4), l.cellX(4) - l.cellWidth + l.cellHeight);
  const SheetLayout strip = layoutSheet(3, 320, 180, 960);
  EXPECT_EQ(strip.columns, 3);
  EXPECT_EQ(strip.rows, 1);
  const SheetLayout eight = layoutSheet(8, 320, 180, 960);
  EXPECT_EQ(eight.columns * eight.rows >= 8, true);
  EXPECT_EQ(eight.rows, 3);
}

TEST(DemoPictures, ContactSheetPlacesEachFrameInItsCell) {
  std::vector<LinearRgb> frames;
  for (int i = 0; i < 4; ++i) {
    LinearRgb f(64, 36);
    std::fill(f.rgb.begin(), f.rgb.end(), 0.05f * float(i + 1));
    frames.push_back(f);
  }
  const Picture sheet = contactSheet(frames, {1, 2, 3, 4}, 300);
  const SheetLayout l = layoutSheet(4, 64, 36, 300);
  ASSERT_EQ(sheet.width, l.width);
  ASSERT_EQ(sheet.height, l.height);
  for (int i = 0; i < 4; ++i) {
    // The bottom-right corner of each cell, clear of the label, has that frame's level.
    const std::uint8_t* p = sheet.at(l.cellX(i) + l.cellWidth - 2, l.cellY(i) + l.cellHeight - 2);
    EXPECT_EQ(p[0], encodeSrgb(0.05f * float(i + 1))) << i;
  }
  EXPECT_EQ(sheet.at(0, 0)[0], 0x1f);  // the gutter
}

}  // namespace
}  // namespace crackfx::demo
