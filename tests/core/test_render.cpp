// The fracture render against scenes with known answers: rest reproduces the texture, side
// faces show their light band, hidden or absent fragments leave the background, edges blend by
// the fixed sample pattern, and bad inputs fail with a message.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "crackfx/render.h"
#include "render/render_frame.h"
#include "render/render_shade.h"
#include "render/render_test_scene.h"

namespace crackfx {
namespace {

using render::makeBox;
using render::makeTestCamera;

constexpr int kW = 160, kH = 120;

// A smooth, everywhere-different RGBA pattern (alpha 1), so a lookup at the wrong place shows.
Image pattern(int w, int h, double scale, double phase) {
  Image im(w, h, 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double cx = (x + 0.5) / scale, cy = (y + 0.5) / scale;
      float* p = im.at(x, y);
      p[0] = float(0.2 + 0.6 * cx / kW);
      p[1] = float(0.3 + 0.5 * std::pow(std::sin(cy * 0.05 + phase), 2));
      p[2] = float(0.5 + 0.3 * std::cos(cx * 0.07 + cy * 0.03 + phase));
      p[3] = 1.0f;
    }
  }
  return im;
}

Image flat(int w, int h, float r, float g, float b, float a = 1.0f) {
  Image im(w, h, 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float* p = im.at(x, y);
      p[0] = r, p[1] = g, p[2] = b, p[3] = a;
    }
  }
  return im;
}

// Shadows off unless a test turns them on: most tests here are about what faces show.
RenderParams noShadows() {
  RenderParams s = defaultRenderParams();
  s.light.shadowDarkness = 0.0;
  return s;
}

struct Scene {
  Camera camera = makeTestCamera(kW, kH, 40.0, 1.0, 0.0);
  std::vector<Fragment> fragments;
  Image texture[kLayerCount];
  Image background;
  RenderParams settings = noShadows();

  Image sideTexture[kLayerCount];

  FractureScene view() const {
    FractureScene s;
    s.camera = &camera;
    s.fragments = &fragments;
    for (int l = 0; l < kLayerCount; ++l) {
      s.texture[l] = texture[l].empty() ? nullptr : &texture[l];
      s.sideTexture[l] = sideTexture[l].empty() ? nullptr : &sideTexture[l];
    }
    s.background = &background;
    return s;
  }
  Image render(const std::vector<Pose>& poses, double scale = 1.0, int threads = 1) const {
    const int w = int(std::lround(kW * scale)), h = int(std::lround(kH * scale));
    Image out(w, h, 4, -1.0f);
    const Status s =
        renderFracture(view(), poses, settings, out.rect(), scale, threads, ImageView::of(out));
    EXPECT_TRUE(s.ok()) << s.message();
    return out;
  }
};

float maxDifference(const Image& a, const Image& b) {
  float worst = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    worst = std::max(worst, std::fabs(a.pixels[i] - b.pixels[i]));
  }
  return worst;
}

bool samePixel(const Image& a, int x, int y, const float* expected, float tolerance) {
  for (int c = 0; c < 4; ++c) {
    if (!(std::fabs(a.at(x, y)[c] - expected[c]) <= tolerance)) return false;
  }
  return true;
}

// The fraction of pixel (x, y) inside a convex counter-clockwise ring, by 16 x 16 sub-samples.
double coverage(const Ring& ring, int x, int y) {
  int inside = 0;
  for (int j = 0; j < 16; ++j) {
    for (int i = 0; i < 16; ++i) {
      const Vec2 p{x + (i + 0.5) / 16, y + (j + 0.5) / 16};
      bool in = true;
      for (std::size_t k = 0; k < ring.size() && in; ++k) {
        in = cross(ring[(k + 1) % ring.size()] - ring[k], p - ring[k]) > 0;
      }
      inside += in;
    }
  }
  return inside / 256.0;
}

Ring slabOutline() {
  return render::regularPolygon({80, 62}, 45, 12, 15);
}

TEST(Render, EmptySceneIsTheBackgroundBitForBit) {
  Scene scene;
  scene.texture[0] = pattern(kW, kH, 1, 0);
  scene.background = pattern(kW, kH, 1, 1.3);
  for (int y = 0; y < kH; ++y) scene.background.at(7, y)[3] = 0.25f;  // alpha is carried
  const Image out = scene.render({});
  EXPECT_EQ(out.pixels, scene.background.pixels);
}

// Textures and background are both the plate: at rest every pixel, edges included, is the plate.
TEST(Render, AtRestFragmentsReproduceThePlate) {
  Scene scene;
  scene.fragments = render::voronoiSlab(scene.camera, slabOutline(), 25, 4.0, 0.2, 7);
  ASSERT_GT(scene.fragments.size(), 15u);
  scene.texture[0] = pattern(kW, kH, 1, 0);
  scene.background = scene.texture[0];
  const Image out = scene.render(restPoses(scene.fragments));
  EXPECT_LT(maxDifference(out, scene.texture[0]), 2e-5f);
}

// A layer texture with the object's antialiased matte as alpha over a different background:
// equal to the plate away from the object's silhouette.
TEST(Render, AtRestTexturedObjectOverBackgroundEqualsThePlate) {
  Scene scene;
  const Ring outline = slabOutline();
  scene.fragments = render::voronoiSlab(scene.camera, outline, 25, 4.0, 0.2, 7);
  const Image plateColour = pattern(kW, kH, 1, 0);
  scene.background = pattern(kW, kH, 1, 2.1);
  scene.texture[0] = Image(kW, kH, 4);
  Image plate = scene.background;
  Image matte(kW, kH, 1);
  int checked = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const float a = float(coverage(outline, x, y));
      *matte.at(x, y) = a;
      for (int c = 0; c < 4; ++c) {
        scene.texture[0].at(x, y)[c] = plateColour.at(x, y)[c] * a;
        plate.at(x, y)[c] = scene.texture[0].at(x, y)[c] + (1 - a) * scene.background.at(x, y)[c];
      }
    }
  }
  const Image out = scene.render(restPoses(scene.fragments));
  for (int y = 1; y < kH - 1; ++y) {
    for (int x = 1; x < kW - 1; ++x) {
      bool silhouette = false;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const float a = *matte.at(x + dx, y + dy);
          silhouette = silhouette || (a > 0 && a < 1);
        }
      }
      if (silhouette) continue;
      ++checked;
      ASSERT_TRUE(samePixel(out, x, y, plate.at(x, y), 2e-5f)) << "pixel " << x << ", " << y;
    }
  }
  EXPECT_GT(checked, kW * kH * 3 / 4);
}

TEST(Render, RenderScaleHalfReproducesTheHalfPlate) {
  Scene scene;
  scene.fragments = render::voronoiSlab(scene.camera, slabOutline(), 25, 4.0, 0.2, 7);
  scene.texture[0] = pattern(kW / 2, kH / 2, 0.5, 0);
  scene.background = scene.texture[0];
  const Image out = scene.render(restPoses(scene.fragments), 0.5);
  ASSERT_EQ(out.width, kW / 2);
  EXPECT_LT(maxDifference(out, scene.texture[0]), 2e-5f);
}

// A box 4 m ahead turned a quarter turn about y: its +x side now faces the camera.
struct TurnedBox {
  Scene scene;
  std::vector<Pose> poses;
  TurnedBox(double lightAzimuth, double lightElevation) {
    scene.fragments.push_back(makeBox({0.3, 0.3, 0.3}, 0, 0));
    scene.fragments[0].rest.translation = {0, 1, -4};
    scene.texture[0] = flat(kW, kH, 1, 0, 0);
    scene.background = flat(kW, kH, 0, 0, 1);
    scene.settings.light.azimuthDegrees = lightAzimuth;
    scene.settings.light.elevationDegrees = lightElevation;
    const double h = std::sqrt(0.5);
    poses.push_back({{h, 0, -h, 0}, {0, 1, -4}});  // -90 degrees about y: +x turns to +z
  }
};

TEST(Render, TurnedBoxShowsItsSideColourInTheLitBand) {
  TurnedBox box(0.0, 10.0);  // light from behind the camera, low: the side is fully lit
  const Image out = box.scene.render(box.poses);
  const float* side = box.scene.fragments[0].sideColour;
  const float expected[4] = {side[0], side[1], side[2], 1.0f};
  EXPECT_TRUE(samePixel(out, kW / 2, kH / 2, expected, 1e-6f));
}

TEST(Render, TurnedBoxAwayFromTheLightIsInTheDarkestBand) {
  TurnedBox box(90.0, 10.0);  // light from the right: grazing the side, darkest of 3 bands
  const Image out = box.scene.render(box.poses);
  const float* side = box.scene.fragments[0].sideColour;
  const float k = float(1.0 - box.scene.settings.light.bandContrast);
  const float expected[4] = {side[0] * k, side[1] * k, side[2] * k, 1.0f};
  EXPECT_TRUE(samePixel(out, kW / 2, kH / 2, expected, 1e-6f));
}

// A texture whose red and green grow linearly with x and y (so its bilinear lookup is exact),
// blue constant, alpha `alpha` (premultiplied).
Image ramp(int w, int h, float alpha) {
  Image im(w, h, 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float* p = im.at(x, y);
      p[0] = alpha * float(0.004 * (x + 0.5)), p[1] = alpha * float(0.006 * (y + 0.5));
      p[2] = alpha * 0.25f, p[3] = alpha;
    }
  }
  return im;
}

// Where the centre pixel of the turned box's side was at rest, on screen: its +x face now
// faces the camera at z = -3.7; undo the pose (the rest pose is unrotated) and project.
Vec2 restOfCentrePixel(const TurnedBox& box) {
  const Camera& cam = box.scene.camera;
  const Ray ray = cam.ray({kW / 2 + 0.5, kH / 2 + 0.5});
  const double t = (-3.7 - ray.origin.z) / ray.direction.z;
  const Vec3 hit = ray.origin + ray.direction * t;
  const Pose& pose = box.poses[0];
  const Vec3 local = rotate(conjugate(pose.rotation), hit - pose.translation);
  return cam.project(local + box.scene.fragments[0].rest.translation);
}

TEST(Render, TurnedBoxSideTakesTheSideTextureWhereItWasAtRest) {
  TurnedBox box(0.0, 10.0);  // fully lit: the band's factor is 1
  box.scene.sideTexture[0] = ramp(kW, kH, 1.0f);
  const Image out = box.scene.render(box.poses);
  const Vec2 rest = restOfCentrePixel(box);
  ASSERT_GT(rest.x, kW / 2 + 5);  // at rest the +x face looked sideways, right of the centre
  const float expected[4] = {float(0.004 * rest.x), float(0.006 * rest.y), 0.25f, 1.0f};
  EXPECT_TRUE(samePixel(out, kW / 2, kH / 2, expected, 1e-4f))
      << out.at(kW / 2, kH / 2)[0] << " " << out.at(kW / 2, kH / 2)[1] << " for " << rest.x << ", "
      << rest.y;
}

TEST(Render, SideTextureIsLitByTheBandAndLaidOverTheToneByItsAlpha) {
  TurnedBox box(90.0, 10.0);  // the darkest of 3 bands
  box.scene.sideTexture[0] = ramp(kW, kH, 0.25f);
  std::copy_n(std::array<float, 3>{0.8f, 0.4f, 0.1f}.data(), 3, box.scene.fragments[0].sideColour);
  const Image out = box.scene.render(box.poses);
  const Vec2 rest = restOfCentrePixel(box);
  const float k = float(1.0 - box.scene.settings.light.bandContrast);
  const float* side = box.scene.fragments[0].sideColour;
  const float texture[3] = {float(0.25 * 0.004 * rest.x), float(0.25 * 0.006 * rest.y),
                            0.25f * 0.25f};
  float expected[4] = {0, 0, 0, 1.0f};
  for (int c = 0; c < 3; ++c) expected[c] = texture[c] * k + 0.75f * side[c] * k;
  EXPECT_TRUE(samePixel(out, kW / 2, kH / 2, expected, 1e-4f));
}

TEST(Render, AnOpaqueFlatSideTextureIsTheSameAsThatSideColour) {
  TurnedBox textured(30.0, 25.0), coloured(30.0, 25.0);
  textured.scene.settings.outline.width = 2.0;
  coloured.scene.settings.outline.width = 2.0;
  textured.scene.sideTexture[0] = flat(kW, kH, 0.3f, 0.6f, 0.2f);
  std::copy_n(std::array<float, 3>{0.3f, 0.6f, 0.2f}.data(), 3,
              coloured.scene.fragments[0].sideColour);
  const Image a = textured.scene.render(textured.poses), b = coloured.scene.render(coloured.poses);
  EXPECT_LT(maxDifference(a, b), 1e-6f);
  EXPECT_GT(maxDifference(a, TurnedBox(30.0, 25.0).scene.render(textured.poses)), 0.1f);
}

TEST(Render, ASideTextureThatIsNotRgbaIsRefused) {
  TurnedBox box(0.0, 10.0);
  box.scene.sideTexture[0] = Image(kW, kH, 3, 0.5f);
  Image out(kW, kH, 4);
  const Status s = renderFracture(box.scene.view(), box.poses, box.scene.settings, out.rect(), 1.0,
                                  1, ImageView::of(out));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("front half side texture is not an RGBA image"), std::string::npos)
      << s.message();
}

TEST(Render, BandFactorSteps) {
  LightParams light;
  light.bands = 3;
  light.bandContrast = 0.6;
  EXPECT_DOUBLE_EQ(render::bandFactor(-0.5, light), 0.4);
  EXPECT_DOUBLE_EQ(render::bandFactor(0.2, light), 0.4);
  EXPECT_DOUBLE_EQ(render::bandFactor(0.5, light), 0.7);
  EXPECT_DOUBLE_EQ(render::bandFactor(0.9, light), 1.0);
  light.bands = 1;
  EXPECT_DOUBLE_EQ(render::bandFactor(0.1, light), 1.0);
}

TEST(Render, SideFacesAreInkedAlongTheirOutline) {
  TurnedBox box(0.0, 10.0);
  box.scene.settings.outline.width = 2.0;
  const Image out = box.scene.render(box.poses);
  // The face spans 0.6 m at 4 m - 0.3 m: find its left edge along the middle row.
  int left = 0;
  while (left < kW && out.at(left, kH / 2)[2] > 0.5f) ++left;  // background is blue
  ASSERT_LT(left, kW / 2);
  const float* ink = box.scene.settings.outline.colour;
  EXPECT_NEAR(out.at(left + 1, kH / 2)[0], ink[0], 1e-6f);  // well inside the 2 px line
  EXPECT_NEAR(out.at(kW / 2, kH / 2)[0], box.scene.fragments[0].sideColour[0], 1e-6f);
}

// At rest the sides lie along camera rays: they cover no pixel and are left out of the BVH, so
// float rounding cannot make them stray samples. Turned, they are traced again.
TEST(Render, EdgeOnSidesAreNotTraced) {
  Scene scene;
  scene.fragments.push_back(render::extrudeOutline(
      scene.camera, render::regularPolygon({80, 60}, 30, 6), 4.0, 0.2, 0, 0));
  scene.texture[0] = flat(kW, kH, 1, 0, 0);
  scene.background = flat(kW, kH, 0, 0, 1);
  const Fragment& f = scene.fragments[0];
  std::shared_ptr<const FractureFrame> frame;
  ASSERT_TRUE(
      prepareFractureFrame(scene.view(), restPoses(scene.fragments), scene.settings, frame).ok());
  EXPECT_EQ(frame->atFrameTime.triangleGroup.size(),
            f.triangles.size() - 12);  // 6 sides, 2 triangles each
  std::vector<Pose> turned = restPoses(scene.fragments);
  turned[0].rotation = {std::cos(0.2), std::sin(0.2), 0, 0};
  ASSERT_TRUE(prepareFractureFrame(scene.view(), turned, scene.settings, frame).ok());
  EXPECT_EQ(frame->atFrameTime.triangleGroup.size(), f.triangles.size());
}

// Ink runs along a piece's corners, not between the many short sides of a traced curve: a
// 6-sided slab (corners of 60 degrees) is outlined on every side edge, a 48-sided one (7.5
// degrees) only along its front and back rims.
TEST(Render, SidesAreOutlinedAtCornersNotAlongCurves) {
  auto edgeCount = [](int sides) {
    Scene scene;
    scene.fragments.push_back(render::extrudeOutline(
        scene.camera, render::regularPolygon({80, 60}, 30, sides), 4.0, 0.2, 0, 0));
    scene.texture[0] = flat(kW, kH, 1, 0, 0);
    scene.background = flat(kW, kH, 0, 0, 1);
    std::shared_ptr<const FractureFrame> frame;
    EXPECT_TRUE(
        prepareFractureFrame(scene.view(), restPoses(scene.fragments), scene.settings, frame).ok());
    return frame ? frame->atFrameTime.edges.size() : std::size_t(0);
  };
  // The back face's rim, plus each side quad's front and back edges and, at corners, its two
  // edges along the camera rays.
  EXPECT_EQ(edgeCount(6), std::size_t(6 + 6 * 4));
  EXPECT_EQ(edgeCount(48), std::size_t(48 + 48 * 2));
}

TEST(Render, FragmentsOutOfViewLeaveTheBackground) {
  Scene scene;
  scene.texture[0] = flat(kW, kH, 1, 0, 0);
  scene.background = pattern(kW, kH, 1, 0.4);
  scene.fragments.push_back(makeBox({0.2, 0.2, 0.2}, 0, 0));
  scene.fragments.push_back(makeBox({0.2, 0.2, 0.2}, 1, 0));
  scene.fragments.push_back(makeBox({0.2, 0.2, 0.2}, 2, 0));
  std::vector<Pose> poses(3);
  poses[0].translation = {0, -2.5, -4};  // below the bottom of the frame
  poses[1].translation = {0, 1, 3};      // behind the camera
  poses[2].translation = {0, -0.5, -4};  // under the ground: the ground hides it
  const Image out = scene.render(poses);
  EXPECT_EQ(out.pixels, scene.background.pixels);
}

TEST(Render, TheNearerFragmentHidesTheFarther) {
  Scene scene;
  scene.texture[0] = flat(kW, kH, 1, 0, 0);
  scene.texture[1] = flat(kW, kH, 0, 1, 0);
  scene.background = flat(kW, kH, 0, 0, 1);
  scene.fragments.push_back(makeBox({0.5, 0.5, 0.1}, 0, 1));  // far, green
  scene.fragments.push_back(makeBox({0.2, 0.2, 0.1}, 1, 0));  // near, red
  std::vector<Pose> poses(2);
  poses[0].translation = {0, 1, -6};
  poses[1].translation = {0, 1, -4};
  for (int i = 0; i < 2; ++i) scene.fragments[i].rest = poses[i];
  const Image out = scene.render(poses);
  const float red[4] = {1, 0, 0, 1}, green[4] = {0, 1, 0, 1};
  EXPECT_TRUE(samePixel(out, kW / 2, kH / 2, red, 1e-6f));
  EXPECT_TRUE(samePixel(out, kW / 2 + 15, kH / 2, green, 1e-6f));  // far box: +-18 px
}

// A half-transparent front face shows what lies behind it, premultiplied "over".
TEST(Render, PartlyTransparentFrontFaceIsCompositedOverWhatIsBehind) {
  Scene scene;
  scene.texture[0] = flat(kW, kH, 0.5f, 0, 0, 0.5f);  // premultiplied: red at half coverage
  scene.texture[1] = flat(kW, kH, 0, 1, 0);
  scene.background = flat(kW, kH, 0, 0, 1);
  scene.fragments.push_back(makeBox({0.2, 0.2, 0.1}, 0, 0));
  scene.fragments.push_back(makeBox({0.5, 0.5, 0.1}, 1, 1));
  std::vector<Pose> poses(2);
  poses[0].translation = {0, 1, -4};
  poses[1].translation = {0, 1, -6};
  for (int i = 0; i < 2; ++i) scene.fragments[i].rest = poses[i];
  const Image out = scene.render(poses);
  const float overGreen[4] = {0.5f, 0.5f, 0, 1};
  EXPECT_TRUE(samePixel(out, kW / 2, kH / 2, overGreen, 1e-6f));
  poses[1].translation = {0, 5, -6};  // the back fragment gone: over the background
  const Image alone = scene.render(poses);
  const float overBlue[4] = {0.5f, 0, 0.5f, 1};
  EXPECT_TRUE(samePixel(alone, kW / 2, kH / 2, overBlue, 1e-6f));
}

// A vertical edge 2/16 px right of a pixel centre: of the centre and the 8 fixed samples
// (x offsets 1, -1, 5, -3, -5, -7, 3, 7 sixteenths), 3 fall on the fragment.
TEST(Render, EdgePixelsBlendByTheFixedSamplePattern) {
  Scene scene;
  scene.texture[0] = flat(kW, kH, 1, 0, 0);
  scene.background = flat(kW, kH, 0, 0, 1);
  const double edge = 60.5 + 2.0 / 16.0;
  const Ring square = {{edge, 20}, {140, 20}, {140, 100}, {edge, 100}};
  scene.fragments.push_back(render::extrudeOutline(scene.camera, square, 4.0, 0.2, 0, 0));
  const Image out = scene.render(restPoses(scene.fragments));
  const float blend[4] = {3.0f / 9, 0, 6.0f / 9, 1};
  EXPECT_TRUE(samePixel(out, 60, 60, blend, 1e-6f));
  const float red[4] = {1, 0, 0, 1};
  EXPECT_TRUE(samePixel(out, 61, 60, red, 1e-6f));
  scene.settings.edgeSamples = 0;  // centre samples only: a hard edge
  const Image hard = scene.render(restPoses(scene.fragments));
  EXPECT_EQ(hard.at(60, 60)[0], 0.0f);
}

TEST(Render, BadInputsFailWithAMessage) {
  Scene scene;
  scene.texture[0] = flat(kW, kH, 1, 0, 0);
  scene.background = flat(kW, kH, 0, 0, 1);
  scene.fragments.push_back(makeBox({0.2, 0.2, 0.2}, 0, 0));
  Image out(kW, kH, 4);
  const ImageView view = ImageView::of(out);
  std::vector<Pose> poses(1);
  poses[0].translation = {0, 1, -4};

  Status s =
      renderFracture(scene.view(), std::vector<Pose>{}, scene.settings, out.rect(), 1, 1, view);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("poses"), std::string::npos);

  std::vector<Pose> nan = poses;
  nan[0].translation.y = std::numeric_limits<double>::quiet_NaN();
  s = renderFracture(scene.view(), nan, scene.settings, out.rect(), 1, 1, view);
  EXPECT_NE(s.message().find("fragment 0"), std::string::npos);

  RenderParams bad = scene.settings;
  bad.light.bands = 0;
  s = renderFracture(scene.view(), poses, bad, out.rect(), 1, 1, view);
  EXPECT_NE(s.message().find("Light Bands is 0"), std::string::npos);
  bad = scene.settings;
  bad.edgeSamples = 5;
  EXPECT_FALSE(renderFracture(scene.view(), poses, bad, out.rect(), 1, 1, view).ok());

  FractureScene noTexture = scene.view();
  noTexture.texture[0] = nullptr;
  s = renderFracture(noTexture, poses, scene.settings, out.rect(), 1, 1, view);
  EXPECT_NE(s.message().find("texture"), std::string::npos);

  Scene halfSize = scene;  // textures at scale 1 rendered at scale 0.5
  s = renderFracture(halfSize.view(), poses, scene.settings, {0, 0, kW / 2, kH / 2}, 0.5, 1, view);
  EXPECT_NE(s.message().find("render scale"), std::string::npos);

  s = renderFracture(scene.view(), poses, scene.settings, {0, 0, kW + 1, kH}, 1, 1, view);
  EXPECT_NE(s.message().find("window"), std::string::npos);
  EXPECT_FALSE(renderFracture(scene.view(), poses, scene.settings, out.rect(), 0, 1, view).ok());
}

}  // namespace
}  // namespace crackfx
