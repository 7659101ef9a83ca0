// TBB task arenas of crackfx::core, one per concurrency, made once and shared by every caller:
// oneTBB 2021.8 keeps about 7 KB for each task_arena ever constructed (measured: a thousand
// renders of two threads grew the process by 28 MB), so arenas are never made per call.
// task_arena::execute may be called from several threads at once; they share the arena's
// slots (callers beyond them wait for one).
#pragma once

#include <tbb/task_arena.h>

namespace crackfx {

tbb::task_arena& sharedArena(int concurrency);

}  // namespace crackfx
