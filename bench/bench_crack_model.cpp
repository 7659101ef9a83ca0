// The crack model at 1920x1080: a hollow object (BH ellipse, FH ellipse in front) covering about
// a third of the frame. Stages: layers (mattes only, then textures), contours, cells and crack
// graph per site count, the whole cached scene per site count, crack timing, and the 2D crack
// frame with a cached scene. Goal: a scene of 300 sites per layer well under 1 s, a crack frame
// well under 100 ms with 2 threads.
#include <benchmark/benchmark.h>

#include "../tests/core/crack_scenes.h"
#include "bench_status.h"
#include "crackfx/cells.h"
#include "crackfx/contours.h"
#include "crackfx/effect.h"
#include "crackfx/layers.h"
#include "scene/scene.h"

namespace crackfx {
namespace {

using bench::skipped;

constexpr int kWidth = 1920, kHeight = 1080;

struct Plate : test::Plates {
  Plate() {
    back = test::ellipseMatte({960, 560}, 560, 420, kWidth, kHeight);
    front = test::ellipseMatte({960, 500}, 520, 380, kWidth, kHeight);
    plate = test::plateOf(back);
    islands = traceContours(front, 1.0, defaultContourParams());
  }
  std::vector<Polygon> islands;

  LayerInputs layerInputs(int threads, bool textures) const {
    LayerInputs in;
    in.plate = &plate;
    in.frontMatte = &front;
    in.backMatte = &back;
    in.threads = threads;
    in.withTextures = textures;
    return in;
  }
};

Plate& plate() {
  static Plate p;
  return p;
}

EffectParams paramsWith(int sites) {
  EffectParams p = defaultEffectParams(kWidth, kHeight);
  p.sites[kFrontLayer].count = sites;
  p.sites[kBackLayer].count = sites;
  return p;
}

void BM_LayersMattes(benchmark::State& state) {
  const LayerInputs in = plate().layerInputs(int(state.range(0)), false);
  for (auto _ : state) {
    Layers l;
    if (skipped(state, buildLayers(in, l))) break;
    benchmark::DoNotOptimize(l);
  }
}
BENCHMARK(BM_LayersMattes)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_LayersWithTextures(benchmark::State& state) {
  const LayerInputs in = plate().layerInputs(int(state.range(0)), true);
  for (auto _ : state) {
    Layers l;
    if (skipped(state, buildLayers(in, l))) break;
    benchmark::DoNotOptimize(l);
  }
}
BENCHMARK(BM_LayersWithTextures)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// One matte's cover of the site grid (1080 lines: blocks of 16.875 pixels), as buildLayers
// computes it for each layer.
void BM_BlockCover(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(blockCover(plate().front));
}
BENCHMARK(BM_BlockCover)->Unit(benchmark::kMillisecond);

void BM_Contours(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(traceContours(plate().front, 1.0, ContourParams()));
}
BENCHMARK(BM_Contours)->Unit(benchmark::kMillisecond);

void BM_Sites(benchmark::State& state) {
  SiteParams p;
  p.count = int(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(placeSites(plate().islands, plate().front.height, 0, p, {}));
}
BENCHMARK(BM_Sites)->Arg(40)->Arg(300)->Arg(2000)->Unit(benchmark::kMillisecond);

// The CGAL part: Voronoi diagram and exact arrangement with the outline.
void BM_CellsAndGraph(benchmark::State& state) {
  SiteParams p;
  p.count = int(state.range(0));
  const std::vector<Site> sites = placeSites(plate().islands, plate().front.height, 0, p, {});
  for (auto _ : state) {
    LayerCells cells;
    if (skipped(state, buildCells(plate().islands, sites, 0, 0, cells))) break;
    benchmark::DoNotOptimize(cells);
  }
}
BENCHMARK(BM_CellsAndGraph)->Arg(40)->Arg(300)->Arg(2000)->Unit(benchmark::kMillisecond);

// Everything a render farm node builds once per process: hashing the inputs, mattes, contours,
// sites and cells of both layers (the argument is the site count per layer; 2 threads).
void BM_SceneBuild(benchmark::State& state) {
  const EffectParams p = paramsWith(int(state.range(0)));
  const EffectInputs in = plate().inputs();
  for (auto _ : state) {
    purgeCaches();
    std::shared_ptr<const scene::Scene> sc;
    if (skipped(state, scene::acquireScene(in, p, 2, sc))) break;
    benchmark::DoNotOptimize(sc);
  }
}
BENCHMARK(BM_SceneBuild)->Arg(40)->Arg(300)->Arg(2000)->Unit(benchmark::kMillisecond);

void BM_CrackTiming(benchmark::State& state) {
  const EffectParams p = paramsWith(int(state.range(0)));
  std::shared_ptr<const scene::Scene> sc;
  if (skipped(state, scene::acquireScene(plate().inputs(), p, 2, sc))) return;
  for (auto _ : state) {
    scene::Cracks c;
    if (skipped(state, scene::computeCracks(*sc, p, c, nullptr))) break;
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_CrackTiming)->Arg(40)->Arg(300)->Arg(2000)->Unit(benchmark::kMillisecond);

// One crack-phase frame at 1080p, late in the crack phase (most ink), the scene cached: includes
// hashing the mattes to find the scene. Arguments: site count per layer, threads; the last is
// the most a Cell Count takes (kMaxSitesPerLayer).
void BM_CrackFrame(benchmark::State& state) {
  const EffectParams p = paramsWith(int(state.range(0)));
  Image out(kWidth, kHeight, 4);
  FrameRequest r;
  r.time = 0.6;
  r.window = out.rect();
  r.threads = int(state.range(1));
  if (skipped(state, renderFrame(plate().inputs(), p, r, ImageView::of(out), nullptr))) return;
  for (auto _ : state) {
    if (skipped(state, renderFrame(plate().inputs(), p, r, ImageView::of(out), nullptr))) break;
  }
}
BENCHMARK(BM_CrackFrame)
    ->Args({40, 1})
    ->Args({40, 2})
    ->Args({300, 1})
    ->Args({300, 2})
    ->Args({1000, 2})
    ->Args({kMaxSitesPerLayer, 2})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace crackfx
