#include "linear/SparseAssembly.h"

namespace fibermps {

void assembleSparse(const MatrixEntries& entries, int rows, int cols, SparseMatrix& out,
                    SparseAssemblyBuffers& b) {
  // The entries in as many blocks as threads asked for.
  const int blocks = threadCount();
  const long m = static_cast<long>(entries.size());
  std::vector<EntryRun> runs(blocks);
  for (int t = 0; t < blocks; ++t) runs[t] = {entries.data() + m * t / blocks, m * (t + 1) / blocks - m * t / blocks};
  assembleSparse(runs, rows, cols, out, b);
}

namespace {

// The entries' rows and values grouped by column into b.rows / b.values (b.start: where
// each column begins), in the entries' order within each column. Each run is a block
// that one thread counts and scatters, whatever team OpenMP gives: the count and the
// scatter must see the same blocks.
void groupByColumn(const std::vector<EntryRun>& runs, int cols, SparseAssemblyBuffers& b) {
  const int blocks = static_cast<int>(runs.size());
  long m = 0;
  for (const EntryRun& run : runs) m += run.size;
  const std::size_t stride = static_cast<std::size_t>(cols);
  b.count.assign(stride * blocks, 0);
  b.start.resize(stride + 1);
  b.kept.resize(stride);
  b.rows.resize(m);
  b.values.resize(m);

#pragma omp parallel
  for (int t = threadNumber(); t < blocks; t += teamSize()) {
    int* count = b.count.data() + stride * t;
    const MatrixEntry* entries = runs[t].begin;
    for (long e = 0; e < runs[t].size; ++e) ++count[entries[e].c];
  }
  // Column c's entries from block t follow those of the blocks before it: their order is
  // the entries' order.
  int position = 0;
  for (std::size_t c = 0; c < stride; ++c) {
    b.start[c] = position;
    for (int t = 0; t < blocks; ++t) {
      const int n = b.count[stride * t + c];
      b.count[stride * t + c] = position;
      position += n;
    }
  }
  b.start[stride] = position;
#pragma omp parallel
  for (int t = threadNumber(); t < blocks; t += teamSize()) {
    int* next = b.count.data() + stride * t;
    const MatrixEntry* entries = runs[t].begin;
    for (long e = 0; e < runs[t].size; ++e) {
      const int p = next[entries[e].c]++;
      b.rows[p] = entries[e].r;
      b.values[p] = entries[e].v;
    }
  }
}

// The grouped entries as a compressed matrix; b's grouped entries are freed.
void compressColumns(int rows, int cols, SparseAssemblyBuffers& b, SparseMatrix& out) {
  // Each column: rows sorted (stably, a column holds a few dozen entries), duplicates
  // summed left to right.
#pragma omp parallel for schedule(static)
  for (int c = 0; c < cols; ++c) {
    int* row = b.rows.data();
    double* value = b.values.data();
    const int from = b.start[c], to = b.start[c + 1];
    for (int k = from + 1; k < to; ++k) {
      const int r = row[k];
      const double v = value[k];
      int h = k;
      for (; h > from && row[h - 1] > r; --h) {
        row[h] = row[h - 1];
        value[h] = value[h - 1];
      }
      row[h] = r;
      value[h] = v;
    }
    int last = from - 1;
    for (int k = from; k < to; ++k) {
      if (last >= from && row[last] == row[k]) {
        value[last] += value[k];
      } else {
        ++last;
        row[last] = row[k];
        value[last] = value[k];
      }
    }
    b.kept[c] = last + 1 - from;
  }
  out.resize(rows, cols);
  int* outer = out.outerIndexPtr();
  outer[0] = 0;
  for (int c = 0; c < cols; ++c) outer[c + 1] = outer[c] + b.kept[c];
  out.resizeNonZeros(outer[cols]);
  int* inner = out.innerIndexPtr();
  double* value = out.valuePtr();
#pragma omp parallel for schedule(static)
  for (int c = 0; c < cols; ++c)
    for (int k = 0; k < b.kept[c]; ++k) {
      inner[outer[c] + k] = b.rows[b.start[c] + k];
      value[outer[c] + k] = b.values[b.start[c] + k];
    }
  releaseIfLarge(b.rows);
  releaseIfLarge(b.values);
}

}  // namespace

void assembleSparse(const std::vector<EntryRun>& runs, int rows, int cols, SparseMatrix& out,
                    SparseAssemblyBuffers& b) {
  groupByColumn(runs, cols, b);
  compressColumns(rows, cols, b, out);
}

// The produced rows are freed once grouped, before the matrix is allocated: the two are
// never held at once.
void assembleSparse(RowBuffers<MatrixEntry>& produced, int rows, int cols, SparseMatrix& out,
                    SparseAssemblyBuffers& b, const MatrixEntries* before) {
  std::vector<EntryRun> runs;
  if (before) runs.push_back({before->data(), static_cast<long>(before->size())});
  for (const std::vector<MatrixEntry>& rowsOfThread : produced.perThread)
    runs.push_back({rowsOfThread.data(), static_cast<long>(rowsOfThread.size())});
  groupByColumn(runs, cols, b);
  for (std::vector<MatrixEntry>& rowsOfThread : produced.perThread) releaseIfLarge(rowsOfThread);
  compressColumns(rows, cols, b, out);
}

}  // namespace fibermps
