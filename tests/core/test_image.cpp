#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "crackfx/geometry.h"
#include "crackfx/image.h"
#include "crackfx/rng.h"

namespace crackfx {
namespace {

TEST(Image, MatteFromTakesAlphaOfRgbaAndFirstChannelOtherwise) {
  Image rgba(2, 1, 4);
  rgba.at(1, 0)[3] = 0.25f;
  rgba.at(1, 0)[0] = 0.75f;
  EXPECT_FLOAT_EQ(matteFrom(rgba).at(1, 0)[0], 0.25f);
  Image grey(2, 1, 1);
  grey.at(0, 0)[0] = 0.5f;
  EXPECT_FLOAT_EQ(matteFrom(grey).at(0, 0)[0], 0.5f);
}

// A borrowed image reads the lender's samples in place; any copy owns its samples.
TEST(Image, BorrowedImagesReadInPlaceAndCopiesOwnTheirSamples) {
  std::vector<float> samples(3 * 2 * 4);
  for (std::size_t i = 0; i < samples.size(); ++i) samples[i] = float(i);
  const Image borrowed = Image::borrow(samples.data(), 3, 2, 4);
  EXPECT_TRUE(borrowed.borrowed());
  EXPECT_EQ(borrowed.data(), samples.data());
  EXPECT_EQ(borrowed.at(2, 1)[3], 23.0f);
  const Image copy = borrowed;
  Image assigned(1, 1, 1);
  assigned = borrowed;
  samples[23] = -1.0f;  // the lender changes: the borrower sees it, the copies do not
  EXPECT_EQ(borrowed.at(2, 1)[3], -1.0f);
  for (const Image* c : {&copy, static_cast<const Image*>(&assigned)}) {
    EXPECT_FALSE(c->borrowed());
    ASSERT_EQ(c->pixels.size(), samples.size());
    EXPECT_EQ(c->at(2, 1)[3], 23.0f);
    EXPECT_EQ(c->at(1, 0)[2], 6.0f);
  }
  Image owned = copy;
  owned.at(2, 1)[3] = -1.0f;
  EXPECT_EQ(hashImage(owned), hashImage(borrowed));  // the hash is of the content
  EXPECT_EQ(matteFrom(borrowed).at(2, 1)[0], -1.0f);
}

TEST(Image, HashChangesWithOneBitOfOnePixel) {
  Image a(8, 8, 4, 0.5f);
  Image b = a;
  EXPECT_EQ(hashImage(a), hashImage(b));
  b.at(7, 7)[3] = std::nextafter(0.5f, 1.0f);
  EXPECT_NE(hashImage(a), hashImage(b));
  Image c(4, 16, 4, 0.5f);  // same pixel count, other shape
  EXPECT_NE(hashImage(a), hashImage(c));
}

// An image over a rectangle of the frame: its own indices start at the rectangle's corner, its
// copies and mattes keep the place, and the place is part of its identity.
TEST(Image, APlacedImageCoversItsRectangleAndKeepsItThroughCopies) {
  Image placed(PixelRect{10, 20, 13, 22}, 4);
  EXPECT_EQ(placed.width, 3);
  EXPECT_EQ(placed.height, 2);
  EXPECT_TRUE(placed.covers(10, 20));
  EXPECT_TRUE(placed.covers(12, 21));
  EXPECT_FALSE(placed.covers(13, 21));
  EXPECT_FALSE(placed.covers(9, 20));
  placed.atFrame(12, 21)[3] = 0.5f;
  EXPECT_EQ(placed.at(2, 1)[3], 0.5f);
  const Image copy = placed;
  EXPECT_TRUE(copy.rect() == (PixelRect{10, 20, 13, 22}));
  EXPECT_EQ(matteFrom(copy).atFrame(12, 21)[0], 0.5f);
  EXPECT_TRUE(ImageView::of(placed).at(12, 21) == placed.atFrame(12, 21));
  Image atOrigin = placed;
  atOrigin.x0 = atOrigin.y0 = 0;
  EXPECT_NE(hashImage(atOrigin), hashImage(placed));
  EXPECT_TRUE(Image(3, 2, 4).rect() == (PixelRect{0, 0, 3, 2}));
}

TEST(Geometry, AreaAndCentroidOfSquareWithHole) {
  Polygon p;
  p.outer = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  p.holes.push_back({{2, 2}, {2, 4}, {4, 4}, {4, 2}});
  EXPECT_DOUBLE_EQ(area(p), 96.0);
  const Vec2 c = centroid(p);
  EXPECT_NEAR(c.x, (5.0 * 100 - 3.0 * 4) / 96.0, 1e-12);
  EXPECT_TRUE(contains(p, {5, 5}));
  EXPECT_FALSE(contains(p, {3, 3}));
  EXPECT_FALSE(contains(p, {11, 5}));
}

TEST(Rng, KeyedValuesDependOnlyOnTheirKey) {
  EXPECT_EQ(uniform01(7, kStreamSites, 3), uniform01(7, kStreamSites, 3));
  EXPECT_NE(uniform01(7, kStreamSites, 3), uniform01(7, kStreamSites, 4));
  EXPECT_NE(uniform01(7, kStreamSites, 3), uniform01(7, kStreamZig, 3));
  // Pinned value: a change here changes every procedural result of every user.
  EXPECT_EQ(hashKey(1, 2, 3), 0xd0734750fde362b3ull);
  double lo = 1, hi = 0;
  for (int i = 0; i < 10000; ++i) {
    const double u = uniform01(1, kStreamSites, i);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_LT(lo, 0.001);
  EXPECT_GT(hi, 0.999);
}

}  // namespace
}  // namespace crackfx
