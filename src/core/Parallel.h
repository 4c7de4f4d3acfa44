#pragma once
// Threads for the per-particle loops (OpenMP, the only place that includes omp.h). A run's
// results do not depend on the thread count: each parallel loop writes only its own
// particle's entries, and anything gathered from many particles (matrix entries, neighbour
// lists) is concatenated in particle order, exactly as a serial loop would leave it.
#include <algorithm>
#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace fibermps {

// n <= 0: OMP_NUM_THREADS when it is set to a whole number >= 1, every core otherwise. The
// count holds for the whole process.
void setThreadCount(int n);
// OMP_NUM_THREADS as a whole number >= 1 (its first entry, as OpenMP reads a list); 0 when
// it is unset or not one.
int threadsFromEnvironment();
int threadCount();
// The calling thread's number inside a parallel region (0 outside), and the size of its
// team (1 outside; OpenMP may give a region fewer threads than asked for).
int threadNumber();
int teamSize();

// A step's assembly buffers are kept for the next step (reused, they cost no page faults)
// up to this size; a larger one (a system of more than about 5e4 particles) is freed after
// use, so that the buffers of all the stages are not alive at once.
inline constexpr std::size_t kKeptBufferBytes = std::size_t(8) << 20;
template <class Vector>
void releaseIfLarge(Vector& v) {
  if (v.capacity() * sizeof(typename Vector::value_type) > kKeptBufferBytes) Vector().swap(v);
}

// Rows 0..n-1 produced in parallel, each thread a contiguous block, appended to out in row
// order: out ends as a serial loop calling row(i, out) for i = 0, 1, ... would leave it.
// row(i, buffer) pushes row i's items onto buffer and touches nothing shared. With
// rowEnd, (*rowEnd)[i + 1] is out's size after row i ((*rowEnd)[0] its size before).
// expected: about how many items all rows make (0: as many as the buffers' last call
// made); each thread reserves its share and a sixteenth more, so that a buffer freed after
// use (releaseIfLarge) does not regrow by doubling (a doubling holds the old and the new
// buffer at once, and leaves up to twice what is needed).
template <class T>
struct RowBuffers {
  std::vector<std::vector<T>> perThread;
  std::vector<int> firstRow;  // buffer t holds rows firstRow[t] .. firstRow[t + 1] - 1
  std::size_t lastTotal = 0;  // the items the last call made
};

// An allocator whose vectors leave new elements default-initialised: appendRows sizes its
// output before the threads copy into it, and zeroing a million matrix entries first cost
// 4 % of the T-bifurcation.
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() = default;
  template <class U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
template <class T>
using GatheredRows = std::vector<T, DefaultInitAllocator<T>>;

// Rows 0..n-1 produced in parallel as appendRows does, left in buffers.perThread: thread
// t's rows follow thread t-1's, so the buffers in order hold what appendRows would append.
// For a consumer that reads the buffers in place (assembleSparse), without the copy.
template <class T, class Row>
void produceRows(int n, RowBuffers<T>& buffers, Row&& row, std::size_t expected = 0) {
  const int threads = threadCount();
  buffers.perThread.resize(threads);
  for (std::vector<T>& b : buffers.perThread) b.clear();
  buffers.firstRow.assign(threads + 1, n);  // a smaller team leaves the last buffers empty
#pragma omp parallel num_threads(threads)
  {
    const int t = threadNumber(), team = teamSize();
    const int lo = static_cast<int>(static_cast<long>(n) * t / team);
    const int hi = static_cast<int>(static_cast<long>(n) * (t + 1) / team);
    buffers.firstRow[t] = lo;
    std::vector<T>& mine = buffers.perThread[t];
    if (n > 0) {
      const std::size_t share = (expected > 0 ? expected : buffers.lastTotal) * static_cast<std::size_t>(hi - lo) /
                                static_cast<std::size_t>(n);
      mine.reserve(share + share / 16 + 64);
    }
    for (int i = lo; i < hi; ++i) row(i, mine);
  }
  buffers.lastTotal = 0;
  for (const std::vector<T>& b : buffers.perThread) buffers.lastTotal += b.size();
}

template <class T, class Allocator, class Row>
void appendRows(int n, RowBuffers<T>& buffers, std::vector<T, Allocator>& out, std::vector<int>* rowEnd, Row&& row,
                std::size_t expected = 0) {
  const std::size_t base = out.size();
  if (rowEnd) {
    rowEnd->resize(static_cast<std::size_t>(n) + 1);
    (*rowEnd)[0] = static_cast<int>(base);
  }
  produceRows(
      n, buffers,
      [&](int i, std::vector<T>& mine) {
        row(i, mine);
        if (rowEnd) (*rowEnd)[i + 1] = static_cast<int>(mine.size());  // within the buffer, for now
      },
      expected);
  const int blocks = static_cast<int>(buffers.perThread.size());
  std::vector<std::size_t> start(blocks + 1, base);
  for (int t = 0; t < blocks; ++t) start[t + 1] = start[t] + buffers.perThread[t].size();
  out.resize(start[blocks]);
#pragma omp parallel num_threads(blocks)
  for (int t = threadNumber(); t < blocks; t += teamSize()) {
    std::vector<T>& mine = buffers.perThread[t];
    std::copy(mine.begin(), mine.end(), out.begin() + static_cast<std::ptrdiff_t>(start[t]));
    releaseIfLarge(mine);
    if (rowEnd)
      for (int i = buffers.firstRow[t]; i < buffers.firstRow[t + 1]; ++i) (*rowEnd)[i + 1] += static_cast<int>(start[t]);
  }
}

}  // namespace fibermps
