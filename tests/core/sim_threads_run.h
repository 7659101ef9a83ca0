// The run test_sim_threads compares across thread counts and processes (sim_threads_child is the
// other process): a pile of compound and convex pieces, simulated to rest as a timeline does it.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "crackfx/key.h"
#include "sim_fixtures.h"
#include "simulation/sim_internal.h"

namespace crackfx::fixtures {

// 14 concave pieces (compounds of convex parts) beside 120 convex ones, a 0.3 m object.
inline FallingScene pileScene() {
  return sceneOfCells(concaveAndVoronoiCells(12, 10), 0.3);
}

inline SimSetup pileSetup() {
  const FallingScene s = pileScene();
  SimSetup setup;
  for (const Fragment& f : s.fragments) setup.bodies.push_back(simBody(f));
  setup.schedule = s.schedule;
  setup.params = defaultSimParams();
  return setup;
}

struct ThreadedRun {
  SimSetup setup;
  SimRecord record;
  std::uint64_t callsOnThreads = 0, partCallsOnThreads = 0;

  // In advances of `stepsPerAdvance` steps, as a timeline asks frame by frame (0: one advance to
  // rest).
  ThreadedRun(SimSetup s, int threads, std::int64_t stepsPerAdvance = 0) : setup(std::move(s)) {
    simFrame(setup, record.origin, record.scale);
    releaseSteps(setup.schedule, record.t0, record.releaseStep);
    record.freezeStep.assign(setup.bodies.size(), -1);
    record.samples.assign(setup.bodies.size(), {});
    SimRun run(setup, record);
    if (stepsPerAdvance <= 0) run.advanceTo(std::numeric_limits<std::int64_t>::max(), threads);
    while (!record.finished) run.advanceTo(record.endStep + stepsPerAdvance, threads);
    callsOnThreads = run.callsOnThreads();
    partCallsOnThreads = run.partCallsOnThreads();
  }

  std::vector<unsigned char> bytes() const { return encodeRecord(record, simKey(setup)); }

  std::uint64_t recordHash() const {
    const std::vector<unsigned char> b = bytes();
    KeyBuilder hash;
    hash.addBytes(b.data(), b.size());
    return hash.value();
  }
};

}  // namespace crackfx::fixtures
