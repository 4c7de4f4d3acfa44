// The direct solver cuts a large particle matrix in two parts and a separator, factors the
// parts on two cores and joins them through the separator's Schur complement: the cut
// must leave no entry between the parts, and the solution must be the one factor's.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/SparseCholesky>

#include "core/Parallel.h"
#include "linear/GraphBisection.h"
#include "linear/LinearSolver.h"

namespace fibermps {
namespace {

// A weighted graph Laplacian plus a small diagonal (symmetric positive definite) over
// jittered lattice points, joined within 2.1 spacings: the pattern of an MPS matrix.
// inShape(i, j) says which lattice points exist.
template <class Shape>
SparseMatrix particleMatrix(int nx, int ny, Shape inShape, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  std::vector<int> index(static_cast<std::size_t>(nx) * ny, -1);
  std::vector<Eigen::Vector2d> point;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      if (inShape(i, j)) {
        index[j * nx + i] = static_cast<int>(point.size());
        point.emplace_back(i + jitter(rng), j + jitter(rng));
      }
  std::vector<Eigen::Triplet<double>> entries;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = index[j * nx + i];
      if (a < 0) continue;
      entries.emplace_back(a, a, 1e-3);
      for (int dj = -3; dj <= 3; ++dj)
        for (int di = -3; di <= 3; ++di) {
          const int x = i + di, y = j + dj;
          if (x < 0 || y < 0 || x >= nx || y >= ny || (di == 0 && dj == 0)) continue;
          const int b = index[y * nx + x];
          if (b < 0) continue;
          const double r = (point[a] - point[b]).norm();
          if (r >= 2.1) continue;
          const double w = 2.1 / r - 1.0;
          entries.emplace_back(a, b, -w);
          entries.emplace_back(a, a, w);
        }
    }
  SparseMatrix A(static_cast<Eigen::Index>(point.size()), static_cast<Eigen::Index>(point.size()));
  A.setFromTriplets(entries.begin(), entries.end());
  A.makeCompressed();
  return A;
}

// A T: a channel 20 wide and 150 long into a crossing one 20 wide and 300 long, with a
// detached drop of 40 points beside it (a second component).
SparseMatrix tShapedMatrix() {
  return particleMatrix(190, 300, [](int i, int j) {
    const bool inlet = i < 150 && j >= 140 && j < 160;
    const bool branch = i >= 150 && i < 170;
    const bool drop = i >= 180 && j < 8 && i < 185;
    return inlet || branch || drop;
  }, 7);
}

}  // namespace

TEST(GraphBisection, CutsAChannelAcrossWithNoEntryBetweenTheParts) {
  const SparseMatrix A = particleMatrix(400, 20, [](int, int) { return true; }, 1);
  const Bisection cut = bisectByLevels(A);
  ASSERT_TRUE(cut.found());
  // One level of the search: a band about two rows wide across the 20-point channel.
  EXPECT_LE(cut.count[2], 60);
  EXPECT_GE(cut.count[2], 20);
  EXPECT_GE(std::min(cut.count[0], cut.count[1]), 0.3 * A.rows());
  EXPECT_EQ(cut.count[0] + cut.count[1] + cut.count[2], A.rows());
  for (int c = 0; c < A.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(A, c); it; ++it) {
      const Side a = cut.side[it.row()], b = cut.side[c];
      EXPECT_FALSE((a == Side::first && b == Side::second) || (a == Side::second && b == Side::first))
          << "entry (" << it.row() << ", " << c << ") joins the parts";
    }
}

TEST(GraphBisection, LeavesAGraphWithoutASmallSeparatorWhole) {
  // Every unknown joined to every other: no level separates anything.
  SparseMatrix dense = Eigen::MatrixXd::Ones(50, 50).sparseView();
  dense.makeCompressed();
  EXPECT_FALSE(bisectByLevels(dense).found());
  // A square 100 x 100 is cut only when its separator may hold 200 unknowns or more.
  const SparseMatrix square = particleMatrix(100, 100, [](int, int) { return true; }, 2);
  EXPECT_FALSE(bisectByLevels(square, {0.3, 100, 0.0}).found());
  EXPECT_TRUE(bisectByLevels(square, {0.3, 400, 0.0}).found());
}

// A channel 120 points wide: a level across it holds about 240 unknowns, over the fixed
// bound of 200, and the bound that grows as sqrt(n) (2 sqrt(72 000) = 536) admits the
// balanced cut in its middle.
TEST(GraphBisection, CutsAWideChannelWithTheBoundThatGrowsWithTheMatrix) {
  const SparseMatrix A = particleMatrix(600, 120, [](int, int) { return true; }, 3);
  EXPECT_EQ(BisectionLimits{}.separatorLimit(static_cast<int>(A.rows())), 536);
  EXPECT_FALSE(bisectByLevels(A, {0.3, 200, 0.0}).found());
  const Bisection cut = bisectByLevels(A);
  ASSERT_TRUE(cut.found());
  EXPECT_GT(cut.count[2], 200);
  EXPECT_LE(cut.count[2], 400);
  EXPECT_GE(std::min(cut.count[0], cut.count[1]), 0.45 * A.rows());
}

TEST(DirectSolver, CutFactorSolvesAsOneFactorDoes) {
  const SparseMatrix A = tShapedMatrix();
  ASSERT_GT(A.rows(), 6000);  // above the size from which the solver cuts
  const Bisection cut = bisectByLevels(A);
  ASSERT_TRUE(cut.found());
  // The balanced level crosses both arms of the crossing channel beyond the junction.
  EXPECT_LE(cut.count[2], 100);

  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd B(A.rows(), 2);
  for (Eigen::Index i = 0; i < B.size(); ++i) B.data()[i] = normal(rng);
  Eigen::SimplicialLLT<SparseMatrix> reference(A);
  ASSERT_EQ(reference.info(), Eigen::Success);
  const Eigen::MatrixXd expected = reference.solve(B);

  const int threadsBefore = threadCount();
  Eigen::MatrixXd solved[2];
  for (int threads : {1, 2}) {
    setThreadCount(threads);
    auto solver = makeLinearSolver({LinearSolverKind::Cholmod, 0.0, 0});
    Eigen::MatrixXd X = Eigen::MatrixXd::Zero(A.rows(), 2);
    ASSERT_TRUE(solver->solveColumns(A, B, X).ok);
    EXPECT_LT((X - expected).norm(), 1e-10 * expected.norm()) << threads << " threads";
    // Again with the same matrix (the factor is reused), one column through solve().
    Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
    ASSERT_TRUE(solver->solve(A, B.col(1), x).ok);
    EXPECT_LT((x - expected.col(1)).norm(), 1e-10 * expected.col(1).norm());
    solved[threads - 1] = X;
  }
  setThreadCount(threadsBefore);
  EXPECT_EQ(solved[0], solved[1]) << "the thread count changed the result";
}

// A two-component system over A's pattern, [x layer; y layer] = kron([2 1; 1 2], A), its
// nodes (unknowns k and k + n, one particle's x and y) told to the solver: CHOLMOD orders
// the nodes' graph and solves as the one factor does, cut (the T) and whole (a square).
TEST(DirectSolver, OrdersTheNodesOfAVectorSystem) {
  for (const SparseMatrix& A : {tShapedMatrix(), particleMatrix(30, 30, [](int, int) { return true; }, 3)}) {
    const Eigen::Index n = A.rows();
    std::vector<Eigen::Triplet<double>> entries;
    for (int c = 0; c < A.outerSize(); ++c)
      for (SparseMatrix::InnerIterator it(A, c); it; ++it)
        for (int p = 0; p < 2; ++p)
          for (int q = 0; q < 2; ++q)
            entries.emplace_back(p * n + it.row(), q * n + c, (p == q ? 2.0 : 1.0) * it.value());
    SparseMatrix M(2 * n, 2 * n);
    M.setFromTriplets(entries.begin(), entries.end());
    M.makeCompressed();
    std::vector<int> nodes(2 * n);
    for (Eigen::Index k = 0; k < 2 * n; ++k) nodes[k] = static_cast<int>(k % n);
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(2 * n, -1.0, 2.0);
    Eigen::SimplicialLLT<SparseMatrix> reference(M);
    ASSERT_EQ(reference.info(), Eigen::Success);
    const Eigen::VectorXd expected = reference.solve(b);
    for (LinearSolverKind kind : {LinearSolverKind::Cholmod, LinearSolverKind::Auto}) {
      auto solver = makeLinearSolver({kind, 1e-12, 100, 1e12});  // auto: crossover far up, it factors
      solver->setNodes(nodes);
      Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * n);
      const SolveReport r = solver->solve(M, b, x);
      ASSERT_TRUE(r.ok) << r.message;
      EXPECT_STREQ(solver->methodFor(M.rows()), "cholmod");
      EXPECT_LT((x - expected).norm(), 1e-10 * expected.norm()) << 2 * n << " unknowns, " << nameOf(kind);
    }
  }
}

// Nodes that no entry joins (a diagonal system) leave the node graph without an edge.
TEST(DirectSolver, OrdersNodesThatNothingJoins) {
  SparseMatrix D(6, 6);
  for (int k = 0; k < 6; ++k) D.insert(k, k) = 1.0 + k;
  D.makeCompressed();
  auto solver = makeLinearSolver({LinearSolverKind::Cholmod, 0.0, 0});
  solver->setNodes({0, 1, 2, 0, 1, 2});
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(6);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
  ASSERT_TRUE(solver->solve(D, b, x).ok);
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(x[k], 1.0 / (1.0 + k));
}

TEST(DirectSolver, RefusesAMatrixThatIsNotPositiveDefinite) {
  SparseMatrix A = tShapedMatrix();
  A.coeffRef(4000, 4000) = -1.0;  // in the crossing channel, far from the cut
  Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows()), x = Eigen::VectorXd::Zero(A.rows());
  const SolveReport report = makeLinearSolver({LinearSolverKind::Cholmod, 0.0, 0})->solve(A, b, x);
  EXPECT_FALSE(report.ok);
  EXPECT_NE(report.message.find("not positive definite"), std::string::npos) << report.message;
}

}  // namespace fibermps
