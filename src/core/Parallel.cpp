#include "core/Parallel.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fibermps {
namespace {
int gThreads = 0;  // 0: not set yet, OpenMP's default
}

void setThreadCount(int n) {
#ifdef _OPENMP
  gThreads = n > 0 ? n : omp_get_num_procs();
  omp_set_num_threads(gThreads);
#else
  (void)n;
  gThreads = 1;
#endif
}

int threadCount() {
#ifdef _OPENMP
  return gThreads > 0 ? gThreads : omp_get_max_threads();
#else
  return 1;
#endif
}

int threadNumber() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

int teamSize() {
#ifdef _OPENMP
  return omp_get_num_threads();
#else
  return 1;
#endif
}

}  // namespace fibermps
