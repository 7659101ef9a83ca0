// A benchmark case that cannot run (a render refused, a scene that does not build) says why
// through the benchmark library and the run goes on to the next case: an abort() would end the
// program and cut off its JSON output, losing every other figure.
#pragma once

#include <benchmark/benchmark.h>

#include "crackfx/status.h"

namespace crackfx::bench {

// True, after marking the case skipped with the status's message, when `status` failed: return
// before the timing loop, break out of it inside.
inline bool skipped(benchmark::State& state, const Status& status) {
  if (status.ok()) return false;
  state.SkipWithError(status.message().c_str());
  return true;
}

}  // namespace crackfx::bench
