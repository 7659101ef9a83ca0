// Unit tests of the demo drawing kit: distances of the primitives, and the block-skipping
// rasteriser against plain per-pixel evaluation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include "draw2d.h"

namespace crackfx::demo {
namespace {

// Nearest distance to an ellipse by dense sampling of its outline.
double sampledEllipseDistance(V2 p, double rx, double ry) {
  double best = 1e9;
  for (int i = 0; i < 100000; ++i) {
    const double t = 2 * 3.14159265358979 * i / 100000;
    best = std::min(best, length(p - V2{rx * std::cos(t), ry * std::sin(t)}));
  }
  return (p.x * p.x) / (rx * rx) + (p.y * p.y) / (ry * ry) < 1 ? -best : best;
}

TEST(Draw2d, EllipseDistanceMatchesSampledOutline) {
  const Shape e = ellipse({0, 0}, 0.3, 0.085);
  for (const V2 p : {V2{0, 0}, V2{0.31, 0.0}, V2{0.25, 0.06}, V2{-0.1, -0.09}, V2{0.5, 0.3},
                     V2{0.29, -0.01}, V2{0.0, 0.2}}) {
    EXPECT_NEAR(e(p), sampledEllipseDistance(p, 0.3, 0.085), 5e-5) << p.x << "," << p.y;
  }
}

TEST(Draw2d, PrimitiveDistances) {
  EXPECT_NEAR(circle({1, 1}, 0.5)({1, 2}), 0.5, 1e-12);
  EXPECT_NEAR(box({0, 0}, {1, 0.5})({0, 0}), -0.5, 1e-12);
  EXPECT_NEAR(box({0, 0}, {1, 0.5})({2, 0}), 1.0, 1e-12);
  EXPECT_NEAR(capsule({0, 0}, {1, 0}, 0.1)({0.5, 0.3}), 0.2, 1e-12);
  EXPECT_NEAR(taperedCapsule({0, 0}, 0.2, {0, 1}, 0.2)({0.5, 0.5}), 0.3, 1e-12);
  EXPECT_NEAR(taperedCapsule({0, 0}, 0.3, {0, 1}, 0.1)({0, -0.5}), 0.2, 1e-12);
  const Shape square = polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  EXPECT_NEAR(square({0.5, 0.5}), -0.5, 1e-12);
  EXPECT_NEAR(square({2, 0.5}), 1.0, 1e-12);
  EXPECT_NEAR(subtract(circle({0, 0}, 1), circle({0, 0}, 0.5))({0, 0}), 0.5, 1e-12);
  EXPECT_NEAR(outline(circle({0, 0}, 1), 0.2)({0, 1}), -0.1, 1e-12);
}

// The rasteriser skips blocks far from the edge; its coverage must equal evaluating every pixel.
TEST(Draw2d, RasteriserEqualsPerPixelCoverage) {
  const Frame frame = Frame::of(173, 97);  // odd sizes: partial blocks at the edges
  const V2 light{-0.6, 0.8};
  const std::vector<Shape> shapes = {
      ellipse({0.05, 0.5}, 0.4, 0.12),
      shadeAway(unite({circle({-0.2, 0.5}, 0.2), circle({0.1, 0.55}, 0.25)}), light, 0.1),
      subtract(box({0, 0.5}, {0.5, 0.3}, 0.05), ellipse({0, 0.5}, 0.3, 0.1)),
      outline(polygon({{-0.6, 0.1}, {0.5, 0.2}, {0.1, 0.9}}), 0.02),
      taperedCapsule({-0.7, 0.2}, 0.1, {0.6, 0.8}, 0.03),
      below(0.37),
  };
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    for (double softness : {1.0, 6.0}) {
      DemoImage fast(frame.width, frame.height, 1);
      cover(frame, fast, shapes[i], softness);
      int mismatches = 0, partial = 0;
      for (int y = 0; y < frame.height; ++y) {
        for (int x = 0; x < frame.width; ++x) {
          const double d = shapes[i](frame.toScene(x + 0.5, y + 0.5)) * frame.unit;
          const float expected = float(std::clamp(0.5 - d / softness, 0.0, 1.0));
          mismatches += fast.at(x, y)[0] != expected;
          partial += expected > 0 && expected < 1;
        }
      }
      EXPECT_EQ(mismatches, 0) << "shape " << i << " softness " << softness;
      EXPECT_GT(partial, 0) << "shape " << i << " has an antialiased edge in the frame";
    }
  }
}

// Coverage of a shape, evaluated exactly at every pixel.
DemoImage exactCoverage(const Frame& frame, const std::function<double(V2)>& distance,
                        double softness) {
  DemoImage out(frame.width, frame.height, 1);
  for (int y = 0; y < frame.height; ++y) {
    for (int x = 0; x < frame.width; ++x) {
      const double d = distance(frame.toScene(x + 0.5, y + 0.5)) * frame.unit;
      out.at(x, y)[0] = float(std::clamp(0.5 - d / softness, 0.0, 1.0));
    }
  }
  return out;
}

// Unions skip parts by their bounds and ask parts for less precision far from the edge; with
// parts whose distance is below their bounds' (intersections, differences) the result must
// still be the plain minimum over all parts, evaluated exactly.
TEST(Draw2d, UnionCoverageEqualsTheMinimumOverAllParts) {
  const std::vector<Shape> parts = {
      subtract(intersect(circle({0, 0.5}, 0.25), above(0.55)), ellipse({0, 0.45}, 0.2, 0.15)),
      ellipse({-0.02, 0.8}, 0.2, 0.08),
      taperedCapsule({-0.1, 0.8}, 0.09, {0.2, 0.9}, 0.04),
      polygon({{0.3, 0.1}, {0.6, 0.2}, {0.4, 0.5}}),
      shadeAway(circle({-0.5, 0.3}, 0.12), {-0.6, 0.8}, 0.05),
  };
  auto plainMinimum = [&](V2 p) {
    double d = 1e9;
    for (const Shape& s : parts) d = std::min(d, s(p));
    return d;
  };
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{320, 180}, {173, 97}, {960, 540}}) {
    const Frame frame = Frame::of(w, h);
    for (double softness : {1.0, 6.0}) {
      DemoImage fast(w, h, 1);
      cover(frame, fast, grow(unite(parts), 0.0024), softness);
      const DemoImage expected = exactCoverage(
          frame, [&](V2 p) { return plainMinimum(p) - 0.0024; }, softness);
      int mismatches = 0;
      for (std::size_t i = 0; i < fast.pixels.size(); ++i) {
        mismatches += fast.pixels[i] != expected.pixels[i];
      }
      EXPECT_EQ(mismatches, 0) << w << "x" << h << " softness " << softness;
    }
  }
}

TEST(Draw2d, FrameKeepsTheSafeAreaWholeAndCentred) {
  const Frame wide = Frame::of(1920, 1080), square = Frame::of(500, 500);
  EXPECT_DOUBLE_EQ(wide.unit, 1080);
  EXPECT_DOUBLE_EQ(wide.toPixel({0, 0}).y, 0);
  EXPECT_DOUBLE_EQ(square.unit, 500 * 9.0 / 16.0);
  EXPECT_DOUBLE_EQ(square.toPixel({0, 0.5}).y, 250);
  EXPECT_DOUBLE_EQ(square.toPixel({0, 0.5}).x, 250);
}

TEST(Draw2d, SrgbDecodesToLinear) {
  EXPECT_FLOAT_EQ(srgb(0xffffff).r, 1.0f);
  EXPECT_FLOAT_EQ(srgb(0x000000).g, 0.0f);
  EXPECT_NEAR(srgb(0x808080).b, 0.2158605, 1e-6);
}

}  // namespace
}  // namespace crackfx::demo
