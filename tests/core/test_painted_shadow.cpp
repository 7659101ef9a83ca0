// The light estimated from a painted shadow, on shadows with a known answer: a flat object (one
// matte on its ground plane) under a directional light, its whole shadow painted.
#include <gtest/gtest.h>

#include <cmath>

#include "crack_scenes.h"
#include "crackfx/camera.h"
#include "crackfx/layers.h"
#include "layers/painted_shadow.h"
#include "render/render_shade.h"

namespace crackfx {
namespace {

constexpr int kW = 320, kH = 240;

// A flat object standing on the ground: an upright ellipse in the frame, its camera from the
// default handles, the shadow it casts under `light`, painted over a grey background `darkness`
// dark (the matte covers the whole shadow, also where the object hides it).
struct FlatObject {
  Layers layers;
  Camera camera;
  Image plate;

  FlatObject(double azimuth, double elevation, double darkness) {
    const auto shape = test::ellipse({150, 95}, 40, 60);
    layers.width = kW;
    layers.height = kH;
    layers.matte[kFrontLayer] = test::matteOf(shape, kW, kH);
    CameraParams c = defaultCameraParams();
    c.horizonY = 0.7 * kH;
    Box2 bounds;
    bounds.extend({110, 35});
    bounds.extend({190, 155});
    EXPECT_TRUE(buildCamera(c, kW, kH, bounds, camera).ok());
    LightParams light;
    light.azimuthDegrees = azimuth;
    light.elevationDegrees = elevation;
    const Vec3 toLight = render::towardLight(light);
    layers.shadowMatte = Image(kW, kH, 1);
    layers.background = Image(kW, kH, 4, 0.5f);
    plate = layers.background;
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        const float s = shadowAt(shape, toLight, x, y);
        layers.shadowMatte.at(x, y)[0] = s;
        const float o = layers.matte[kFrontLayer].at(x, y)[0];
        for (int k = 0; k < 3; ++k) plate.at(x, y)[k] = 0.5f * (1.0f - float(darkness) * s);
        for (int k = 0; k < 3; ++k) plate.at(x, y)[k] = plate.at(x, y)[k] * (1 - o) + 0.9f * o;
      }
    }
  }

  // 4x4 samples: the ground point seen, traced towards the light onto the object's plane.
  float shadowAt(const test::Shape& shape, Vec3 toLight, int x, int y) const {
    int in = 0;
    for (int sy = 0; sy < 4; ++sy) {
      for (int sx = 0; sx < 4; ++sx) {
        const Ray r = camera.ray({x + (sx + 0.5) / 4, y + (sy + 0.5) / 4});
        if (!(r.direction.y < 0)) continue;
        const Vec3 g = r.origin + r.direction * (-camera.position.y / r.direction.y);
        const double s = (-camera.floorDepth - g.z) / toLight.z;
        if (!(s > 0)) continue;
        const Vec3 h = g + toLight * s;
        in += shape(camera.project(h)) ? 1 : 0;
      }
    }
    return float(in) / 16.0f;
  }
};

double angleDifference(double a, double b) {
  return std::fabs(std::remainder(a - b, 360.0));
}

TEST(PaintedShadow, TheLightOfAFlatObjectsWholeShadowIsFound) {
  struct Case {
    double azimuth, elevation;
  };
  for (Case c : {Case{-40, 45}, Case{30, 35}, Case{150, 55}, Case{-120, 50}, Case{0, 60}}) {
    const FlatObject object(c.azimuth, c.elevation, 0.6);
    const shadow::PaintedLight light =
        shadow::estimateLight(object.camera, object.layers, object.plate, nullptr);
    EXPECT_TRUE(light.warning.empty()) << light.warning;
    ASSERT_TRUE(light.hasDirection);
    // The shadow is sampled by pixels (azimuth found to 0.02 degrees here), and the object's
    // centroid on screen is not quite its centroid on its plane (perspective: the elevation
    // comes out 0.4 degrees high here).
    EXPECT_LT(angleDifference(light.azimuthDegrees, c.azimuth), 0.5) << c.azimuth;
    EXPECT_NEAR(light.elevationDegrees, c.elevation, 1.0) << c.azimuth;
    ASSERT_TRUE(light.hasDarkness);
    // Over a flat grey outside the object the painting is exactly clean x (1 - 0.6 matte).
    EXPECT_NEAR(light.darkness, 0.6, 1e-6) << c.azimuth;
  }
}

TEST(PaintedShadow, ALightRightOverheadGivesTheHighestElevation) {
  FlatObject object(-40, 45, 0.5);
  // A shadow centred under the object's centroid.
  const Vec3 c = object.camera.onDepthPlane({150, 95}, object.camera.floorDepth);
  const Vec2 foot = object.camera.project({c.x, 0, c.z});
  object.layers.shadowMatte = test::matteOf(test::ellipse(foot, 50, 4), kW, kH);
  const shadow::PaintedLight light =
      shadow::estimateLight(object.camera, object.layers, object.plate, nullptr);
  ASSERT_TRUE(light.hasDirection);
  EXPECT_EQ(light.elevationDegrees, shadow::kMaxElevation);
}

TEST(PaintedShadow, AShadowAboveTheHorizonOrAnEmptyOneIsNotUsed) {
  FlatObject object(-40, 45, 0.5);
  object.layers.shadowMatte = test::matteOf(test::ellipse({60, 0.85 * kH}, 30, 10), kW, kH);
  shadow::PaintedLight light =
      shadow::estimateLight(object.camera, object.layers, object.plate, nullptr);
  EXPECT_FALSE(light.hasDirection);
  EXPECT_FALSE(light.hasDarkness);
  EXPECT_NE(light.warning.find("does not touch the ground"), std::string::npos) << light.warning;
  EXPECT_NE(light.warning.find("Light"), std::string::npos) << light.warning;

  object.layers.shadowMatte = Image(kW, kH, 1);
  light = shadow::estimateLight(object.camera, object.layers, object.plate, nullptr);
  EXPECT_FALSE(light.hasDirection);
  EXPECT_NE(light.warning.find("ShadowMatte is empty"), std::string::npos) << light.warning;
}

}  // namespace
}  // namespace crackfx
