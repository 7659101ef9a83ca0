// How long each demo scene takes to draw (plate, mattes, clean background), at the demo's size
// and at 1080p: into a fresh DemoScene (allocating its images, whose first touch is page
// faults), and into a reused one (drawing alone).
#include <benchmark/benchmark.h>

#include <string>

#include "demo_scenes.h"

namespace {

void drawScene(benchmark::State& state, const std::string& name) {
  const int height = int(state.range(0)), width = height * 16 / 9;
  const bool reuse = state.range(1) != 0;
  crackfx::demo::DemoScene kept;
  for (auto _ : state) {
    crackfx::demo::DemoScene fresh;
    crackfx::demo::DemoScene& scene = reuse ? kept : fresh;
    std::string error;
    if (!crackfx::demo::makeDemoScene(name, width, height, scene, error)) {
      state.SkipWithError(error.c_str());
      return;
    }
    benchmark::DoNotOptimize(scene.plate.pixels.data());
  }
}

void sizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"height", "reuse"});
  for (int height : {540, 1080}) {
    for (int reuse : {0, 1}) b->Args({height, reuse});
  }
  b->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK_CAPTURE(drawScene, bowl, std::string("bowl"))->Apply(sizes);
BENCHMARK_CAPTURE(drawScene, house, std::string("house"))->Apply(sizes);
BENCHMARK_CAPTURE(drawScene, statue, std::string("statue"))->Apply(sizes);
