// The simulation's collision detection on several threads gives the bits of one: in one process
// and in another, on a pile of compound pieces and convex ones, whose hull-hull and ground calls
// (a compound's parts' too) go to the threads once they have their manifolds.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "sim_threads_run.h"
#include "simulation/sim_shapes.h"

namespace crackfx {
namespace {

using fixtures::ThreadedRun;

// The record's hash as sim_threads_child prints it on `threads` threads (0 when it did not).
std::uint64_t childRecordHash(int threads) {
  const std::string command =
      std::string(CRACKFX_SIM_THREADS_CHILD) + " " + std::to_string(threads) + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return 0;
  unsigned long long hash = 0;
  char line[256];
  while (std::fgets(line, sizeof line, pipe)) std::sscanf(line, "RECORD %llx", &hash);
  ::pclose(pipe);
  return hash;
}

int compoundCount(const SimSetup& setup) {
  int compounds = 0;
  for (const SimSetup::Body& b : setup.bodies) {
    const BodyGeometry g = bodyGeometry(b.points, b.face, setup.params.shape, 0.0);
    compounds += g.parts.size() > 1 ? 1 : 0;
  }
  return compounds;
}

const ThreadedRun& oneThread() {
  static const ThreadedRun run(fixtures::pileSetup(), 1);
  return run;
}

TEST(SimulationThreads, ThePileHasCompoundPiecesAndComesToRest) {
  EXPECT_EQ(compoundCount(oneThread().setup), 8);  // the two rings and the six Ls
  EXPECT_TRUE(oneThread().record.finished);
  EXPECT_FALSE(oneThread().record.capped);
  EXPECT_EQ(oneThread().callsOnThreads, 0u) << "one thread keeps every call on the caller";
}

TEST(SimulationThreads, TwoThreadsGiveTheRecordOfOneBitForBit) {
  const ThreadedRun run(fixtures::pileSetup(), 2);
  // Contact work, the compounds' parts' too, went to the threads: the comparison says something.
  EXPECT_GT(run.callsOnThreads, 10000u);
  EXPECT_GT(run.partCallsOnThreads, 1000u);
  EXPECT_EQ(run.record.endStep, oneThread().record.endStep);
  EXPECT_EQ(run.record.freezeStep, oneThread().record.freezeStep);
  EXPECT_TRUE(run.bytes() == oneThread().bytes());
}

// A shot asks frame by frame: 10 steps at a time at 24 fps, each advance its own walks and
// hand-offs to the threads. Those too give the record of one advance on one thread.
TEST(SimulationThreads, AFramesStepsAtATimeOnTwoThreadsGiveTheRecordOfOne) {
  const ThreadedRun run(fixtures::pileSetup(), 2, 10);
  EXPECT_GT(run.callsOnThreads, 10000u);
  EXPECT_TRUE(run.bytes() == oneThread().bytes());
}

TEST(SimulationThreads, AnotherProcessOnTwoThreadsGivesTheRecordOfOneHere) {
  const std::uint64_t mine = oneThread().recordHash();
  EXPECT_EQ(childRecordHash(2), mine);
  EXPECT_EQ(childRecordHash(1), mine);
}

}  // namespace
}  // namespace crackfx
