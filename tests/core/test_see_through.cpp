// A matte partly transparent over the object (glass: a body at one half, a rim at 1) is said,
// naming its clip and the fix; antialiased, feathered and binary edges are not taken for one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "effect/see_through.h"

namespace crackfx {
namespace {

constexpr int kW = 96, kH = 64;

Image matte(const std::function<float(double x, double y)>& value) {
  Image m(kW, kH, 1);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) m.at(x, y)[0] = value(x + 0.5, y + 0.5);
  }
  return m;
}

// The distance to a disc's edge, negative inside: the disc of radius 24 in the frame's middle.
double edge(double x, double y) {
  return std::hypot(x - 48, y - 32) - 24;
}

// A glass: the disc at one half, its rim 3 pixels wide at 1, antialiased over a pixel.
float glass(double x, double y) {
  const double d = edge(x, y);
  const float cover = float(std::clamp(0.5 - d, 0.0, 1.0));
  return d < -3 ? 0.5f : cover;
}

TEST(SeeThrough, AGlassAtOneHalfIsSaidWithItsClipAndTheFix) {
  const std::string w = seeThroughWarning(matte(glass), "BackMatte");
  EXPECT_NE(w.find("BackMatte is partly transparent over"), std::string::npos) << w;
  EXPECT_NE(w.find("make BackMatte 1 over the whole object"), std::string::npos) << w;
}

TEST(SeeThrough, SoftFeatheredAndBinaryEdgesAreNot) {
  auto soft = [](double x, double y) { return float(std::clamp(0.5 - edge(x, y), 0.0, 1.0)); };
  auto feathered = [](double x, double y) {  // a smoothstep ramp 10 pixels wide
    const double t = std::clamp(0.5 - edge(x, y) / 10, 0.0, 1.0);
    return float(t * t * (3 - 2 * t));
  };
  auto binary = [](double x, double y) { return edge(x, y) < 0 ? 1.0f : 0.0f; };
  for (const auto& m : {matte(soft), matte(feathered), matte(binary)}) {
    EXPECT_EQ(seeThroughWarning(m, "FrontMatte"), "");
  }
}

TEST(SeeThrough, AnEmptyMatteIsNot) {
  EXPECT_EQ(seeThroughWarning(matte([](double, double) { return 0.0f; }), "FrontMatte"), "");
  EXPECT_EQ(seeThroughWarning(Image(), "FrontMatte"), "");
}

}  // namespace
}  // namespace crackfx
