// Shadows of the fracture render against answers computed here, independently of the renderer:
// a box standing on the ground under a known light casts the shadow its projected hull predicts;
// the shadow lengthens as the light falls; its umbra has the set darkness; softness widens the
// penumbra; fragments shadow each other but never themselves; front faces at rest stay the
// painting; bad shadow settings fail naming the setting.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "crackfx/render.h"
#include "crackfx/rng.h"
#include "render/render_shade.h"
#include "render/render_shadow.h"
#include "render/render_test_scene.h"

namespace crackfx {
namespace {

constexpr int kW = 320, kH = 240;
constexpr double kPi = 3.14159265358979323846;

Image flat(int w, int h, float r, float g, float b, float a = 1.0f) {
  Image im(w, h, 4);
  for (std::size_t i = 0; i < im.pixels.size(); i += 4) {
    im.pixels[i] = r, im.pixels[i + 1] = g, im.pixels[i + 2] = b, im.pixels[i + 3] = a;
  }
  return im;
}

FramePoses still(std::vector<Pose> poses) {
  FramePoses f;
  f.poses = std::move(poses);
  return f;
}

// A camera 1.5 m up looking 20 degrees down, a 0.6 m box standing on the ground 3.5 m ahead.
struct BoxOnGround {
  Camera camera = render::makeTestCamera(kW, kH, 40.0, 1.5, 20.0);
  std::vector<Fragment> fragments;
  Image texture = flat(kW, kH, 0.8f, 0.2f, 0.2f);
  Image background = flat(kW, kH, 0.3f, 0.6f, 0.3f);
  RenderParams settings = render::renderParamsWithShadows();
  Vec3 centre{0.3, 0.3, -3.5};
  Vec3 half{0.3, 0.3, 0.3};

  BoxOnGround() {
    fragments.push_back(render::makeBox(half, 0, 0));
    fragments[0].rest.translation = centre;
    settings.light.azimuthDegrees = 90.0;  // from the right: the shadow falls to the left
    settings.light.elevationDegrees = 45.0;
    settings.light.softnessDegrees = 0.0;
    settings.light.shadowBands = 1;
  }
  FractureScene view() const {
    FractureScene s;
    s.camera = &camera;
    s.fragments = &fragments;
    s.texture[0] = &texture;
    s.background = &background;
    return s;
  }
  void render(const RenderTargets& targets) const {
    const Status s = renderFracture(view(), still(restPoses(fragments)), settings, {0, 0, kW, kH},
                                    1.0, 2, targets);
    ASSERT_TRUE(s.ok()) << s.message();
  }
  Image shadow() const {
    Image matte(kW, kH, 1);
    RenderTargets t;
    t.shadow = ImageView::of(matte);
    render(t);
    return matte;
  }
  Image beauty() const {
    Image out(kW, kH, 4);
    RenderTargets t;
    t.beauty = ImageView::of(out);
    render(t);
    return out;
  }
};

// Does the ray from the camera through canonical point p meet the box (slab test)?
bool rayHitsBox(const BoxOnGround& s, Vec2 p) {
  const Ray r = s.camera.ray(p);
  double t0 = 0, t1 = 1e9;
  const double o[3] = {r.origin.x, r.origin.y, r.origin.z};
  const double d[3] = {r.direction.x, r.direction.y, r.direction.z};
  const double lo[3] = {s.centre.x - s.half.x, s.centre.y - s.half.y, s.centre.z - s.half.z};
  const double hi[3] = {s.centre.x + s.half.x, s.centre.y + s.half.y, s.centre.z + s.half.z};
  for (int k = 0; k < 3; ++k) {
    if (std::fabs(d[k]) < 1e-12) {
      if (o[k] < lo[k] || o[k] > hi[k]) return false;
      continue;
    }
    double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a), t1 = std::min(t1, b);
  }
  return t0 <= t1;
}

// The box's hard shadow on the ground: the convex hull (x, z) of its corners moved along the
// light onto y = 0. Returned counter-clockwise in (x, -z), so "inside" is a left turn.
std::vector<Vec2> expectedFootprint(const BoxOnGround& s) {
  const double az = s.settings.light.azimuthDegrees * kPi / 180;
  const double el = s.settings.light.elevationDegrees * kPi / 180;
  const Vec3 l{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
  std::vector<Vec2> pts;
  for (int i = 0; i < 8; ++i) {
    const Vec3 c{s.centre.x + (i & 1 ? s.half.x : -s.half.x),
                 s.centre.y + (i & 2 ? s.half.y : -s.half.y),
                 s.centre.z + (i & 4 ? s.half.z : -s.half.z)};
    pts.push_back({c.x - l.x * c.y / l.y, -(c.z - l.z * c.y / l.y)});
  }
  std::sort(pts.begin(), pts.end(),
            [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<Vec2> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t base = hull.size();
    for (const Vec2& p : pts) {
      while (hull.size() >= base + 2 &&
             cross(hull.back() - hull[hull.size() - 2], p - hull[hull.size() - 2]) <= 0) {
        hull.pop_back();
      }
      hull.push_back(p);
    }
    hull.pop_back();
    std::reverse(pts.begin(), pts.end());
  }
  return hull;
}

// Expected shadow at a point of the image: the ground point seen there (unless the box hides
// it) inside the footprint. Sets `ground` when the point sees the ground.
bool expectedShadow(const BoxOnGround& s, const std::vector<Vec2>& hull, double x, double y,
                    bool& ground) {
  ground = false;
  if (rayHitsBox(s, {x, y})) return false;
  const Ray r = s.camera.ray({x, y});
  if (!(r.direction.y < 0)) return false;
  ground = true;
  const Vec3 g = r.origin + r.direction * (-r.origin.y / r.direction.y);
  const Vec2 p{g.x, -g.z};
  for (std::size_t i = 0; i < hull.size(); ++i) {
    if (cross(hull[(i + 1) % hull.size()] - hull[i], p - hull[i]) < 0) return false;
  }
  return true;
}

struct Comparison {
  double expected = 0;  // sum of the expected matte
  double rendered = 0;  // sum of the rendered matte
  int interior = 0, interiorWrong = 0;
};

// The expected matte, by the Shadow output's definition: of the 4x4 sub-samples of a pixel that
// see the ground, the share in shadow. Pixels whose 3x3 neighbourhood agrees at the centres
// must match exactly; the others are on the edge, where the matte is antialiased, and only
// count towards the totals.
Comparison compare(const BoxOnGround& s, const Image& matte) {
  const std::vector<Vec2> hull = expectedFootprint(s);
  Image centre(kW, kH, 1);
  Comparison c;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      bool ground = false;
      *centre.at(x, y) = expectedShadow(s, hull, x + 0.5, y + 0.5, ground);
      int seen = 0, shadowed = 0;
      for (int k = 0; k < 16; ++k) {
        shadowed += expectedShadow(s, hull, x + (k % 4 + 0.5) / 4, y + (k / 4 + 0.5) / 4, ground);
        seen += ground;
      }
      c.expected += seen > 0 ? double(shadowed) / seen : 0.0;
      c.rendered += *matte.at(x, y);
    }
  }
  for (int y = 1; y < kH - 1; ++y) {
    for (int x = 1; x < kW - 1; ++x) {
      const float e = *centre.at(x, y);
      bool uniform = true;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) uniform = uniform && *centre.at(x + dx, y + dy) == e;
      }
      if (!uniform) continue;
      ++c.interior;
      c.interiorWrong += *matte.at(x, y) != e;
    }
  }
  return c;
}

TEST(RenderShadows, BoxOnTheGroundCastsItsAnalyticShadow) {
  const BoxOnGround scene;
  const Comparison c = compare(scene, scene.shadow());
  ASSERT_GT(c.expected, 1500);  // a shadow big enough to mean something
  EXPECT_EQ(c.interiorWrong, 0);
  EXPECT_NEAR(c.rendered, c.expected, 0.005 * c.expected);  // ~10 px along ~300 px of edge
}

TEST(RenderShadows, AnotherLightCastsItsAnalyticShadowToo) {
  BoxOnGround scene;
  scene.settings.light.azimuthDegrees = -70.0;  // from the left, in front: falls back and right
  scene.settings.light.elevationDegrees = 35.0;
  const Comparison c = compare(scene, scene.shadow());
  ASSERT_GT(c.expected, 1000);
  EXPECT_EQ(c.interiorWrong, 0);
  EXPECT_NEAR(c.rendered, c.expected, 0.005 * c.expected);  // ~10 px along ~300 px of edge
}

double matteSum(const Image& m) {
  double sum = 0;
  for (float v : m.pixels) sum += v;
  return sum;
}

TEST(RenderShadows, TheShadowLengthensAsTheLightFalls) {
  BoxOnGround scene;
  double previous = 0;
  for (double elevation : {75.0, 55.0, 40.0, 30.0}) {
    scene.settings.light.elevationDegrees = elevation;
    const double area = matteSum(scene.shadow());
    EXPECT_GT(area, previous * 1.15) << "elevation " << elevation;
    previous = area;
  }
}

// The blocked share of the rays, to the nearest of bands + 1 even steps (halves round up).
TEST(RenderShadows, BlockedRaysRoundToTheNearestBand) {
  EXPECT_EQ(render::bandOfBlocked(0, 4, 2), 0);
  EXPECT_EQ(render::bandOfBlocked(1, 4, 2), 1);  // 0.25 x 2 = 0.5: rounds up
  EXPECT_EQ(render::bandOfBlocked(2, 4, 2), 1);
  EXPECT_EQ(render::bandOfBlocked(3, 4, 2), 2);
  EXPECT_EQ(render::bandOfBlocked(4, 4, 2), 2);
  EXPECT_EQ(render::bandOfBlocked(1, 1, 3), 3);
  EXPECT_EQ(render::bandOfBlocked(3, 8, 1), 0);
  EXPECT_EQ(render::bandOfBlocked(4, 8, 1), 1);
  for (unsigned m = 0; m < 512; ++m) {
    ASSERT_EQ(render::countRays(render::RayMask(m)), __builtin_popcount(m)) << m;
  }
}

TEST(RenderShadows, TheLightMustBeAboveTheHorizon) {
  RenderParams s = render::renderParamsWithShadows();
  for (double elevation : {0.0, -10.0, 90.5}) {
    s.light.elevationDegrees = elevation;
    const Status st = validate(s);
    ASSERT_FALSE(st.ok()) << elevation;
    EXPECT_NE(st.message().find("Light Elevation"), std::string::npos) << st.message();
    EXPECT_NE(st.message().find("above 0"), std::string::npos) << st.message();
  }
  s.light.elevationDegrees = 90.0;  // overhead is fine
  EXPECT_TRUE(validate(s).ok());
  s.light.elevationDegrees = 1.0;  // low, with the default softness reaching under the horizon
  const Status st = validate(s);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("Shadow Softness"), std::string::npos) << st.message();
  s.light.shadowDarkness = 0.0;  // no shadows: the softness does not matter
  EXPECT_TRUE(validate(s).ok());
}

TEST(RenderShadows, ShadowsAreOffByDefault) {
  EXPECT_EQ(defaultRenderParams().light.shadowDarkness, 0.0);
  BoxOnGround scene;
  scene.settings = defaultRenderParams();
  EXPECT_EQ(matteSum(scene.shadow()), 0.0);
}

TEST(RenderShadows, BadShadowSettingsFailNamingTheSetting) {
  const struct {
    void (*set)(RenderParams&);
    const char* name;
  } cases[] = {
      {[](RenderParams& s) { s.light.shadowDarkness = 1.5; }, "Shadow Darkness"},
      {[](RenderParams& s) { s.light.shadowDarkness = std::nan(""); }, "Shadow Darkness"},
      {[](RenderParams& s) { s.light.softnessDegrees = -1; }, "Shadow Softness"},
      {[](RenderParams& s) { s.light.shadowBands = 0; }, "Shadow Bands"},
      {[](RenderParams& s) { s.shadowSamples = 16; }, "Shadow Samples"},
  };
  for (const auto& c : cases) {
    RenderParams s = defaultRenderParams();
    c.set(s);
    const Status st = validate(s);
    ASSERT_FALSE(st.ok()) << c.name;
    EXPECT_NE(st.message().find(c.name), std::string::npos) << st.message();
  }
}

// Pixels whose 3x3 neighbourhood is all umbra: no fragment and no penumbra in them.
bool deepUmbra(const Image& matte, int x, int y) {
  if (x < 1 || y < 1 || x >= kW - 1 || y >= kH - 1) return false;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if (*matte.at(x + dx, y + dy) != 1.0f) return false;
    }
  }
  return true;
}

// Deep in the shadow the background is covered by black at exactly the set darkness.
TEST(RenderShadows, TheUmbraHasTheSetDarkness) {
  for (double darkness : {0.3, 0.8}) {
    BoxOnGround scene;
    scene.settings.light.shadowDarkness = darkness;
    scene.settings.light.softnessDegrees = 3.0;
    scene.settings.light.shadowBands = 3;
    const Image matte = scene.shadow();
    const Image out = scene.beauty();
    int umbra = 0;
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        if (!deepUmbra(matte, x, y)) continue;
        ++umbra;
        const float keep = 1.0f - float(darkness);
        for (int c = 0; c < 3; ++c) {
          ASSERT_EQ(out.at(x, y)[c], scene.background.at(x, y)[c] * keep) << x << ", " << y;
        }
        ASSERT_NEAR(out.at(x, y)[3], 1.0f, 1e-6f);
      }
    }
    EXPECT_GT(umbra, 1000);
  }
}

// Over a transparent background the shadow is black with the darkness as its alpha.
TEST(RenderShadows, OverTransparencyTheShadowIsBlackAtTheDarkness) {
  BoxOnGround scene;
  scene.background = flat(kW, kH, 0, 0, 0, 0);
  const Image matte = scene.shadow();
  const Image out = scene.beauty();
  int checked = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (!deepUmbra(matte, x, y)) continue;
      ++checked;
      ASSERT_EQ(out.at(x, y)[0], 0.0f);
      ASSERT_EQ(out.at(x, y)[3], float(scene.settings.light.shadowDarkness));
    }
  }
  EXPECT_GT(checked, 1000);
}

// Pixels strictly between lit and umbra: the penumbra, across the whole shadow outline.
int penumbraPixels(const Image& matte) {
  int n = 0;
  for (float v : matte.pixels) n += v > 0.0f && v < 1.0f;
  return n;
}

TEST(RenderShadows, SoftnessWidensThePenumbra) {
  BoxOnGround scene;
  scene.settings.light.shadowBands = 4;
  scene.settings.shadowSamples = 8;
  scene.settings.light.softnessDegrees = 0.0;
  const int hard = penumbraPixels(scene.shadow());
  scene.settings.light.softnessDegrees = 3.0;
  const int soft = penumbraPixels(scene.shadow());
  scene.settings.light.softnessDegrees = 10.0;
  const int softer = penumbraPixels(scene.shadow());
  EXPECT_GT(soft, hard * 2);
  EXPECT_GT(softer, soft * 2);
  // The area stays about the same: the penumbra spreads around the hard outline (not exactly:
  // the box hides some of the ground around it).
  scene.settings.light.softnessDegrees = 0.0;
  const double hardArea = matteSum(scene.shadow());
  scene.settings.light.softnessDegrees = 10.0;
  EXPECT_NEAR(matteSum(scene.shadow()), hardArea, 0.15 * hardArea);
}

// Darkness 0 traces no shadow at all: the render is the shadowless one.
TEST(RenderShadows, NoDarknessMeansNoShadow) {
  BoxOnGround scene;
  scene.settings.light.shadowDarkness = 0.0;
  EXPECT_EQ(matteSum(scene.shadow()), 0.0);
  const Image out = scene.beauty();
  EXPECT_EQ(out.at(40, 40)[1], scene.background.at(40, 40)[1]);
}

// Two boxes: the upper one stands between the lower one's lit side and the light.
struct StackedBoxes {
  Camera camera = render::makeTestCamera(kW, kH, 40.0, 1.0, 0.0);
  std::vector<Fragment> fragments;
  Image texture = flat(kW, kH, 0.9f, 0.9f, 0.9f);
  Image background = flat(kW, kH, 0.2f, 0.3f, 0.6f);
  RenderParams settings = render::renderParamsWithShadows();
  std::vector<Pose> poses;

  StackedBoxes() {
    fragments.push_back(render::makeBox({0.3, 0.3, 0.3}, 0, 0));   // lower, turned
    fragments.push_back(render::makeBox({0.4, 0.05, 0.4}, 1, 0));  // a lid above it
    settings.light.azimuthDegrees = 0.0;                           // from behind the camera, high
    settings.light.elevationDegrees = 60.0;
    const double h = std::sqrt(0.5);
    poses.push_back({{h, 0, -h, 0}, {0, 1, -4}});  // +x side turned to face the camera
    poses.push_back({{1, 0, 0, 0}, {0, 1.8, -3.6}});
  }
  Image render(const std::vector<Pose>& p) const {
    FractureScene s;
    s.camera = &camera;
    s.fragments = &fragments;
    s.texture[0] = &texture;
    s.background = &background;
    Image out(kW, kH, 4);
    EXPECT_TRUE(renderFracture(s, p, settings, out.rect(), 1.0, 2, ImageView::of(out)).ok());
    return out;
  }
};

TEST(RenderShadows, FragmentsShadowEachOther) {
  const StackedBoxes scene;
  const Image shadowed = scene.render(scene.poses);
  std::vector<Pose> alone = scene.poses;
  alone[1].translation = {0, 1.8, 3.0};  // the lid behind the camera: no shadow, not seen
  const Image lit = scene.render(alone);
  const float* side = lit.at(kW / 2, kH / 2);
  const float* dark = shadowed.at(kW / 2, kH / 2);
  const float keep = 1.0f - float(scene.settings.light.shadowDarkness);
  for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(dark[c], side[c] * keep) << c;
  // Without the lid the side is as without shadows: a fragment never shadows itself.
  StackedBoxes noShadows = scene;
  noShadows.settings.light.shadowDarkness = 0.0;
  const Image reference = noShadows.render(alone);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(side[c], reference.at(kW / 2, kH / 2)[c]) << c;
}

// At rest the object is the painting: no computed shadow on its front faces, even where another
// piece stands between them and the light; once a piece has moved it takes shadows.
TEST(RenderShadows, FrontFacesAtRestStayUnshadowed) {
  StackedBoxes scene;
  scene.poses[0].rotation = {1, 0, 0, 0};  // front face to the camera
  for (int i = 0; i < 2; ++i) scene.fragments[i].rest = scene.poses[i];
  const Image rest = scene.render(scene.poses);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(rest.at(kW / 2, kH / 2)[c], scene.texture.at(0, 0)[c]);
  std::vector<Pose> moved = scene.poses;
  moved[0].translation.x += 0.001;  // a millimetre off its rest place
  const Image out = scene.render(moved);
  const float keep = 1.0f - float(scene.settings.light.shadowDarkness);
  EXPECT_FLOAT_EQ(out.at(kW / 2, kH / 2)[0], scene.texture.at(0, 0)[0] * keep);
}

// The intact object at rest: its front faces are the plate bit for bit, and its computed shadow
// (the one to crossfade with the painted shadow) falls on the ground beside it.
TEST(RenderShadows, TheIntactObjectCastsAShadowButNotOnItself) {
  render::TestShatter t = render::makeTestShatter(kW, kH, 40, 3);
  const RenderParams settings = render::renderParamsWithShadows();
  Image beauty(kW, kH, 4), matte(kW, kH, 1), fragments(kW, kH, 4);
  RenderTargets targets;
  targets.beauty = ImageView::of(beauty);
  targets.shadow = ImageView::of(matte);
  targets.fragments = ImageView::of(fragments);
  ASSERT_TRUE(renderFracture(t.view(), still(restPoses(t.fragments)), settings, beauty.rect(), 1.0,
                             2, targets)
                  .ok());
  EXPECT_GT(matteSum(matte), 500.0);
  int inside = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (fragments.at(x, y)[3] < 1.0f || t.texture.at(x, y)[3] < 1.0f) continue;
      ++inside;  // fully inside the object: the texture, exactly as painted
      for (int c = 0; c < 4; ++c) {
        ASSERT_NEAR(beauty.at(x, y)[c], t.texture.at(x, y)[c], 2e-5f) << x << ", " << y;
      }
    }
  }
  EXPECT_GT(inside, kW * kH / 10);
}

// A heap of fragments as the renderer sees them: a pile on the ground, a cloud still falling
// and a few far away, of mixed sizes (metres), from a fixed stream.
std::vector<render::FragmentState> heapOfFragments(int count) {
  std::vector<render::FragmentState> heap(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    auto u = [&](int k) { return uniform01(7, kStreamDemo, 8 * i + k); };
    render::FragmentState& f = heap[std::size_t(i)];
    const bool falling = i % 3 == 0, far = i % 97 == 0;
    f.centre = {6 * u(0) - 3, falling ? 4 * u(1) : 0.3 * u(1), -8 - 3 * u(2)};
    if (far) f.centre = f.centre * 40.0;
    f.radius = 0.02 + 0.2 * u(3) * u(3);
  }
  return heap;
}

// The grid that finds which fragments may shadow which is only a shortcut: for lights from
// every side, overhead and low, hard and soft, it gives the bits testing every pair gives.
TEST(RenderShadows, TheCasterGridFindsWhatEveryPairFinds) {
  const double lights[][3] = {{-40, 50, 3}, {90, 10, 0}, {0, 90, 20}, {170, 30, 8}, {-120, 2, 1}};
  for (const auto& l : lights) {
    LightParams light;
    light.azimuthDegrees = l[0], light.elevationDegrees = l[1], light.softnessDegrees = l[2];
    const Vec3 toLight = render::towardLight(light);
    const double spread = std::tan(0.5 * l[2] * kPi / 180.0) * 1.01;
    std::vector<render::FragmentState> grid = heapOfFragments(1500), pairs = grid;
    std::vector<std::uint8_t> gridReceives, pairReceives;
    render::findShadowCasters(grid, toLight, spread, gridReceives);
    render::findShadowCasters(pairs, toLight, spread, pairReceives, true);
    EXPECT_EQ(gridReceives, pairReceives) << "light " << l[0] << ", " << l[1];
    int receiving = 0;
    for (std::size_t a = 0; a < grid.size(); ++a) {
      receiving += pairReceives[a];
      ASSERT_EQ(grid[a].shadowReach, pairs[a].shadowReach) << "fragment " << a;
    }
    EXPECT_GT(receiving, 100) << "the heap should shadow itself under light " << l[0];
    EXPECT_LT(receiving, 1500) << "and not everywhere";
  }
}

}  // namespace
}  // namespace crackfx
