// How much memory this process may use, and the refusal of an image too big for it. A size that
// comes from outside (a file's header, an OFX host's image bounds) is checked with
// checkImageSize before anything of that size is allocated: a few-KB file whose header declares
// 60000 x 60000 pixels gets a message naming its size and the memory it needs, not bad_alloc.
#pragma once

#include <cstdint>
#include <string>

#include "crackfx/status.h"

namespace crackfx {

// The most pixels an image may have: pixel counts are plain ints in places.
constexpr std::int64_t kMaxImagePixels = 2147483647;

// Bytes this process may allocate: the least of the machine's physical memory, what the
// address-space limit (ulimit -v) leaves of it beyond what is mapped already, the data size
// limit (ulimit -d), the memory limit of the process's cgroup or one above it (v2 memory.max,
// v1 memory.limit_in_bytes), and CRACKFX_MEMORY_LIMIT when it is set (bytes, or a number with
// K, M, G or T: "8G").
std::uint64_t usableMemoryBytes();

// The soft limit of a resource (RLIMIT_AS for ulimit -v, RLIMIT_DATA for ulimit -d) in bytes;
// UINT64_MAX when there is none.
std::uint64_t resourceLimit(int resource);

// "53.6 GiB", "512 MiB": for messages.
std::string memoryText(double bytes);

// An image of `width` x `height` pixels that takes `bytesPerPixel` bytes a pixel to make: fails,
// naming `what`, the size and the memory needed, when a side is not positive, the pixel count is
// over kMaxImagePixels, or the memory is over usableMemoryBytes().
Status checkImageSize(const std::string& what, std::int64_t width, std::int64_t height,
                      double bytesPerPixel);

}  // namespace crackfx
