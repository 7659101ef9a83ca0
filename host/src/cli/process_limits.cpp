#include "cli/process_limits.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdint>
#include <string>

#include "crackfx/memory_limit.h"

namespace crackfx::cli {
namespace {

constexpr std::uint64_t kMiB = 1024 * 1024;

std::string cpusText(int cpus) {
  return std::to_string(cpus) + (cpus == 1 ? " CPU" : " CPUs");
}

// Every thread reserves address space it may never touch (its stack, its malloc arena, TBB's
// and Embree's pools, however few threads --threads asks for): under an address-space limit
// (ulimit -v) only a little above what is used, a thread that cannot start aborts the process,
// crashes it or hangs it at exit. Measured on 2 CPUs: a 320x180 frame needs about 450 MiB, a
// 1920x1080 one 600 MiB; with OpenImageIO's module loaded (a PNG clip) a 320x180 frame hangs
// at exit at 830 MiB and renders at 980 MiB. Refused below this, at once and in words; the
// frame's own memory is checked by the effect against what the limit leaves.
Status checkAddressSpace(const ProcessNeeds& needs) {
  const std::uint64_t limit = resourceLimit(RLIMIT_AS);
  const std::uint64_t needed =
      (512 + 128 * std::uint64_t(needs.cpus) + (needs.imageModule ? 256 : 0)) * kMiB;
  if (limit >= needed) return Status::success();
  return Status::error(
      "the address-space limit (ulimit -v " + std::to_string(limit / 1024) +
      ", in KiB) is less than the " + std::to_string(needed / kMiB) + " MiB crackfx needs on " +
      cpusText(needs.cpus) + (needs.imageModule ? " with OpenImageIO's libraries" : "") +
      " before a frame's own memory (threads reserve address space they do not use); raise it "
      "(ulimit -v " +
      std::to_string(
          std::max<std::uint64_t>(needed / 1024, 1048576 + (needs.imageModule ? 262144 : 0))) +
      " renders a 1920x1080 frame), or limit the memory used instead, with a cgroup (Slurm's "
      "--mem) or CRACKFX_MEMORY_LIMIT");
}

// The data-size limit (ulimit -d) counts every private mapping the process writes: each
// thread's stack, the malloc arenas, the libraries' data, and the frame's images. Below what a
// render takes, a thread that cannot start aborts the process (std::system_error), and a frame
// that just fits leaves the ray tracer's pool waiting at exit for a thread that never came, for
// ever. Measured on 2 CPUs (1 CPU: some 50 MiB less): a 320x180 frame hangs below about
// 210 MiB, a 1920x1080 one below about 450 MiB; asked: 192 MiB, 32 MiB a CPU and 128 bytes a
// pixel of the frame.
Status checkDataSize(const ProcessNeeds& needs) {
  const int cpus = needs.cpus, width = needs.frameWidth, height = needs.frameHeight;
  const std::uint64_t limit = resourceLimit(RLIMIT_DATA);
  const std::uint64_t pixels =
      std::uint64_t(std::max(width, 0)) * std::uint64_t(std::max(height, 0));
  const std::uint64_t needed = (192 + 32 * std::uint64_t(cpus)) * kMiB + 128 * pixels;
  if (limit >= needed) return Status::success();
  const std::string frame =
      pixels == 0 ? " before a frame's own memory"
                  : " for a " + std::to_string(width) + "x" + std::to_string(height) + " frame";
  const std::uint64_t neededKiB = (needed + 1023) / 1024;
  return Status::error(
      "the data-size limit (ulimit -d " + std::to_string(limit / 1024) +
      ", in KiB) is less than the " + std::to_string((needed + kMiB - 1) / kMiB) +
      " MiB crackfx needs on " + cpusText(cpus) + frame +
      " (each thread's stack and heap count); raise it (ulimit -d " +
      std::to_string(pixels == 0 ? std::max<std::uint64_t>(neededKiB, 1048576) : neededKiB) +
      (pixels == 0 ? " renders a 1920x1080 frame" : "") +
      "), or limit the memory with a cgroup (Slurm's --mem) or CRACKFX_MEMORY_LIMIT instead");
}

}  // namespace

Status checkProcessLimits(const ProcessNeeds& needs) {
  Status status = checkAddressSpace(needs);
  return status.ok() ? checkDataSize(needs) : status;
}

}  // namespace crackfx::cli
