// The other process of test_sim_threads: runs the pile of compound and convex pieces to rest on
// the number of threads given and prints the hash of its encoded record, "RECORD <16 hex digits>".
#include <cstdio>
#include <cstdlib>

#include "sim_threads_run.h"

int main(int argc, char** argv) {
  const int threads = argc > 1 ? std::atoi(argv[1]) : 1;
  if (threads < 1) {
    std::fprintf(stderr, "usage: sim_threads_child THREADS (a count of 1 or more)\n");
    return 2;
  }
  const crackfx::fixtures::ThreadedRun run(crackfx::fixtures::pileSetup(), threads);
  std::printf("RECORD %016llx\n", static_cast<unsigned long long>(run.recordHash()));
  return 0;
}
