// Every field of every parameter struct is in its key: changing any one field, by the smallest
// step its type has, changes the struct's key (KeyBuilder::add, through the hashFields beside
// the struct). A field left out of a key would be a stale frame from a cache.
//
// That no field is missed here either: the number of changes listed per struct must equal the
// number of fields the struct has, counted by aggregate initialisation (an array counts each
// element), so a field added to a struct fails this test until it is listed, and then it fails
// again until hashFields hashes it.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "crackfx/effect.h"
#include "crackfx/key.h"

namespace crackfx {
namespace {

// Converts to any field type; only used unevaluated.
struct AnyField {
  template <class T>
  operator T() const;
};

template <class T, class... Fields>
constexpr auto initialisable(int) -> decltype(T{std::declval<Fields>()...}, true) {
  return true;
}
template <class T, class... Fields>
constexpr bool initialisable(...) {
  return false;
}

// The number of initialisers the aggregate T takes: one per field, one per array element.
template <class T, class... Fields>
constexpr std::size_t fieldCount() {
  if constexpr (initialisable<T, Fields..., AnyField>(0)) {
    return fieldCount<T, Fields..., AnyField>();
  } else {
    return sizeof...(Fields);
  }
}

double next(double v) {
  return std::nextafter(v, 1e300);
}
float next(float v) {
  return std::nextafter(v, 1e30f);
}

template <class T>
std::uint64_t keyOf(const T& params) {
  return KeyBuilder().add(params).value();
}

// Each change alters one field of a copy of `base`; each must change the key.
template <class T>
void expectEveryFieldKeyed(const T& base, const std::vector<std::function<void(T&)>>& changes) {
  ASSERT_EQ(changes.size(), fieldCount<T>()) << "list a change for every field of the struct";
  const std::uint64_t baseKey = keyOf(base);
  for (std::size_t i = 0; i < changes.size(); ++i) {
    T changed = base;
    changes[i](changed);
    EXPECT_NE(keyOf(changed), baseKey) << "field " << i << " is not in the key";
  }
}

TEST(Keys, FieldCountsCountFieldsAndArrayElements) {
  struct Three {
    int a;
    double b[2];
  };
  EXPECT_EQ(fieldCount<Three>(), 3u);
  EXPECT_EQ(fieldCount<Vec2>(), 2u);
}

TEST(Keys, EveryContourAndSiteFieldIsKeyed) {
  expectEveryFieldKeyed<ContourParams>(
      defaultContourParams(), {[](auto& p) { p.threshold = next(p.threshold); },
                               [](auto& p) { p.simplifyTolerance = next(p.simplifyTolerance); },
                               [](auto& p) { p.minArea = next(p.minArea); }});
  expectEveryFieldKeyed<SiteParams>(
      defaultSiteParams(),
      {[](auto& p) { p.count += 1; }, [](auto& p) { p.distribution = SiteDistribution::Central; },
       [](auto& p) { p.falloff = next(p.falloff); }, [](auto& p) { p.seed += 1; }});
}

TEST(Keys, EveryCrackFieldIsKeyed) {
  ImpactPoint impact;
  impact.position = {10, 20};
  expectEveryFieldKeyed<ImpactPoint>(impact, {[](auto& p) { p.enabled = !p.enabled; },
                                              [](auto& p) { p.position.y = next(p.position.y); },
                                              [](auto& p) { p.startTime = next(p.startTime); }});
  expectEveryFieldKeyed<CrackTimingParams>(
      defaultCrackTimingParams(),
      {[](auto& p) { p.initialLength = next(p.initialLength); },
       [](auto& p) { p.speed = next(p.speed); }, [](auto& p) { p.backStart = BackStart::Delay; },
       [](auto& p) { p.backDelay = next(p.backDelay); },
       [](auto& p) { p.crackTime = next(p.crackTime); }});
  expectEveryFieldKeyed<CrackDrawParams>(
      defaultCrackDrawParams(),
      {[](auto& p) { p.width0 = next(p.width0); },
       [](auto& p) { p.widthSpeed = next(p.widthSpeed); },
       [](auto& p) { p.widthMax = next(p.widthMax); },
       [](auto& p) { p.zigAmplitude = next(p.zigAmplitude); },
       [](auto& p) { p.zigWavelength = next(p.zigWavelength); },
       [](auto& p) { p.tipTaper = next(p.tipTaper); }, [](auto& p) { p.ink[0] = next(p.ink[0]); },
       [](auto& p) { p.ink[1] = next(p.ink[1]); }, [](auto& p) { p.ink[2] = next(p.ink[2]); },
       [](auto& p) { p.opacity = std::nextafter(p.opacity, 0.0); }, [](auto& p) { p.seed += 1; }});
}

TEST(Keys, EveryCameraFragmentReleaseAndSimulationFieldIsKeyed) {
  expectEveryFieldKeyed<CameraParams>(defaultCameraParams(),
                                      {[](auto& p) { p.horizonFromPlate = !p.horizonFromPlate; },
                                       [](auto& p) { p.horizonY = next(p.horizonY); },
                                       [](auto& p) { p.floorFromMattes = !p.floorFromMattes; },
                                       [](auto& p) { p.floorY = next(p.floorY); },
                                       [](auto& p) { p.fovDegrees = next(p.fovDegrees); },
                                       [](auto& p) { p.objectHeight = next(p.objectHeight); }});
  expectEveryFieldKeyed<FragmentParams>(
      defaultFragmentParams(),
      {[](auto& p) { p.type = ObjectType::Solid; },
       [](auto& p) { p.thickness = next(p.thickness); },
       [](auto& p) { p.backDepth = next(p.backDepth); },
       [](auto& p) { p.sides[0].tone = SideTone::Colour; },
       [](auto& p) { p.sides[1].colour[2] = next(p.sides[1].colour[2]); }});
  expectEveryFieldKeyed<SideFaces>(SideFaces{}, {[](auto& p) { p.tone = SideTone::Colour; },
                                                 [](auto& p) { p.colour[0] = next(p.colour[0]); },
                                                 [](auto& p) { p.colour[1] = next(p.colour[1]); },
                                                 [](auto& p) { p.colour[2] = next(p.colour[2]); }});
  expectEveryFieldKeyed<ReleaseParams>(
      defaultReleaseParams(),
      {[](auto& p) { p.mode = ReleaseMode::PerFragment; }, [](auto& p) { p.delay = next(p.delay); },
       [](auto& p) { p.burst = next(p.burst); }, [](auto& p) { p.spin = next(p.spin); },
       [](auto& p) { p.seed += 1; }});
  expectEveryFieldKeyed<SimParams>(
      defaultSimParams(),
      {[](auto& p) { p.gravity = next(p.gravity); },
       [](auto& p) { p.restitution = next(p.restitution); },
       [](auto& p) { p.friction = next(p.friction); }, [](auto& p) { p.density = next(p.density); },
       [](auto& p) { p.linearDamping = next(p.linearDamping); },
       [](auto& p) { p.angularDamping = next(p.angularDamping); },
       [](auto& p) { p.shape = CollisionShape::Box; },
       [](auto& p) { p.restSpeed = next(p.restSpeed); },
       [](auto& p) { p.restSpin = next(p.restSpin); },
       [](auto& p) { p.restDuration = next(p.restDuration); },
       [](auto& p) { p.maxDuration = next(p.maxDuration); }});
}

TEST(Keys, EveryRenderFieldIsKeyed) {
  expectEveryFieldKeyed<LightParams>(
      LightParams{},
      {[](auto& p) { p.azimuthDegrees = next(p.azimuthDegrees); },
       [](auto& p) { p.elevationDegrees = next(p.elevationDegrees); },
       [](auto& p) { p.bands += 1; }, [](auto& p) { p.bandContrast = next(p.bandContrast); },
       [](auto& p) { p.softnessDegrees = next(p.softnessDegrees); },
       [](auto& p) { p.shadowDarkness = next(p.shadowDarkness); },
       [](auto& p) { p.shadowBands += 1; }});
  expectEveryFieldKeyed<OutlineParams>(
      OutlineParams{},
      {[](auto& p) { p.enabled = !p.enabled; }, [](auto& p) { p.width = next(p.width); },
       [](auto& p) { p.colour[0] = next(p.colour[0]); },
       [](auto& p) { p.colour[1] = next(p.colour[1]); },
       [](auto& p) { p.colour[2] = next(p.colour[2]); }});
  expectEveryFieldKeyed<RenderParams>(
      defaultRenderParams(),
      {[](auto& p) { p.light.bands += 1; }, [](auto& p) { p.outline.enabled = !p.outline.enabled; },
       [](auto& p) { p.edgeSamples = 16; }, [](auto& p) { p.shadowSamples = 8; },
       [](auto& p) { p.isa = RayTracerIsa::Native; }});
  expectEveryFieldKeyed<ShadowParams>(
      ShadowParams{}, {[](auto& p) { p.lightFromPaintedShadow = !p.lightFromPaintedShadow; },
                       [](auto& p) { p.fadeSeconds = next(p.fadeSeconds); }});
  expectEveryFieldKeyed<MotionBlurParams>(
      MotionBlurParams{}, {[](auto& p) { p.shutterDegrees = next(p.shutterDegrees); },
                           [](auto& p) { p.samples += 1; }});
}

TEST(Keys, EveryEffectFieldIsKeyed) {
  expectEveryFieldKeyed<InkOutlineParams>(
      InkOutlineParams{},
      {[](auto& p) { p.mode = OutlineMode::Fixed; }, [](auto& p) { p.width = next(p.width); }});
  expectEveryFieldKeyed<EffectParams>(
      defaultEffectParams(1920, 1080),
      {[](auto& p) { p.outline.width = next(p.outline.width); },
       [](auto& p) { p.contours.minArea = next(p.contours.minArea); },
       [](auto& p) { p.sites[kFrontLayer].count += 1; },
       [](auto& p) { p.sites[kBackLayer].count += 1; },
       [](auto& p) { p.impacts.push_back(ImpactPoint{}); },
       [](auto& p) { p.timing.speed = next(p.timing.speed); }, [](auto& p) { p.drawing.seed += 1; },
       [](auto& p) { p.camera.fovDegrees = next(p.camera.fovDegrees); },
       [](auto& p) { p.fragments.thickness = next(p.fragments.thickness); },
       [](auto& p) { p.release.seed += 1; }, [](auto& p) { p.sim.gravity = next(p.sim.gravity); },
       [](auto& p) { p.render.edgeSamples = 0; },
       [](auto& p) { p.shadows.fadeSeconds = next(p.shadows.fadeSeconds); },
       [](auto& p) { p.motionBlur.samples += 1; }, [](auto& p) { p.view = ViewMode::Cells; },
       [](auto& p) { p.output = OutputPass::Depth; }});
}

TEST(Keys, OrderAndDomainMatter) {
  EXPECT_NE(KeyBuilder().add(1).add(2).value(), KeyBuilder().add(2).add(1).value());
  EXPECT_NE(KeyBuilder(1).add(1).value(), KeyBuilder(2).add(1).value());
  EXPECT_NE(KeyBuilder().add(std::string("ab")).add(std::string("c")).value(),
            KeyBuilder().add(std::string("a")).add(std::string("bc")).value());
  EXPECT_EQ(KeyBuilder().add(0.5).value(), KeyBuilder().add(0.5f).value());
}

}  // namespace
}  // namespace crackfx
