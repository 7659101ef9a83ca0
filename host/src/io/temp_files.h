// Temporary output files that must not survive a failure: a render writes each frame to a
// temporary file beside its final name and renames it when complete. If the process is
// interrupted (SIGINT, SIGTERM, SIGHUP), the handler removes every registered temporary file,
// says so on stderr, and the process ends by that signal at once (a farm node's preemption).
#pragma once

#include <string>

namespace crackfx::io {

// Installs the signal handlers once; later calls do nothing.
void installTempFileCleanup();

// Registers a temporary file; returns a slot for unregisterTempFile, or -1 when all slots are
// taken (the file is then still written, but not removed on a signal).
int registerTempFile(const std::string& path);
void unregisterTempFile(int slot);

}  // namespace crackfx::io
