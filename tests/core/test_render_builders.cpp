// The fracture render on fragments from the real stage builders (buildCamera, buildFragments):
// hand-made cells, one of them concave with a hole, on a front and a back layer. At rest the
// render is the 2D frame.
#include <gtest/gtest.h>

#include <cmath>

#include "crackfx/camera.h"
#include "crackfx/fragments.h"
#include "crackfx/render.h"
#include "sim_fixtures.h"

namespace crackfx {
namespace {

using fixtures::makeCell;

constexpr int kW = 200, kH = 150;

Ring rect(double x1, double y1, double x2, double y2) {
  return {{x1, y1}, {x2, y1}, {x2, y2}, {x1, y2}};
}

// Front layer: a 2 x 2 split of [60, 140] x [30, 110], the top-left cell an L with a square hole;
// back layer: one cell over the same square.
std::vector<Cell> testCells() {
  std::vector<Cell> cells;
  const Ring l = {{60, 70}, {100, 70}, {100, 90}, {80, 90}, {80, 110}, {60, 110}};
  const Ring hole = {{66, 76}, {66, 84}, {74, 84}, {74, 76}};  // clockwise
  cells.push_back(makeCell(0, kFrontLayer, l, {hole}));
  cells.push_back(
      makeCell(1, kFrontLayer, {{80, 90}, {100, 90}, {100, 70}, {140, 70}, {140, 110}, {80, 110}}));
  cells.push_back(makeCell(2, kFrontLayer, rect(60, 30, 100, 70)));
  cells.push_back(makeCell(3, kFrontLayer, rect(100, 30, 140, 70)));
  cells.push_back(makeCell(4, kBackLayer, rect(60, 30, 140, 110)));
  return cells;
}

Image pattern(double phase, float alpha = 1.0f) {
  Image im(kW, kH, 4);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      float* p = im.at(x, y);
      p[0] = float(0.3 + 0.5 * std::sin(x * 0.09 + phase) * std::sin(x * 0.09 + phase)) * alpha;
      p[1] = float(0.4 + 0.3 * std::cos(y * 0.07 - phase)) * alpha;
      p[2] = float(0.2 + 0.002 * (x + y)) * alpha;
      p[3] = alpha;
    }
  }
  return im;
}

struct Built {
  Camera camera;
  std::vector<Fragment> fragments;
  Built() {
    const std::vector<Cell> cells = testCells();
    Box2 bounds;
    for (const Cell& c : cells) {
      for (const Vec2& p : c.shape.outer) bounds.extend(p);
    }
    CameraParams cp = defaultCameraParams();
    cp.horizonY = 120;
    EXPECT_TRUE(buildCamera(cp, kW, kH, bounds, camera).ok());
    const Image* textures[2] = {nullptr, nullptr};
    EXPECT_TRUE(
        buildFragments(cells, camera, defaultFragmentParams(), textures, 1.0, fragments).ok());
  }
  std::vector<Pose> rest() const {
    std::vector<Pose> poses;
    for (const Fragment& f : fragments) poses.push_back(f.rest);
    return poses;
  }
};

Image render(const Built& b, const Image& front, const Image& back, const Image& background) {
  FractureScene scene;
  scene.camera = &b.camera;
  scene.fragments = &b.fragments;
  scene.texture[kFrontLayer] = &front;
  scene.texture[kBackLayer] = &back;
  scene.background = &background;
  Image out(kW, kH, 4);
  RenderParams settings = defaultRenderParams();
  settings.light.shadowDarkness = 0.0;  // the plate's own pixels, without a computed shadow
  const Status s =
      renderFracture(scene, b.rest(), settings, out.rect(), 1.0, 2, ImageView::of(out));
  EXPECT_TRUE(s.ok()) << s.message();
  return out;
}

TEST(RenderBuilders, AtRestBuiltFragmentsReproduceThePlate) {
  const Built b;
  ASSERT_EQ(b.fragments.size(), 5u);
  const Image plate = pattern(0.0);
  const Image out = render(b, plate, plate, plate);
  float worst = 0;
  for (std::size_t i = 0; i < out.pixels.size(); ++i) {
    worst = std::max(worst, std::fabs(out.pixels[i] - plate.pixels[i]));
  }
  EXPECT_LT(worst, 2e-5f);
}

// A half-transparent front layer shows the back layer through it; the hole in a front cell
// shows the back layer alone; outside the object, the background.
TEST(RenderBuilders, AtRestLayersCompositeFrontOverBackOverBackground) {
  const Built b;
  const Image front = pattern(0.0, 0.5f), back = pattern(1.0), background = pattern(2.0);
  const Image out = render(b, front, back, background);
  auto expectPixel = [&](int x, int y, const Image& behind) {
    for (int c = 0; c < 4; ++c) {
      EXPECT_NEAR(out.at(x, y)[c], front.at(x, y)[c] + 0.5f * behind.at(x, y)[c], 2e-5f)
          << x << ", " << y;
    }
  };
  expectPixel(120, 50, back);  // front cell 3 over the back cell
  expectPixel(90, 100, back);  // inside the concave L
  for (int c = 0; c < 4; ++c) {
    EXPECT_NEAR(out.at(70, 80)[c], back.at(70, 80)[c], 2e-5f);  // through the front cell's hole
    EXPECT_EQ(out.at(30, 50)[c], background.at(30, 50)[c]);     // outside the object
  }
}

}  // namespace
}  // namespace crackfx
