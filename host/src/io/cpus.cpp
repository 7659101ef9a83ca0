#include "io/cpus.h"

#include <sched.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

namespace crackfx::io {
namespace {

int affinityCpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) != 0) {
    return int(std::thread::hardware_concurrency());
  }
  return CPU_COUNT(&set);
}

std::string firstLine(const std::string& path) {
  std::ifstream file(path);
  std::string line;
  std::getline(file, line);
  return line;
}

// CPUs of a quota of `quota` microseconds per `period`; 0 for none.
int quotaCpus(double quota, double period) {
  if (!(quota > 0 && period > 0)) return 0;
  return int(std::ceil(quota / period - 1e-9));
}

// The tightest CPU quota of this process's cgroup and the groups above it; 0 for none.
int cgroupQuotaCpus() {
  std::ifstream self("/proc/self/cgroup");
  int cpus = 0;
  const auto tighter = [&](int limit) {
    if (limit > 0 && (cpus == 0 || limit < cpus)) cpus = limit;
  };
  for (std::string line; std::getline(self, line);) {
    const std::size_t a = line.find(':'), b = line.find(':', a + 1);
    if (a == std::string::npos || b == std::string::npos) continue;
    const std::string controllers = line.substr(a + 1, b - a - 1);
    std::string path = line.substr(b + 1);
    const bool unified = controllers.empty();
    const bool v1cpu = (',' + controllers + ',').find(",cpu,") != std::string::npos;
    if (!unified && !v1cpu) continue;
    const std::string root = unified ? "/sys/fs/cgroup" : "/sys/fs/cgroup/" + controllers;
    while (true) {  // the group, then each one above it
      const std::string folder = root + (path == "/" ? "" : path);
      if (unified) {
        std::istringstream max(firstLine(folder + "/cpu.max"));
        std::string quota;
        double period = 0;
        if (max >> quota >> period && quota != "max")
          tighter(quotaCpus(std::atof(quota.c_str()), period));
      } else {
        tighter(quotaCpus(std::atof(firstLine(folder + "/cpu.cfs_quota_us").c_str()),
                          std::atof(firstLine(folder + "/cpu.cfs_period_us").c_str())));
      }
      if (path.empty() || path == "/") break;
      const std::size_t slash = path.rfind('/');
      path = slash == 0 || slash == std::string::npos ? "/" : path.substr(0, slash);
    }
  }
  return cpus;
}

int slurmCpusPerTask() {
  const char* text = std::getenv("SLURM_CPUS_PER_TASK");
  if (text == nullptr || *text == '\0') return 0;
  char* end = nullptr;
  errno = 0;
  const long n = std::strtol(text, &end, 10);
  return *end == '\0' && errno == 0 && n > 0 && n < 1000000 ? int(n) : 0;
}

CpuLimit measure() {
  CpuLimit limit;
  limit.cpus = std::max(1, affinityCpus());
  limit.reason = "its CPU affinity";
  if (const int quota = cgroupQuotaCpus(); quota > 0 && quota < limit.cpus) {
    limit = {quota, "its cgroup's CPU quota"};
  }
  if (const int slurm = slurmCpusPerTask(); slurm > 0 && slurm < limit.cpus) {
    limit = {slurm, "$SLURM_CPUS_PER_TASK"};
  }
  return limit;
}

}  // namespace

const CpuLimit& usableCpus() {
  static const CpuLimit limit = measure();
  return limit;
}

}  // namespace crackfx::io
