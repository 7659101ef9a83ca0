// The program's operator new: large blocks (whole images) are backed by transparent huge pages.
// A 1080p frame allocates some twenty float images of up to 33 MB; filled 4 KiB page by page,
// the page faults and their zeroing cost more than the effect's own work (the measured frame
// spends a third of its time in the kernel). With THP in "madvise" mode (Debian's default) a
// block is only given huge pages when asked for them, before its first touch. Everything else
// is the standard behaviour: memory comes from malloc and goes back with free (the deletes are
// defined here too, so that a checker such as AddressSanitizer sees matching pairs), and
// failures call the new-handler or throw std::bad_alloc. It lives in the
// executable, so it serves every allocation of the process, the loaded plug-ins' included.
//
// For the same reason freed blocks stay with malloc for the next ones: by default each block of
// more than 128 KiB to 32 MiB is a mapping of its own, returned to the kernel when freed, so the
// next image of that size is faulted and zeroed again (measured: a third of the system time of
// a 1080p frame).
#include <malloc.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::size_t kLargeBlock = kHugePage;  // a smaller block holds no whole huge page

void adviseHugePages(void* block, std::size_t size) {
  const auto begin = reinterpret_cast<std::uintptr_t>(block);
  const std::uintptr_t first = (begin + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t last = (begin + size) & ~(kHugePage - 1);
  // Advice only: when the kernel has no huge pages the block keeps small ones.
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

// Before main(): every block from the heap, which keeps up to 1 GiB of freed memory.
const bool kHeapTuned = [] {
  ::mallopt(M_MMAP_MAX, 0);
  ::mallopt(M_TRIM_THRESHOLD, 1 << 30);
  return true;
}();

}  // namespace

void* operator new(std::size_t size) {
  if (size == 0) size = 1;
  for (;;) {
    if (void* block = std::malloc(size)) {
      if (size >= kLargeBlock) adviseHugePages(block, size);
      return block;
    }
    std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

void* operator new[](std::size_t size) {
  return ::operator new(size);
}

void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return ::operator new(size);
  } catch (...) {
    return nullptr;
  }
}

void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return ::operator new(size, std::nothrow);
}

void operator delete(void* block) noexcept {
  std::free(block);
}

void operator delete[](void* block) noexcept {
  std::free(block);
}

void operator delete(void* block, std::size_t) noexcept {
  std::free(block);
}

void operator delete[](void* block, std::size_t) noexcept {
  std::free(block);
}

void operator delete(void* block, const std::nothrow_t&) noexcept {
  std::free(block);
}

void operator delete[](void* block, const std::nothrow_t&) noexcept {
  std::free(block);
}
