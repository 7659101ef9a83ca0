// How many CPUs this process may run on: what a farm node, a container or a scheduler gives it,
// not how many the machine has. The default thread count of every part of the host.
#pragma once

#include <string>

namespace crackfx::io {

struct CpuLimit {
  int cpus = 1;        // at least 1
  std::string reason;  // what set it: "its CPU affinity", "its cgroup's CPU quota",
                       // "$SLURM_CPUS_PER_TASK"
};

// The fewest of: the CPUs in this process's affinity mask (taskset, a cpuset cgroup, Slurm's
// task binding), its cgroup's CPU quota rounded up (cpu.max, or cpu.cfs_quota_us), and
// $SLURM_CPUS_PER_TASK when set (a Slurm job's own CPUs, which a node that does not bind
// tasks leaves unenforced). Read once; thread-safe.
const CpuLimit& usableCpus();

}  // namespace crackfx::io
