// The simulation of ~300 fragments of a 1080p object (a 0.3 m cup and a 6 m house) falling onto
// the ground: a cold run from the release to t = 5 s without a cache file, the same run to rest
// writing the cache file, and a fresh process's path that reads the file instead.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "../tests/core/sim_fixtures.h"
#include "sim_internal.h"
#include "sim_store.h"

namespace crackfx {
namespace {

using Scene = fixtures::FallingScene;

// 20 x 15 Voronoi-like cells over a 600 x 700 px object, all released at t = 1.05 s.
Scene makeScene(double objectHeight) {
  return fixtures::fallingScene(20, 15, objectHeight);
}

void coldRun(benchmark::State& state, double objectHeight, double t) {
  const Scene s = makeScene(objectHeight);
  std::vector<Pose> poses;
  for (auto _ : state) {
    purgeSimulationCache();
    auto timeline = acquireTimeline(s.fragments, s.schedule, defaultSimParams());
    timeline->posesAt(t, poses);
    benchmark::DoNotOptimize(poses.data());
    state.counters["restTime"] = timeline->restTime();
  }
}

void BM_CupColdTo5s(benchmark::State& state) {
  coldRun(state, 0.3, 5.0);
}
void BM_HouseColdTo5s(benchmark::State& state) {
  coldRun(state, 6.0, 5.0);
}
void BM_CupColdToRest(benchmark::State& state) {
  coldRun(state, 0.3, 60.0);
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
BENCHMARK(BM_HouseColdTo5s)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CupColdToRest)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CupColdWritingCacheFile)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CupFromCacheFile)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CupPosesFromMemory)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace crackfx
