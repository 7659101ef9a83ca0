// The fracture render at 1920x1080: ~300 prism fragments of a painted object covering about a
// fifth of the frame, posed mid-fall. Stages: frame preparation (posing, face groups, BVHs, the
// shadow setup), the BVH build alone, centre rays (with and without shadow bands), shading (edge
// samples included), and the whole frame without shadows, with shadows, and with shadows and
// every output. The argument is the thread count. The ByPieces cases cut the same object into
// about 300, 2000 and 5000 fragments: the frame's preparation, its search for the pieces that
// may shadow each other (grid and every pair) and the whole frame on one thread.
//
// Goal: shadows at most double the frame's render time. BM_ShadowCost renders the frame without
// and with shadows alternately in each iteration and reports the ratio of their process CPU
// times, so that a busy machine slows both alike. Edge samples: 8 (the default); the object is
// painted with ink cracks along its cells.
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <map>
#include <memory>

#include "bench_status.h"
#include "crackfx/render.h"
#include "render/render_passes.h"
#include "render/render_shade.h"
#include "render/render_shadow.h"
#include "render/render_test_scene.h"

namespace crackfx {
namespace {

using bench::skipped;

constexpr int kWidth = 1920, kHeight = 1080;

RenderParams withShadows(bool on) {
  return render::renderParamsWithShadows(on ? 0.5 : 0.0);
}

struct BenchScene {
  render::TestShatter shatter;
  FramePoses poses;
  Image beauty{kWidth, kHeight, 4}, fragments{kWidth, kHeight, 4}, shadow{kWidth, kHeight, 1};
  Image idColour{kWidth, kHeight, 4}, id{kWidth, kHeight, 1}, depth{kWidth, kHeight, 1};
  Image motion{kWidth, kHeight, 2};

  explicit BenchScene(int cells = 390)
      : shatter(render::makeTestShatter(kWidth, kHeight, cells, 11)) {
    poses.poses = render::scatteredPoses(shatter.fragments, 0.5, 3);
    poses.motionEndPoses = render::scatteredPoses(shatter.fragments, 0.51, 3);
  }
  int triangles() const {
    int n = 0;
    for (const Fragment& f : shatter.fragments) n += int(f.triangles.size());
    return n;
  }
  RenderTargets beautyOnly() {
    RenderTargets t;
    t.beauty = ImageView::of(beauty);
    return t;
  }
  RenderTargets all() {
    RenderTargets t = beautyOnly();
    t.fragments = ImageView::of(fragments);
    t.shadow = ImageView::of(shadow);
    t.idColour = ImageView::of(idColour);
    t.id = ImageView::of(id);
    t.depth = ImageView::of(depth);
    t.motion = ImageView::of(motion);
    return t;
  }
};

BenchScene& scene() {
  static BenchScene s;
  return s;
}

// The same object cut into `cells` cells (one scene per count, built on first use).
BenchScene& sceneOf(int cells) {
  static std::map<int, std::unique_ptr<BenchScene>> scenes;
  std::unique_ptr<BenchScene>& s = scenes[cells];
  if (!s) s = std::make_unique<BenchScene>(cells);
  return *s;
}

Status prepare(bool shadows, std::shared_ptr<const FractureFrame>& frame) {
  BenchScene& s = scene();
  return prepareFractureFrame(s.shatter.view(), s.poses, withShadows(shadows), frame);
}

void sceneCounters(benchmark::State& state) {
  state.counters["fragments"] = double(scene().shatter.fragments.size());
  state.counters["triangles"] = scene().triangles();
}

void BM_PrepareFrame(benchmark::State& state) {
  scene();  // built before timing
  for (auto _ : state) {
    std::shared_ptr<const FractureFrame> frame;
    if (skipped(state, prepare(state.range(0) != 0, frame))) break;
    benchmark::DoNotOptimize(frame);
  }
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
      const Vec3 w = transform(s.poses.poses[i], v);
      xyz.insert(xyz.end(), {float(w.x), float(w.y), float(w.z)});
    }
    for (const auto& t : f.triangles) {
      for (int k : t) indices.push_back(base + std::uint32_t(k));
    }
  }
  for (auto _ : state) {
    render::Bvh bvh;
    if (skipped(state, bvh.build(xyz, indices, RayTracerIsa::Avx2))) break;
  }
  sceneCounters(state);
}

const PixelRect kWindow{0, 0, kWidth, kHeight};

void pieceCounters(benchmark::State& state, const BenchScene& s) {
  state.counters["fragments"] = double(s.shatter.fragments.size());
}

// How a frame's preparation (posing, face groups, BVHs, which pieces may shadow which) grows
// with the piece count, shadows on. Argument: cells.
void BM_PrepareFrameByPieces(benchmark::State& state) {
  BenchScene& s = sceneOf(int(state.range(0)));
  for (auto _ : state) {
    std::shared_ptr<const FractureFrame> frame;
    if (skipped(state, prepareFractureFrame(s.shatter.view(), s.poses, withShadows(true), frame))) {
      break;
    }
    benchmark::DoNotOptimize(frame);
  }
  pieceCounters(state, s);
}

// Which pieces may shadow which (a frame's one search over pairs), through the grid across the
// light (0) or by testing every pair (1), as the frame's fragments are posed. Arguments: cells,
// every pair.
void BM_ShadowCastersByPieces(benchmark::State& state) {
  BenchScene& s = sceneOf(int(state.range(0)));
  const RenderParams settings = withShadows(true);
  std::shared_ptr<const FractureFrame> frame;
  if (skipped(state, prepareFractureFrame(s.shatter.view(), s.poses, settings, frame))) return;
  const Vec3 toLight = render::towardLight(settings.light);
  const double spread = std::tan(0.5 * settings.light.softnessDegrees * 3.14159265358979 / 180);
  std::vector<std::uint8_t> receives;
  for (auto _ : state) {
    std::vector<render::FragmentState> states = frame->atFrameTime.fragments;
    render::findShadowCasters(states, toLight, spread, receives, state.range(1) != 0);
    benchmark::DoNotOptimize(receives.data());
  }
  pieceCounters(state, s);
}

// The whole frame with shadows on one thread by piece count. Argument: cells.
void BM_WholeFrameByPieces(benchmark::State& state) {
  BenchScene& s = sceneOf(int(state.range(0)));
  for (auto _ : state) {
    const Status st = renderFracture(s.shatter.view(), s.poses, withShadows(true), kWindow, 1.0, 1,
                                     s.beautyOnly());
    if (skipped(state, st)) break;
    benchmark::ClobberMemory();
  }
  pieceCounters(state, s);
}

// Arguments: threads, shadows (0/1).
void BM_TraceCentres(benchmark::State& state) {
  const bool shadows = state.range(1) != 0;
  std::shared_ptr<const FractureFrame> frame;
  if (skipped(state, prepare(shadows, frame))) return;
  for (auto _ : state) {
    render::CentreSamples centres;
    render::traceCentres(frame->atFrameTime, kWindow, 1.0, int(state.range(0)), shadows, centres);
    benchmark::DoNotOptimize(centres.keys.get());
  }
}

// Arguments: threads, shadows (0/1). Counters: covered and edge pixels (geometric or shadow).
void BM_ShadeWindow(benchmark::State& state) {
  const bool shadows = state.range(1) != 0;
  std::shared_ptr<const FractureFrame> frame;
  if (skipped(state, prepare(shadows, frame))) return;
  render::CentreSamples centres;
  render::traceCentres(frame->atFrameTime, kWindow, 1.0, 1, shadows, centres);
  int edges = 0, covered = 0, shadowed = 0, casting = 0, castingGround = 0, shadowedGround = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const int k = centres.key(x, y), b = centres.band(x, y);
      covered += k >= 0;
      shadowed += b > 0;
      casting += (render::shadowRaysOf(frame->atFrameTime, centres, k, x, y) != 0);
      castingGround += k < 0 && (render::shadowRaysOf(frame->atFrameTime, centres, k, x, y) != 0);
      shadowedGround += k < 0 && b > 0;
      edges += centres.key(x - 1, y) != k || centres.key(x + 1, y) != k ||
               centres.key(x, y - 1) != k || centres.key(x, y + 1) != k ||
               centres.band(x - 1, y) != b || centres.band(x + 1, y) != b ||
               centres.band(x, y - 1) != b || centres.band(x, y + 1) != b;
    }
  }
  const render::Outputs outputs{scene().beautyOnly(), nullptr, 1.0};
  for (auto _ : state) {
    render::shadeWindow(frame->atFrameTime, centres, kWindow, 1.0, int(state.range(0)), outputs);
    benchmark::ClobberMemory();
  }
  state.counters["covered%"] = 100.0 * covered / (kWidth * kHeight);
  state.counters["shadowed%"] = 100.0 * shadowed / (kWidth * kHeight);
  state.counters["casting%"] = 100.0 * casting / (kWidth * kHeight);
  state.counters["castingGround%"] = 100.0 * castingGround / (kWidth * kHeight);
  state.counters["shadowedGround%"] = 100.0 * shadowedGround / (kWidth * kHeight);
  state.counters["edge%"] = 100.0 * edges / (kWidth * kHeight);
}

// Arguments: threads, mode (0: no shadows, 1: shadows, 2: shadows and every output).
void BM_WholeFrame(benchmark::State& state) {
  BenchScene& s = scene();
  const int mode = int(state.range(1));
  const RenderParams settings = withShadows(mode > 0);
  const RenderTargets targets = mode == 2 ? s.all() : s.beautyOnly();
  for (auto _ : state) {
    const Status st = renderFracture(s.shatter.view(), s.poses, settings, kWindow, 1.0,
                                     int(state.range(0)), targets);
    if (skipped(state, st)) break;
    benchmark::ClobberMemory();
  }
  sceneCounters(state);
}

double processSeconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// The goal's measure: each iteration renders the whole frame without, then with shadows (and
// then with every output), timing each by process CPU time.
void BM_ShadowCost(benchmark::State& state) {
  BenchScene& s = scene();
  const int threads = int(state.range(0));
  double plain = 0, shadowed = 0, everything = 0;
  Status rendered;
  auto run = [&](bool shadows, const RenderTargets& t) {
    const double start = processSeconds();
    rendered =
        renderFracture(s.shatter.view(), s.poses, withShadows(shadows), kWindow, 1.0, threads, t);
    return processSeconds() - start;
  };
  for (auto _ : state) {
    plain += run(false, s.beautyOnly());
    if (skipped(state, rendered)) break;
    shadowed += run(true, s.beautyOnly());
    if (skipped(state, rendered)) break;
    everything += run(true, s.all());
    if (skipped(state, rendered)) break;
  }
  const double n = double(state.iterations());
  state.counters["plainCpuMs"] = 1e3 * plain / n;
  state.counters["shadowCpuMs"] = 1e3 * shadowed / n;
  state.counters["allOutputsCpuMs"] = 1e3 * everything / n;
  state.counters["shadowRatio"] = shadowed / plain;
  state.counters["allOutputsRatio"] = everything / plain;
}

BENCHMARK(BM_PrepareFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BvhBuild)->Unit(benchmark::kMillisecond)->UseRealTime();
// CPU columns are the whole process's CPU time: on a busy machine real time with 2 threads says
// how much of the second core was free, CPU time how much work a frame is.
void cpuTimed(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
}
// (threads, shadows): one thread without and with shadows, two threads with.
void passArgs(benchmark::internal::Benchmark* b) {
  cpuTimed(b->Args({1, 0})->Args({1, 1})->Args({2, 1}));
}
BENCHMARK(BM_TraceCentres)->Apply(passArgs);
BENCHMARK(BM_ShadeWindow)->Apply(passArgs);
BENCHMARK(BM_WholeFrame)
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Args({2, 2})
    ->Apply(cpuTimed);
// Cells of the test object: about 300, 2000 and 5000 fragments (the outline clips some away).
void byPieces(benchmark::internal::Benchmark* b) {
  cpuTimed(b->Arg(390)->Arg(2600)->Arg(6500));
}
BENCHMARK(BM_PrepareFrameByPieces)->Apply(byPieces);
BENCHMARK(BM_ShadowCastersByPieces)
    ->ArgsProduct({{390, 2600, 6500}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK(BM_WholeFrameByPieces)->Apply(byPieces);
BENCHMARK(BM_ShadowCost)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace crackfx
