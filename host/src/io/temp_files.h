// Temporary output files that must not survive a failure: a render writes each frame to a
// temporary file beside its final name and renames it when complete. If the process is
// interrupted (SIGINT, SIGTERM, SIGHUP), the handler removes every registered temporary file,
// says so on stderr, and the process ends by that signal at once (a farm node's preemption); a
// process killed outright (SIGKILL, a dead node) leaves its file, and the next render into the
// folder removes it (removeDeadTempFiles).
//
// A temporary file is named after its writer: ".NAME.tmp-PID-START@HOST", START being the
// process's start time (clock ticks after boot, /proc/PID/stat). The host name makes the rule safe
// on a folder that several machines share (a PID says nothing about another host's processes,
// so their files are left alone); the start time makes it safe against PID reuse (a new process
// with the old PID does not keep a dead one's file, and no file is taken for a live process's).
#pragma once

#include <string>
#include <vector>

namespace crackfx::io {

// Installs the signal handlers once; later calls do nothing.
void installTempFileCleanup();
// What the handlers' line says a stop leaves, after "crackfx: stopped by SIGTERM; " (by default
// "the frame in progress was not written (frames already written are complete)"). `note` must
// live as long as the process.
void setStopNote(const char* note);

// Registers a temporary file; returns a slot for unregisterTempFile, or -1 when all slots are
// taken (the file is then still written, but not removed on a signal).
int registerTempFile(const std::string& path);
void unregisterTempFile(int slot);

// The temporary file this process writes `path` through: ".NAME.tmp-PID-START@HOST" in the
// same folder.
std::string tempPathFor(const std::string& path);

// Who wrote a temporary file, read from its name.
struct TempFileOwner {
  std::string host;
  long pid = 0;
  unsigned long long start = 0;  // clock ticks after boot
};
// False when `name` (a file name, no folder) is not a temporary file of tempPathFor's form.
bool parseTempFileName(const std::string& name, TempFileOwner* owner);

// Whether the process that wrote a temporary file still runs. Processes of other hosts are
// taken to run (nothing here can tell); on this host, a process runs when its PID exists with
// the same start time, or exists and cannot be inspected (another user's, /proc hidden).
bool tempFileOwnerRuns(const TempFileOwner& owner);

// Removes the temporary files in `folder` whose writer no longer runs (on this host); `removed`
// gets their names. Files of live processes, of other hosts, and every other file stay.
void removeDeadTempFiles(const std::string& folder, std::vector<std::string>* removed);

}  // namespace crackfx::io
