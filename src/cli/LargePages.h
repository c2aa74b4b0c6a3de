#pragma once
// Asks the kernel for transparent huge pages (2 MiB) under the heap before the run allocates it.
// Where THP is "madvise" (Debian's default) a fresh process otherwise faults its memory in 4 KiB
// pages: a network of 10 000 chambers takes ~19 000 faults, a third of its CPU time on a VM. The
// same as glibc's tunable glibc.malloc.hugetlb=1, which a program cannot set for itself. Does
// nothing where the kernel or the C library lacks what it needs.
namespace blast::cli {

void preferLargePages();

} // namespace blast::cli
