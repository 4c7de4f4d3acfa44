#include "core/Parallel.h"

#include <cstdlib>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fibermps {
namespace {
int gThreads = 0;  // 0: not set yet, OpenMP's default
}

int threadsFromEnvironment() {
  const char* text = std::getenv("OMP_NUM_THREADS");
  if (!text) return 0;
  char* end = nullptr;
  const long n = std::strtol(text, &end, 10);
  const bool whole = end != text && (*end == '\0' || *end == ',');
  return whole && n >= 1 && n <= 4096 ? static_cast<int>(n) : 0;
}

void setThreadCount(int n) {
#ifdef _OPENMP
  if (n <= 0) n = threadsFromEnvironment();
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
