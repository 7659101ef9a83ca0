#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

#include "crack_scenes.h"
#include "crackfx/effect.h"
#include "scene/scene.h"

namespace crackfx {
namespace {

using Bowl = test::Plates;

Bowl bowl() {
  return test::bowlPlates();
}

EffectParams params(ViewMode view) {
  EffectParams p = defaultEffectParams(200, 160);
  p.impacts[0].position = {95, 50};
  p.impacts[0].startTime = 0.1;
  p.timing.speed = 300;
  p.sites[kFrontLayer].count = 25;
  p.sites[kBackLayer].count = 15;
  p.view = view;
  return p;
}

Image renderView(const Bowl& b, const EffectParams& p, double t, PixelRect window = {},
                 int threads = 1, Image out = Image()) {
  if (out.empty()) out = Image(200, 160, 4, -3.0f);
  FrameRequest r;
  r.time = t;
  r.window = window.empty() ? out.rect() : window;
  r.threads = threads;
  const Status s = renderFrame(b.inputs(), p, r, ImageView::of(out), nullptr);
  EXPECT_TRUE(s.ok()) << s.message();
  return out;
}

class Views : public ::testing::TestWithParam<ViewMode> {};

TEST_P(Views, TilesAndThreadsAgreeAndTheViewDiffersFromThePlate) {
  const Bowl b = bowl();
  const EffectParams p = params(GetParam());
  const Image whole = renderView(b, p, 0.4);
  Image tiled(200, 160, 4, -3.0f);
  for (const PixelRect& r : {PixelRect{0, 0, 70, 100}, PixelRect{70, 0, 200, 100},
                             PixelRect{0, 100, 150, 160}, PixelRect{150, 100, 200, 160}}) {
    tiled = renderView(b, p, 0.4, r, 1, tiled);
  }
  EXPECT_EQ(tiled.pixels, whole.pixels);
  EXPECT_EQ(renderView(b, p, 0.4, {}, 4).pixels, whole.pixels);
  int changed = 0;
  for (std::size_t i = 0; i < whole.pixels.size(); ++i)
    changed += whole.pixels[i] != b.plate.pixels[i];
  EXPECT_GT(changed, int(whole.pixels.size() / 2));  // the plate is dimmed everywhere
}

std::string viewName(const ::testing::TestParamInfo<ViewMode>& info) {
  switch (info.param) {
    case ViewMode::Cells:
      return "Cells";
    case ViewMode::CrackGraph:
      return "CrackGraph";
    default:
      return "Mattes";
  }
}

INSTANTIATE_TEST_SUITE_P(ArtDirection, Views,
                         ::testing::Values(ViewMode::Cells, ViewMode::CrackGraph, ViewMode::Mattes),
                         viewName);

std::shared_ptr<const scene::Scene> sceneOf(const Bowl& b, const EffectParams& p) {
  std::shared_ptr<const scene::Scene> sc;
  EXPECT_TRUE(scene::acquireScene(b.inputs(), p, 1, sc).ok());
  return sc;
}

TEST(CellsView, EachCellHasItsOwnStableFlatColour) {
  const Bowl b = bowl();
  EffectParams p = params(ViewMode::Cells);
  const Image a = renderView(b, p, 0.2);
  const Image later = renderView(b, p, 0.9);  // the cells view does not change with time
  EXPECT_EQ(a.pixels, later.pixels);
  const auto sc = sceneOf(b, p);
  std::set<std::tuple<float, float, float>> colours;
  int sampled = 0;
  for (const Cell& c : sc->layer[kFrontLayer].cells.cells) {
    // A pixel deep inside the cell, away from borders and the site dot.
    const Vec2 q = c.centroid + Vec2{2.5, 2.5};
    const int x = int(q.x), y = int(q.y);
    if (!contains(c.shape, {x + 0.5, y + 0.5}) ||
        distanceToBoundary(c.shape, {x + 0.5, y + 0.5}) < 3) {
      continue;
    }
    if (b.front.at(x, y)[0] < 1.0f) continue;
    const float* px = a.at(x, y);
    colours.insert({px[0], px[1], px[2]});
    ++sampled;
  }
  EXPECT_GT(sampled, 10);
  EXPECT_EQ(int(colours.size()), sampled);
}

TEST(CrackGraphView, CrackedEdgesLightUpOverTime) {
  const Bowl b = bowl();
  const EffectParams p = params(ViewMode::CrackGraph);
  const Image before = renderView(b, p, 0.0), after = renderView(b, p, 5.0);
  const auto sc = sceneOf(b, p);
  const CrackGraph& g = sc->layer[kFrontLayer].cells.graph;
  int brighter = 0, edges = 0;
  for (const CrackEdge& e : g.edges) {
    const Vec2 m = (g.nodes[e.a].position + g.nodes[e.b].position) * 0.5;
    const int x = int(m.x), y = int(m.y);
    auto lum = [&](const Image& img) {
      const float* px = img.at(x, y);
      return px[0] + px[1] + px[2];
    };
    ++edges;
    brighter += lum(after) > 1.5f * lum(before);
  }
  EXPECT_GT(brighter, edges * 3 / 4);
}

TEST(MattesView, HalvesAndShadowHaveTheirColours) {
  Bowl b = bowl();
  const Image shadow = test::matteOf(test::ellipse({100, 18}, 60, 8), 200, 160);
  EffectInputs in = b.inputs();
  in.shadowMatte = &shadow;
  Image out(200, 160, 4);
  FrameRequest r;
  r.window = out.rect();
  ASSERT_TRUE(renderFrame(in, params(ViewMode::Mattes), r, ImageView::of(out), nullptr).ok());
  const float* front = out.at(135, 45);    // front wall, away from the impact mark
  const float* inside = out.at(100, 100);  // back half seen inside the bowl
  const float* sh = out.at(100, 15);
  EXPECT_GT(front[0], 2 * front[1]);
  EXPECT_GT(inside[1], 2 * inside[0]);
  EXPECT_GT(sh[2], 2 * sh[0]);
}

}  // namespace
}  // namespace crackfx
