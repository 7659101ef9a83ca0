// The effect's one entry point at 1920x1080 mid-fall: a hollow object (BH ellipse, FH ellipse in
// front) of about 300 pieces, 0.3 s after the first release (the painted shadow faded out, the
// pieces in the air). Benchmarks: the whole frame through renderFrame (Beauty, the default), all
// seven outputs at once, Beauty with motion blur, a crack-phase frame; the frame's stages timed
// one by one as renderFrame runs them (scene and cracks from the cache, the cracked textures,
// the poses, preparing the posed scene, ray tracing and shading); the plug-in's per-frame key
// (the inputs' content hash); the layers and their textures built cold; the clean background's
// fill on a gradient and on a brick wall; and the cost of all
// outputs against Beauty alone as a CPU-time ratio within each iteration, so that a busy machine
// slows both alike.
//
// The first frame of a timeline simulates up to its time (about 1 s of one core for 300 pieces
// of a house to t = 5 s: BM_HouseColdTo5s, 0.96 s of CPU time on the 2-core machine): every
// benchmark renders once before timing. A case that cannot render is skipped with its error.
#include <benchmark/benchmark.h>

#include <ctime>
#include <vector>

#include "../tests/core/crack_scenes.h"
#include "bench_status.h"
#include "crackfx/effect.h"
#include "crackfx/layers.h"
#include "crackfx/render.h"
#include "layers/row_fill.h"
#include "layers/texture_fill.h"
#include "scene/scene.h"

namespace crackfx {
namespace {

using bench::skipped;

constexpr int kWidth = 1920, kHeight = 1080;
const PixelRect kWindow{0, 0, kWidth, kHeight};

struct Bench {
  test::Plates plates;
  EffectParams params = defaultEffectParams(kWidth, kHeight);
  double release = 0;
  Status ready;  // why the scene could not be built, if it could not

  Bench() {
    plates.back = test::ellipseMatte({960, 560}, 560, 420, kWidth, kHeight);
    plates.front = test::ellipseMatte({960, 500}, 520, 380, kWidth, kHeight);
    plates.plate = test::plateOf(plates.back);
    params.sites[kFrontLayer].count = 200;
    params.sites[kBackLayer].count = 100;
    std::shared_ptr<const scene::Scene> sc;
    ready = scene::acquireScene(plates.inputs(), params, 2, sc);
    if (!ready) return;
    scene::Cracks cracks;
    ready = scene::computeCracks(*sc, params, cracks, nullptr);
    release = cracks.release + params.release.delay;
  }
  double midFall() const { return release + 0.3; }

  FrameRequest request(double t, int threads) const {
    FrameRequest r;
    r.time = t;
    r.window = kWindow;
    r.threads = threads;
    return r;
  }
};

Bench& bench() {
  static Bench b;
  return b;
}

struct Outputs {
  std::vector<Image> images;
  FrameOutputs views;
  explicit Outputs(bool all) {
    const int n = all ? kOutputPassCount : 1;
    images.assign(std::size_t(n), Image(kWidth, kHeight, 4));
    for (int i = 0; i < n; ++i) views.pass[i] = ImageView::of(images[std::size_t(i)]);
  }
};

Status renderOnce(const EffectParams& p, double t, int threads, const Outputs& out) {
  const Bench& b = bench();
  if (!b.ready) return b.ready;
  return renderFrameOutputs(b.plates.inputs(), p, b.request(t, threads), out.views, nullptr);
}

// Arguments: threads, mode (0: Beauty, 1: all seven outputs, 2: Beauty with 180-degree motion
// blur of 5 samples, 3: a crack-phase Beauty frame, 4: a Beauty frame that repeats the one
// before, served from the copy kept of it). Modes 0-3 render two frames a frame apart in turn:
// a frame repeated would be served from the copy. Measured on the heavily loaded 2-core machine
// (process CPU time): mode 0 281 ms, mode 4 18.3 ms (the copy of a 1080p Beauty frame). Again
// with nothing else running (one run of the whole binary, wall / CPU): mode 0 99.8 / 190 ms,
// 1 177 / 308 ms, 2 672 / 1238 ms, 3 17.2 / 33.6 ms, 4 12.1 / 23.4 ms; one thread, mode 0,
// 129 ms.
void BM_EffectFrame(benchmark::State& state) {
  const Bench& b = bench();
  const int threads = int(state.range(0)), mode = int(state.range(1));
  EffectParams p = b.params;
  if (mode == 2) p.motionBlur.shutterDegrees = 180;
  const double t = mode == 3 ? 0.5 * (p.impacts[0].startTime + b.release) : b.midFall();
  const double times[2] = {t, mode == 4 ? t : t + 1.0 / 24};
  const Outputs out(mode == 1);
  for (double at : times) {  // simulation and caches warm
    if (skipped(state, renderOnce(p, at, threads, out))) return;
  }
  int i = 0;
  for (auto _ : state) {
    if (skipped(state, renderOnce(p, times[i++ % 2], threads, out))) break;
    benchmark::ClobberMemory();
  }
}

double processSeconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

template <class Fn>
double cpuSeconds(Fn fn) {
  const double start = processSeconds();
  fn();
  return processSeconds() - start;
}

// The stages of one Beauty frame mid-fall, as the fracture phase runs them, each timed by
// process CPU time (counters in ms). Argument: threads.
void BM_FrameStages(benchmark::State& state) {
  const Bench& b = bench();
  const int threads = int(state.range(0));
  const EffectInputs in = b.plates.inputs();
  const double t = b.midFall();
  if (skipped(state, renderOnce(b.params, t, threads, Outputs(false)))) return;
  std::shared_ptr<const scene::Scene> sc;
  std::shared_ptr<const Layers> textures;
  scene::Cracks cracks;
  Camera camera;
  std::vector<Fragment> fragments;
  if (skipped(state, scene::acquireScene(in, b.params, threads, sc)) ||
      skipped(state, scene::acquireTextures(*sc, in, threads, textures)) ||
      skipped(state, buildCamera(b.params.camera, kWidth, kHeight, sc->objectBounds, camera))) {
    return;
  }
  const Image* layerTextures[2] = {&textures->texture[0], &textures->texture[1]};
  if (skipped(state, buildFragments(sc->allCells(), camera, b.params.fragments, layerTextures, 1.0,
                                    fragments, 1))) {
    return;
  }
  LayerCracks layerCracks[2];
  if (skipped(state, scene::computeCracks(*sc, b.params, cracks, nullptr))) return;
  for (int l = 0; l < 2; ++l) layerCracks[l] = {&sc->layer[l].cells.graph, &cracks.timing[l]};
  ReleaseSchedule schedule;
  if (skipped(state, computeReleaseSchedule(fragments, layerCracks, camera, b.params.impacts,
                                            b.params.release, schedule))) {
    return;
  }
  auto timeline = acquireTimeline(fragments, schedule, b.params.sim);
  std::vector<Pose> poses;
  Image cracked[2], beauty(kWidth, kHeight, 4);
  RenderParams settings = b.params.render;  // after the fade: full darkness
  double sceneMs = 0, texturesMs = 0, posesMs = 0, prepareMs = 0, renderMs = 0;
  Status stage;  // the first failure of a timed stage
  for (auto _ : state) {
    sceneMs += cpuSeconds([&] {
      std::shared_ptr<const scene::Scene> again;
      scene::Cracks c;
      stage = scene::acquireScene(in, b.params, threads, again);
      if (stage) stage = scene::computeCracks(*again, b.params, c, nullptr);
    });
    if (skipped(state, stage)) break;
    texturesMs += cpuSeconds([&] {
      for (int l = 0; l < 2; ++l) {
        scene::crackedTexture(*sc, cracks, *textures, b.params.drawing, l, t, threads, cracked[l]);
      }
    });
    posesMs += cpuSeconds([&] { stage = timeline->posesAt(t, poses); });
    if (skipped(state, stage)) break;
    FractureScene frame;
    frame.camera = &camera;
    frame.fragments = &fragments;
    for (int l = 0; l < 2; ++l) frame.texture[l] = &cracked[l];
    // The clean background as the fracture phase gives it: the plate, the fill as its patch.
    frame.background = in.source;
    frame.backgroundPatch = &textures->background;
    std::shared_ptr<const FractureFrame> prepared;
    prepareMs +=
        cpuSeconds([&] { stage = prepareFractureFrame(frame, poses, settings, prepared); });
    if (skipped(state, stage)) break;
    renderMs += cpuSeconds([&] {
      stage = renderFractureFrame(*prepared, kWindow, 1.0, threads, ImageView::of(beauty));
    });
    if (skipped(state, stage)) break;
  }
  const double n = 1e-3 * double(state.iterations());
  state.counters["fragments"] = double(fragments.size());
  state.counters["sceneCpuMs"] = sceneMs / n;
  state.counters["texturesCpuMs"] = texturesMs / n;
  state.counters["posesCpuMs"] = posesMs / n;
  state.counters["prepareCpuMs"] = prepareMs / n;
  state.counters["renderCpuMs"] = renderMs / n;
}

// The plug-in hashes every input's content per frame for its outputs cache. Argument: threads.
void BM_HashInputs(benchmark::State& state) {
  const EffectInputs in = bench().plates.inputs();
  for (auto _ : state) benchmark::DoNotOptimize(hashInputs(in, int(state.range(0))));
}

// The layers of the bench's plates with their textures (front, back with its fill, clean
// background), as the first fracture frame of a process builds them. Argument: threads.
void BM_LayerTextures(benchmark::State& state) {
  const Bench& b = bench();
  LayerInputs in;
  in.plate = &b.plates.plate;
  in.frontMatte = &b.plates.front;
  in.backMatte = &b.plates.back;
  in.threads = int(state.range(0));
  for (auto _ : state) {
    Layers layers;
    if (skipped(state, buildLayers(in, layers))) break;
    benchmark::DoNotOptimize(layers.background.pixels.data());
  }
}

// The first fracture frame of a fresh process (every cache purged: the scene, the textures, the
// fragments and the simulation, which runs on a thread of its own while the rest of the frame is
// built beside it). Argument: threads. Measured on the 2-core machine under chrt -f (so as good
// as quiet; 3 repetitions, medians): 1 thread 504 ms; 2 threads 316 ms of wall time, 479 ms of
// CPU time. Again with nothing else running (one run, no chrt): 1 thread 934 ms; 2 threads
// 543 ms of wall time, 957 ms of CPU time (this machine's speed wanders by half within an hour).
void BM_ColdFractureFrame(benchmark::State& state) {
  const Bench& b = bench();
  const int threads = int(state.range(0));
  const Outputs out(false);
  for (auto _ : state) {
    purgeCaches();
    if (skipped(state, renderOnce(b.params, b.midFall(), threads, out))) break;
    benchmark::ClobberMemory();
  }
}

// The clean background's fill of the bench's hole (its back half's ellipse) at 1920x1080, as
// the layers call it (over the hole's box), on the bench's plate (a gradient: the fill keeps the
// row fill) and on a brick wall (the texture fill copies along the bricks' step). Arguments:
// threads, plate (0: gradient, 1: bricks), fill (0: the row fill alone, 1: the background fill).
// Measured on the loaded 2-core machine (load 16), process CPU time, median of 5, one thread:
// gradient 3.7 ms row fill, 4.5 ms background fill (the row error that finds no texture);
// bricks 3.9 ms row fill, 55 ms background fill (the step search about 40% of it, the copy 20%).
struct FillPlates {
  Image weight, gradient, bricks;
  FillPlates() {
    const Image& back = bench().plates.back;
    weight = Image(kWidth, kHeight, 1, 1.0f);
    bricks = Image(kWidth, kHeight, 4);
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        if (back.at(x, y)[0] > 0.0f) weight.at(x, y)[0] = 0.0f;
        const int row = y / 59, across = (x + (row % 2) * 65) % 130;
        const bool mortar = y % 59 < 8 || across < 8;
        const float c[4] = {mortar ? 0.7f : 0.45f, mortar ? 0.66f : 0.12f, mortar ? 0.6f : 0.07f,
                            1.0f};
        std::copy(c, c + 4, bricks.at(x, y));
      }
    }
    gradient = bench().plates.plate;
  }
};

void BM_BackgroundFill(benchmark::State& state) {
  static const FillPlates plates;
  const int threads = int(state.range(0));
  const Image& plate = state.range(1) == 0 ? plates.gradient : plates.bricks;
  const PixelRect roi = detail::unknownBox(plates.weight, threads);
  for (auto _ : state) {
    Image filled;
    if (state.range(2) == 0) {
      detail::rowFill(filled, plate, plates.weight, roi, threads);
    } else {
      detail::backgroundFill(filled, plate, plates.weight, roi, threads);
    }
    benchmark::DoNotOptimize(filled.pixels.data());
  }
}

// All seven outputs at once against Beauty alone, alternately in each iteration, by process
// CPU time. Argument: threads. Measured on the loaded 2-core machine, in rounds alternating with
// the build before it: 1.62-2.27x Beauty (4 rounds) with the Crack Matte shaded in the main
// pass, 2.23-2.74x when it was a render of its own. Again with nothing else running: all seven
// 177 ms against Beauty's 99.8 ms of wall time in BM_EffectFrame (1.78x), 308 against 190 ms of
// CPU time (1.62x).
void BM_AllOutputsCost(benchmark::State& state) {
  const Bench& b = bench();
  const int threads = int(state.range(0));
  const Outputs beauty(false), all(true);
  if (skipped(state, renderOnce(b.params, b.midFall(), threads, beauty))) return;
  double one = 0, seven = 0;
  Status rendered;
  for (auto _ : state) {
    one += cpuSeconds([&] { rendered = renderOnce(b.params, b.midFall(), threads, beauty); });
    if (skipped(state, rendered)) break;
    seven += cpuSeconds([&] { rendered = renderOnce(b.params, b.midFall(), threads, all); });
    if (skipped(state, rendered)) break;
  }
  const double n = double(state.iterations());
  state.counters["beautyCpuMs"] = 1e3 * one / n;
  state.counters["allOutputsCpuMs"] = 1e3 * seven / n;
  state.counters["allOutputsRatio"] = seven / one;
}

BENCHMARK(BM_EffectFrame)
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Args({2, 2})
    ->Args({2, 3})
    ->Args({2, 4})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_FrameStages)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_HashInputs)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LayerTextures)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ColdFractureFrame)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_BackgroundFill)
    ->ArgsProduct({{1, 2}, {0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_AllOutputsCost)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace crackfx
