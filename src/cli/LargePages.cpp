#include "LargePages.h"

#include <malloc.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <new>
#include <string>

namespace blast::cli {
namespace {
std::string firstLine(const char *path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

// Only where it helps and costs nothing: THP given on request ("[madvise]"; with "[always]" the
// kernel does it anyway), no limit on the address space or data size that the reserve would count
// against, no strict overcommit that would charge it, and not switched off by the user.
[[maybe_unused]] bool worthIt() { // unused where the heap is not ours to advise (ASan)
  const char *off = std::getenv("BLASTFDEM_NO_LARGE_PAGES");
  if (off != nullptr && *off != '\0' && std::string(off) != "0") {
    return false;
  }
  if (firstLine("/sys/kernel/mm/transparent_hugepage/enabled").find("[madvise]") == std::string::npos) {
    return false;
  }
  if (firstLine("/proc/sys/vm/overcommit_memory") == "2") {
    return false;
  }
  for (const int resource : {RLIMIT_AS, RLIMIT_DATA}) {
    rlimit limit{};
    if (getrlimit(resource, &limit) != 0 || limit.rlim_cur != RLIM_INFINITY) {
      return false;
    }
  }
  return true;
}
} // namespace

void preferLargePages() {
#if defined(__GLIBC__) && defined(MADV_HUGEPAGE) && !defined(__SANITIZE_ADDRESS__) // ASan has its own heap
  if (!worthIt()) {
    return;
  }
  // Reserve 512 MiB of heap at once and advise it; memory never touched costs no RAM. brk makes a
  // new, unadvised mapping for any growth past it, so a larger run pays 4 KiB faults beyond that.
  constexpr int kReserve = 512 << 20;
  constexpr int kBlock = 1 << 20;
  // Blocks below 32 MiB from the heap, not an mmap each (which the advice would not cover); the
  // heap not trimmed back below twice the reserve, so the reserve stays (free is trimmed past that).
  (void)mallopt(M_MMAP_THRESHOLD, 32 << 20);
  (void)mallopt(M_TRIM_THRESHOLD, 2 * kReserve);
  (void)mallopt(M_TOP_PAD, kReserve);
  const auto before = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const std::unique_ptr<char[]> grow(new (std::nothrow) char[kBlock]); // the C heap grows by the pad
  (void)mallopt(M_TOP_PAD, 1 << 20);
  const auto end = reinterpret_cast<std::uintptr_t>(sbrk(0));
  // Only what brk added just now: that is the heap, whatever else the address space holds.
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const std::uintptr_t start = (before + page - 1) & ~(page - 1);
  if (grow != nullptr && end > start && end - start >= static_cast<std::uintptr_t>(kReserve)) {
    // NOLINTNEXTLINE(performance-no-int-to-ptr): madvise takes the page-aligned start as an address
    (void)madvise(reinterpret_cast<void *>(start), end - start, MADV_HUGEPAGE);
  }
#endif
}

} // namespace blast::cli
