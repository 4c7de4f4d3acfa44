#pragma once
// How the process's heap treats the large buffers that a step frees and allocates again.

namespace fibermps {

// Every step frees and reallocates the same large buffers (CHOLMOD's factors and
// workspaces, the matrices and vectors of the solves). Above glibc's mmap threshold
// each one is mapped and unmapped, and its pages are faulted in again in the next step:
// 5-9 % of a T-bifurcation step went to those faults and the zeroing of fresh pages.
// Keeping such buffers in the heap reuses them, at a few MiB of peak memory (the
// T-bifurcation's first 0.1 s: 67-68 MiB before, 70-75 after). Call once at the start of
// main; a no-op where the C library is not glibc.
void keepLargeBuffersInHeap();

// In runs of a few 1e4 particles and more a step's largest buffers are over the mmap
// threshold and mapped afresh every step; on transparent huge pages their page faults and
// TLB misses are 512 times fewer (the scale benchmark's mold: 3 % less time a step at
// 3.7e4 particles, 8-10 % at 7e4-4e5, 25 % at 1e6; 0-5 % more peak memory), while the
// smallest runs, whose buffers stay in the heap, gain nothing or lose. glibc puts its heap
// there only with the tunable glibc.malloc.hugetlb=1, which it reads when a program
// starts. So for a run of at least kHugePageParticles this execs the program again (argv
// as given) with the tunable added to GLIBC_TUNABLES, when the kernel gives huge pages
// only where asked (/sys/kernel/mm/transparent_hugepage/enabled is "madvise") and
// GLIBC_TUNABLES does not name malloc.hugetlb already (a user's own choice, and the
// restarted run's). Returns only when it did not restart (where it does not apply, or
// exec failed); nothing may have been written before it is called.
inline constexpr long kHugePageParticles = 50000;
void restartOnHugePagesIfLarge(long particles, char** argv);

// Whether large buffers of this process land on transparent huge pages: the kernel's mode
// is "always", or it is "madvise" and glibc.malloc.hugetlb=1 is in GLIBC_TUNABLES.
bool heapOnHugePages();

}  // namespace fibermps
