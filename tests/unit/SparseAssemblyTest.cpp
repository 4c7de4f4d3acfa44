// The parallel assembly gives setFromTriplets' matrix to the bit, on 1 and 2 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "core/Parallel.h"
#include "linear/SparseAssembly.h"

namespace fibermps {

namespace {

// Rows of a particle matrix: many duplicates of each entry, in no order, some columns
// empty, values of mixed magnitude so that the summation order shows in the bits.
MatrixEntries particleLikeEntries(int count, int rows, int cols) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> column(0, cols - 1), offset(-30, 30);
  std::lognormal_distribution<double> magnitude(0.0, 3.0);
  MatrixEntries entries;
  for (int k = 0; k < count; ++k) {
    const int c = column(rng);
    if (c % 97 == 0) continue;
    const int r = std::clamp(c + offset(rng), 0, rows - 1);
    entries.emplace_back(r, c, (k % 3 ? 1.0 : -1.0) * magnitude(rng));
  }
  return entries;
}

}  // namespace

TEST(SparseAssembly, MatchesSetFromTripletsBitwiseOnAnyThreadCount) {
  const MatrixEntries entries = particleLikeEntries(60000, 3000, 2000);
  SparseMatrix expected(3000, 2000);
  expected.setFromTriplets(entries.begin(), entries.end());
  expected.makeCompressed();

  const int threadsBefore = threadCount();
  for (int threads : {1, 2}) {
    setThreadCount(threads);
    SparseMatrix assembled;
    SparseAssemblyBuffers buffers;
    for (int repeat = 0; repeat < 2; ++repeat) {  // buffers reused
      assembleSparse(entries, 3000, 2000, assembled, buffers);
      ASSERT_TRUE(assembled.isCompressed());
      ASSERT_EQ(assembled.rows(), 3000);
      ASSERT_EQ(assembled.nonZeros(), expected.nonZeros());
      EXPECT_TRUE(std::equal(expected.outerIndexPtr(), expected.outerIndexPtr() + 2001, assembled.outerIndexPtr()));
      EXPECT_TRUE(std::equal(expected.innerIndexPtr(), expected.innerIndexPtr() + expected.nonZeros(),
                             assembled.innerIndexPtr()));
      EXPECT_TRUE(std::equal(expected.valuePtr(), expected.valuePtr() + expected.nonZeros(), assembled.valuePtr()))
          << threads << " threads";
    }
  }
  setThreadCount(threadsBefore);
}

// Entries held in runs (a caller's own, then produceRows' buffers in place) give the matrix
// of their concatenation, to the bit, however they are split.
TEST(SparseAssembly, RunsGiveTheMatrixOfTheirConcatenation) {
  const MatrixEntries entries = particleLikeEntries(20000, 500, 500);
  SparseMatrix whole;
  SparseAssemblyBuffers buffers;
  assembleSparse(entries, 500, 500, whole, buffers);
  const long m = static_cast<long>(entries.size());
  for (const std::vector<long>& cuts :
       {std::vector<long>{0, 0, m}, std::vector<long>{0, 7, 13000, 13000, m}, std::vector<long>{0, m - 1, m}}) {
    std::vector<EntryRun> runs;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) runs.push_back({entries.data() + cuts[k], cuts[k + 1] - cuts[k]});
    SparseMatrix split;
    assembleSparse(runs, 500, 500, split, buffers);
    ASSERT_EQ(split.nonZeros(), whole.nonZeros());
    EXPECT_TRUE(std::equal(whole.outerIndexPtr(), whole.outerIndexPtr() + 501, split.outerIndexPtr()));
    EXPECT_TRUE(std::equal(whole.innerIndexPtr(), whole.innerIndexPtr() + whole.nonZeros(), split.innerIndexPtr()));
    EXPECT_TRUE(std::equal(whole.valuePtr(), whole.valuePtr() + whole.nonZeros(), split.valuePtr())) << runs.size() << " runs";
  }
}

// produceRows leaves, in its buffers in order, what appendRows appends, on any thread count.
TEST(SparseAssembly, ProducedRowsAreTheAppendedRows) {
  const auto row = [](int i, std::vector<MatrixEntry>& out) {
    for (int k = 0; k < i % 5; ++k) out.emplace_back(i, (i * 7 + k) % 300, 0.5 * i - k);
  };
  const int threadsBefore = threadCount();
  for (int threads : {1, 2}) {
    setThreadCount(threads);
    RowBuffers<MatrixEntry> buffers;
    MatrixEntries appended;
    appendRows(1000, buffers, appended, nullptr, row);
    produceRows(1000, buffers, row);
    produceRows(1000, buffers, row);  // again: nothing of the first call remains
    std::vector<MatrixEntry> produced;
    for (const auto& b : buffers.perThread) produced.insert(produced.end(), b.begin(), b.end());
    ASSERT_EQ(produced.size(), appended.size()) << threads << " threads";
    for (std::size_t k = 0; k < produced.size(); ++k)
      ASSERT_TRUE(produced[k].r == appended[k].r && produced[k].c == appended[k].c && produced[k].v == appended[k].v);
  }
  setThreadCount(threadsBefore);
}

// A large matrix is freed, not only emptied; a small one keeps its storage for the next step.
TEST(SparseAssembly, ReleaseIfLargeFreesALargeMatrix) {
  const int n = 200000;  // 5 entries a column: 1e6 entries, 12 MB
  MatrixEntries entries;
  for (int c = 0; c < n; ++c)
    for (int k = 0; k < 5; ++k) entries.emplace_back((c + 37 * k) % n, c, 1.0 + k);
  SparseMatrix large;
  SparseAssemblyBuffers buffers;
  assembleSparse(entries, n, n, large, buffers);
  ASSERT_EQ(large.nonZeros(), 5L * n);
  releaseIfLarge(large);
  EXPECT_EQ(large.data().allocatedSize(), 0);
  EXPECT_EQ(large.nonZeros(), 0);

  entries.resize(1000);
  SparseMatrix small;
  assembleSparse(entries, n, n, small, buffers);
  releaseIfLarge(small);
  EXPECT_EQ(small.nonZeros(), 1000);
}

}  // namespace fibermps
