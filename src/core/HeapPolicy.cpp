#include "core/HeapPolicy.h"

#include <cstdlib>  // defines __GLIBC__ when the C library is glibc

#include <cstring>
#include <fstream>
#include <string>

#if defined(__GLIBC__)
#include <malloc.h>
#include <unistd.h>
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

namespace {

std::string hugePageMode() {
  std::string line;
  std::getline(std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"), line);
  const std::size_t open = line.find('['), close = line.find(']');
  return open != std::string::npos && close > open ? line.substr(open + 1, close - open - 1) : std::string();
}

}  // namespace

void restartOnHugePagesIfLarge(long particles, char** argv) {
#if defined(__GLIBC__)
  if (particles < kHugePageParticles) return;
  const char* set = std::getenv("GLIBC_TUNABLES");
  const std::string before = set ? set : "";
  if (before.find("malloc.hugetlb") != std::string::npos || hugePageMode() != "madvise") return;
  const std::string value = (before.empty() ? before : before + ":") + "glibc.malloc.hugetlb=1";
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // exec failed: run on as before, the environment as it was.
  if (set)
    setenv("GLIBC_TUNABLES", before.c_str(), 1);
  else
    unsetenv("GLIBC_TUNABLES");
#else
  (void)particles;
  (void)argv;
#endif
}

bool heapOnHugePages() {
#if defined(__GLIBC__)
  const char* set = std::getenv("GLIBC_TUNABLES");
  const std::string mode = hugePageMode();
  if (mode == "always") return true;
  return set && std::strstr(set, "glibc.malloc.hugetlb=1") && mode == "madvise";
#else
  return false;
#endif
}

}  // namespace fibermps
