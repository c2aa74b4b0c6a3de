#include "LargePages.h"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <memory>

namespace blast::cli {

void preferLargePages() {
#if defined(__GLIBC__) && defined(MADV_HUGEPAGE) && !defined(__SANITIZE_ADDRESS__) // ASan has its own heap
  // Reserve 512 MiB of heap at once and advise it; memory never touched costs no RAM. brk makes a
  // new, unadvised mapping for any growth past it, so a larger run pays 4 KiB faults beyond that.
  constexpr int kReserve = 512 << 20;
  constexpr int kBlock = 1 << 20;
  // Blocks below 32 MiB from the heap, not an mmap each (which the advice would not cover); the
  // heap not trimmed back below twice the reserve, so the reserve stays (free is trimmed past that).
  (void)mallopt(M_MMAP_THRESHOLD, 32 << 20);
  (void)mallopt(M_TRIM_THRESHOLD, 2 * kReserve);
  (void)mallopt(M_TOP_PAD, kReserve);
  auto grow = std::make_unique_for_overwrite<char[]>(kBlock); // operator new: the C heap grows
  (void)mallopt(M_TOP_PAD, 1 << 20);
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto start = reinterpret_cast<std::uintptr_t>(grow.get()) & ~(page - 1);
  const auto end = reinterpret_cast<std::uintptr_t>(sbrk(0));
  if (end > start) {
    // NOLINTNEXTLINE(performance-no-int-to-ptr): madvise takes the page-aligned start as an address
    (void)madvise(reinterpret_cast<void *>(start), end - start, MADV_HUGEPAGE);
  }
#endif
}

} // namespace blast::cli
