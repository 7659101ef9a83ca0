// The fracture render at 1920x1080: ~300 prism fragments of a painted object covering about a
// fifth of the frame, posed mid-fall. Stages: frame preparation (posing, face groups, BVH),
// the BVH build alone, centre rays, shading (edge samples included), and the whole frame.
// The argument is the thread count. Goal: the whole frame under 100 ms with 2 threads.
// Edge samples: 8 (the default); the scene's object is painted with ink cracks along its cells.
#include <benchmark/benchmark.h>

#include <cstring>

#include "crackfx/render.h"
#include "render_passes.h"
#include "render_test_scene.h"

namespace crackfx {
namespace {

constexpr int kWidth = 1920, kHeight = 1080;

struct BenchScene {
  render::TestShatter shatter = render::makeTestShatter(kWidth, kHeight, 390, 11);
  std::vector<Pose> poses = render::scatteredPoses(shatter.fragments, 0.5, 3);
  RenderSettings settings = defaultRenderSettings();
  Image out{kWidth, kHeight, 4};

  int triangles() const {
    int n = 0;
    for (const Fragment& f : shatter.fragments) n += int(f.triangles.size());
    return n;
  }
};

BenchScene& scene() {
  static BenchScene s;
  return s;
}

std::shared_ptr<const FractureFrame> prepared() {
  std::shared_ptr<const FractureFrame> frame;
  BenchScene& s = scene();
  if (!prepareFractureFrame(s.shatter.view(), s.poses, s.settings, frame)) std::abort();
  return frame;
}

void sceneCounters(benchmark::State& state) {
  state.counters["fragments"] = double(scene().shatter.fragments.size());
  state.counters["triangles"] = scene().triangles();
}

void BM_PrepareFrame(benchmark::State& state) {
  scene();  // built before timing
  for (auto _ : state) benchmark::DoNotOptimize(prepared());
  sceneCounters(state);
}

void BM_BvhBuild(benchmark::State& state) {
  BenchScene& s = scene();
  std::vector<float> xyz;
  std::vector<std::uint32_t> indices;
  for (std::size_t i = 0; i < s.shatter.fragments.size(); ++i) {
    const Fragment& f = s.shatter.fragments[i];
    const std::uint32_t base = std::uint32_t(xyz.size() / 3);
    for (const Vec3& v : f.vertices) {
      const Vec3 w = transform(s.poses[i], v);
      xyz.insert(xyz.end(), {float(w.x), float(w.y), float(w.z)});
    }
    for (const auto& t : f.triangles) {
      for (int k : t) indices.push_back(base + std::uint32_t(k));
    }
  }
  for (auto _ : state) {
    render::Bvh bvh;
    if (!bvh.build(xyz, indices)) std::abort();
  }
  sceneCounters(state);
}

void BM_TraceCentres(benchmark::State& state) {
  const auto frame = prepared();
  const PixelRect window{0, 0, kWidth, kHeight};
  for (auto _ : state) {
    render::CentreSamples centres;
    render::traceCentres(*frame, window, 1.0, int(state.range(0)), centres);
    benchmark::DoNotOptimize(centres.keys.data());
  }
}

void BM_ShadeWindow(benchmark::State& state) {
  const auto frame = prepared();
  const PixelRect window{0, 0, kWidth, kHeight};
  render::CentreSamples centres;
  render::traceCentres(*frame, window, 1.0, 1, centres);
  int edges = 0, covered = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const int k = centres.key(x, y);
      covered += k >= 0;
      edges += centres.key(x - 1, y) != k || centres.key(x + 1, y) != k ||
               centres.key(x, y - 1) != k || centres.key(x, y + 1) != k;
    }
  }
  Image& out = scene().out;
  for (auto _ : state) {
    render::shadeWindow(*frame, centres, window, 1.0, int(state.range(0)), ImageView::of(out));
    benchmark::ClobberMemory();
  }
  state.counters["covered%"] = 100.0 * covered / (kWidth * kHeight);
  state.counters["edge%"] = 100.0 * edges / (kWidth * kHeight);
}

void BM_WholeFrame(benchmark::State& state) {
  BenchScene& s = scene();
  for (auto _ : state) {
    const Status st = renderFracture(s.shatter.view(), s.poses, s.settings, s.out.rect(), 1.0,
                                     int(state.range(0)), ImageView::of(s.out));
    if (!st) std::abort();
    benchmark::ClobberMemory();
  }
  sceneCounters(state);
}

BENCHMARK(BM_PrepareFrame)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BvhBuild)->Unit(benchmark::kMillisecond)->UseRealTime();
// CPU columns are the whole process's CPU time: on a busy machine real time with 2 threads says
// how much of the second core was free, CPU time how much work a frame is.
BENCHMARK(BM_TraceCentres)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_ShadeWindow)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_WholeFrame)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

}  // namespace
}  // namespace crackfx
