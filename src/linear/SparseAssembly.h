#pragma once
// Compressed columns from matrix entries, on every thread. Eigen's setFromTriplets does the
// same on one (4 % of a T-bifurcation step while the second core waited). Duplicates are
// summed in the order of the entries, as setFromTriplets sums them, so the matrix is the
// same to the bit whatever the thread count.
#include <vector>

#include "core/Parallel.h"
#include "linear/LinearSolver.h"

namespace fibermps {

struct SparseAssemblyBuffers {
  std::vector<int> count;             // per thread and column
  std::vector<int> start, kept;       // per column
  std::vector<int> rows;              // the entries grouped by column
  std::vector<double> values;
};

void assembleSparse(const MatrixEntries& entries, int rows, int cols, SparseMatrix& out,
                    SparseAssemblyBuffers& buffers);

// The same from entries held in several runs, read in order as if they were one vector:
// the matrix is the one their concatenation gives, to the bit.
struct EntryRun {
  const MatrixEntry* begin;
  long size;
};
void assembleSparse(const std::vector<EntryRun>& runs, int rows, int cols, SparseMatrix& out,
                    SparseAssemblyBuffers& buffers);
// The same from produceRows' rows read in place (after the caller's own entries `before`,
// if any), without gathering them into one vector; the rows' large buffers are freed
// after.
void assembleSparse(RowBuffers<MatrixEntry>& produced, int rows, int cols, SparseMatrix& out,
                    SparseAssemblyBuffers& buffers, const MatrixEntries* before = nullptr);

// releaseIfLarge (core/Parallel.h) for a matrix that is assembled again before its next use.
// By swap: assigning an empty matrix keeps Eigen's storage allocated.
inline void releaseIfLarge(SparseMatrix& m) {
  const std::size_t bytes = static_cast<std::size_t>(m.data().allocatedSize()) * (sizeof(double) + sizeof(int));
  if (bytes > kKeptBufferBytes) SparseMatrix().swap(m);
}

}  // namespace fibermps
