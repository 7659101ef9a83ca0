// A process of its own for test_sim_store: the poses at t = 3 s of the falling scene, through
// the plug-in's folder store in FOLDER (none without an argument). Prints
// "POSEHASH <16 hex digits> RUNS <simulations started>".
#include <cstdio>
#include <string>

#include "crackfx/key.h"
#include "sim_fixtures.h"
#include "sim_store.h"
#include "simulation/sim_internal.h"

int main(int argc, char** argv) {
  using namespace crackfx;
  const fixtures::FallingScene scene = fixtures::fallingScene(6, 5, 0.3);
  const std::uint64_t before = simRunsStarted();
  std::vector<Pose> poses;
  const Status s = acquireTimeline(scene.fragments, scene.schedule, defaultSimParams(),
                                   ofx::folderStore(argc > 1 ? argv[1] : ""))
                       ->posesAt(3.0, poses);
  if (!s) {
    std::fprintf(stderr, "%s\n", s.message().c_str());
    return 1;
  }
  KeyBuilder hash;
  hash.addBytes(poses.data(), poses.size() * sizeof(Pose));
  std::printf("POSEHASH %016llx RUNS %d\n", static_cast<unsigned long long>(hash.value()),
              int(simRunsStarted() - before));
  return 0;
}
