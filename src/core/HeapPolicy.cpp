#include "core/HeapPolicy.h"

#include <cstdlib>  // defines __GLIBC__ when the C library is glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace fibermps {

void keepLargeBuffersInHeap() {
#if defined(__GLIBC__)
  // 32 MiB is the largest mmap threshold glibc accepts on 64-bit: it covers every
  // per-step buffer of the T-bifurcation (its largest, the viscous factor, is ~7 MB);
  // only systems of ~1e5 particles have bigger ones. Freed memory goes back to the
  // system once 256 MiB of it sit at the top of the heap.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
  // hypre's SuperLU_DIST turns mapping off altogether when it loads (M_MMAP_MAX 0, and
  // no trimming): every buffer would then come from the one heap, and the holes the
  // large ones leave would stay resident. glibc's own limit again.
  mallopt(M_MMAP_MAX, 65536);
#endif
}

}  // namespace fibermps
