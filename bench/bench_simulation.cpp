// The simulation of ~300 fragments of a 1080p object (a 0.3 m cup and a 6 m house) falling onto
// the ground: a cold run from the release to t = 5 s without a cache file, the same run to rest
// writing the cache file, and a fresh process's path that reads the file instead; and the house
// run to rest in 300, 2000 and 5000 pieces (a count over kMaxFragments is skipped, with why).
// Measured on the 2-core machine (2 x 2.6 GHz, load average 9-11, --benchmark_min_time=0.05, one
// iteration each; CPU time): the house in 300 pieces to t = 5 s 0.96 s, to rest (3.6 s of effect
// time) 0.96 s; in 2000 pieces to rest 17.8 s (70 s of wall time on that load). Again under a
// load of 16-20: to rest in 300 pieces 1.06 s, in 2000 18.8 s, in 5000 83.7 s (757 s of wall
// time): 2.5 times the pieces, 4.5 times the time. A piece of one convex part collides as a bare
// hull, not a one-child compound: the house in 300 pieces to t = 5 s fell from 1.21-1.29 s to
// 1.02-1.11 s of CPU time (-15%; four interleaved rounds each, load average 6.7).
// Collision detection on two threads (the last argument; the same bits), timed at real-time
// priority (chrt -f 1) on the same machine under a load of 13 to 19, which leaves the process
// both cores: the house in 300 pieces to t = 5 s 1.41-1.54 s -> 0.91-0.96 s of wall time for
// the same CPU time (1.34-1.42 s -> 1.34-1.41 s user; three interleaved rounds each); in 2000
// pieces to rest 24.2 s -> 17.0 s of wall time (22.8 s -> 23.3 s of CPU time). What stays on
// one thread: Bullet's solver, the walk over the pairs (a compound's parts, first contacts)
// and the broadphase. Again with nothing else running (one run of the whole binary): the house
// in 300 pieces to t = 5 s 1.95 s on one thread, 1.28 s on two; to rest in 300 pieces 1.86 s /
// 1.05 s, in 2000 20.1 s / 16.2 s, in 5000 96.6 s / 73.1 s.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "../tests/core/sim_fixtures.h"
#include "bench_status.h"
#include "sim_store.h"
#include "simulation/sim_internal.h"

namespace crackfx {
namespace {

using bench::skipped;

using Scene = fixtures::FallingScene;

// 20 x 15 Voronoi-like cells over a 600 x 700 px object, all released at t = 1.05 s.
Scene makeScene(double objectHeight) {
  return fixtures::fallingScene(20, 15, objectHeight);
}

void coldRun(benchmark::State& state, const Scene& s, double t, int threads = 1) {
  std::vector<Pose> poses;
  for (auto _ : state) {
    purgeSimulationCache();
    auto timeline = acquireTimeline(s.fragments, s.schedule, defaultSimParams());
    if (skipped(state, timeline->posesAt(t, poses, nullptr, threads))) break;
    benchmark::DoNotOptimize(poses.data());
    state.counters["restTime"] = timeline->restTime();
  }
  state.counters["pieces"] = double(s.fragments.size());
}

void coldRun(benchmark::State& state, double objectHeight, double t, int threads = 1) {
  coldRun(state, makeScene(objectHeight), t, threads);
}

void BM_CupColdTo5s(benchmark::State& state) {
  coldRun(state, 0.3, 5.0);
}
// Argument: threads for the collision detection (the poses are the same bits for any count).
void BM_HouseColdTo5s(benchmark::State& state) {
  coldRun(state, 6.0, 5.0, int(state.range(0)));
}
void BM_CupColdToRest(benchmark::State& state) {
  coldRun(state, 0.3, 60.0);
}

// A 6 m house of cols x rows cells run to rest: what a shot of that many pieces simulates
// before its first fracture frame. Arguments: cells across, cells down, threads.
void BM_HouseColdToRestByPieces(benchmark::State& state) {
  const int cells = int(state.range(0) * state.range(1));
  const Scene s = fixtures::fallingScene(int(state.range(0)), int(state.range(1)), 6.0);
  if (int(s.fragments.size()) != cells) {
    const std::string why = std::to_string(cells) + " cells gave " +
                            std::to_string(s.fragments.size()) + " pieces: more than " +
                            std::to_string(kMaxFragments) + " are refused (kMaxFragments)";
    state.SkipWithError(why.c_str());
    return;
  }
  coldRun(state, s, 60.0, int(state.range(2)));
}

std::string scratchDirectory() {
  return (std::filesystem::temp_directory_path() / "crackfx-bench-simcache").string();
}

// A run with a cache folder: simulates to rest and writes the file (removed first each time).
void BM_CupColdWritingCacheFile(benchmark::State& state) {
  const Scene s = makeScene(0.3);
  const auto store = ofx::folderStore(scratchDirectory());
  std::vector<Pose> poses;
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove_all(scratchDirectory());
    purgeSimulationCache();
    state.ResumeTiming();
    acquireTimeline(s.fragments, s.schedule, defaultSimParams(), store)->posesAt(5.0, poses);
  }
}

// What a fresh process does when the file exists: key, read, check, pose.
void BM_CupFromCacheFile(benchmark::State& state) {
  const Scene s = makeScene(0.3);
  const auto store = ofx::folderStore(scratchDirectory());
  std::vector<Pose> poses;
  std::filesystem::remove_all(scratchDirectory());
  purgeSimulationCache();
  acquireTimeline(s.fragments, s.schedule, defaultSimParams(), store)->posesAt(5.0, poses);
  const std::uint64_t runs = simRunsStarted();
  for (auto _ : state) {
    purgeSimulationCache();
    acquireTimeline(s.fragments, s.schedule, defaultSimParams(), store)->posesAt(5.0, poses);
    benchmark::DoNotOptimize(poses.data());
  }
  if (simRunsStarted() != runs) state.SkipWithError("the cache file was not used");
  const auto file =
      std::filesystem::path(scratchDirectory()) /
      cacheFileName(acquireTimeline(s.fragments, s.schedule, defaultSimParams(), store)->key());
  state.counters["fileBytes"] = double(std::filesystem::file_size(file));
}

// A frame from the memory cache (a sequence render after the first frame).
void BM_CupPosesFromMemory(benchmark::State& state) {
  const Scene s = makeScene(0.3);
  auto timeline = acquireTimeline(s.fragments, s.schedule, defaultSimParams());
  std::vector<Pose> poses;
  timeline->posesAt(5.0, poses);
  double t = 1.0;
  for (auto _ : state) {
    timeline->posesAt(t, poses);
    t = t < 5.0 ? t + 1.0 / 24.0 : 1.0;
    benchmark::DoNotOptimize(poses.data());
  }
}

BENCHMARK(BM_CupColdTo5s)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_HouseColdTo5s)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CupColdToRest)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_HouseColdToRestByPieces)
    ->Args({20, 15, 1})
    ->Args({20, 15, 2})
    ->Args({50, 40, 1})
    ->Args({50, 40, 2})
    ->Args({100, 50, 1})
    ->Args({100, 50, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_CupColdWritingCacheFile)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CupFromCacheFile)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CupPosesFromMemory)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace crackfx
