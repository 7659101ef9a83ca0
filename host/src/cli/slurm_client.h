// The Slurm commands the farm command runs (sbatch, squeue), as child processes: no library, so
// any Slurm version whose tools take these options works, and SLURM_CONF and the rest of the
// environment reach them unchanged.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "crackfx/status.h"

namespace crackfx::cli {

// Runs `argv` (argv[0] looked up on the PATH), waits for it and returns its exit status (127:
// could not be started); `output` gets what it printed on stdout and stderr.
int runProgram(const std::vector<std::string>& argv, std::string* output);

// sbatch --parsable OPTIONS SCRIPT: the new job's id.
Status submitJob(const std::vector<std::string>& options, const std::string& script,
                 std::string* jobId);

// Array task indices of the jobs named `name` that are still pending or running (a job that is
// not an array counts as index -1). Fails when squeue cannot be asked.
Status queuedTasks(const std::string& name, std::set<int>* indices);

// Waits until none of `jobIds` is pending or running any more (polling squeue).
Status waitForJobs(const std::vector<std::string>& jobIds);

}  // namespace crackfx::cli
