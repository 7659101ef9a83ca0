// Threading for crackfx::core. Work is split into items whose outputs are disjoint, so results
// never depend on the number of threads or on scheduling.
#pragma once

#include <functional>

namespace crackfx {

// Runs fn(i) for every i in [0, count) on at most `threads` threads (1: the calling thread only).
void parallelFor(int count, int threads, const std::function<void(int)>& fn);

}  // namespace crackfx
