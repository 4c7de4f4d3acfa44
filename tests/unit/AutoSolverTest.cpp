// "auto" (linear/AutoSolver.cpp): which method takes a system, on either side of the
// crossover, and that each pick solves it; and how amg (linear/MultigridSolver.cpp), the
// pick for large systems, keeps or renews its hierarchy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "linear/LinearSolver.h"
#include "linear/SolverFactories.h"
#include "mps/SystemSolverOptions.h"

namespace fibermps {
namespace {

// The 5-point Laplacian of an n x n grid plus a small shift: SPD, and its factor takes
// more operations per unknown the larger the grid (a square's separators grow with n).
SparseMatrix gridLaplacian(int n) {
  std::vector<Eigen::Triplet<double>> t;
  const auto at = [n](int i, int j) { return i * n + j; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      t.emplace_back(at(i, j), at(i, j), 4.01);
      if (i > 0) t.emplace_back(at(i, j), at(i - 1, j), -1.0);
      if (i < n - 1) t.emplace_back(at(i, j), at(i + 1, j), -1.0);
      if (j > 0) t.emplace_back(at(i, j), at(i, j - 1), -1.0);
      if (j < n - 1) t.emplace_back(at(i, j), at(i, j + 1), -1.0);
    }
  SparseMatrix A(n * n, n * n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

// The same with every neighbour within `radius` grid spacings coupled, as the particles
// within re = 2.1 l0 are: a denser factor than the 5-point one at the same size.
SparseMatrix discLaplacian(int n, double radius) {
  std::vector<Eigen::Triplet<double>> t;
  const int r = static_cast<int>(radius);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double diagonal = 0.01;
      for (int di = -r; di <= r; ++di)
        for (int dj = -r; dj <= r; ++dj) {
          if ((di == 0 && dj == 0) || di * di + dj * dj > radius * radius) continue;
          diagonal += 1.0;
          if (i + di < 0 || i + di >= n || j + dj < 0 || j + dj >= n) continue;
          t.emplace_back(i * n + j, (i + di) * n + j + dj, -1.0);
        }
      t.emplace_back(i * n + j, i * n + j, diagonal);
    }
  SparseMatrix A(n * n, n * n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

// A vector system like the implicit viscosity's pair term (fluid.viscous_term "stress") on
// an n x n lattice: I + c sum_j w 4 e e' over the neighbours within 2.1 spacings (w = 2.1/r - 1),
// x unknowns first, then y. c = 100 is a viscous step's nu dt / l0^2 in the molds.
SparseMatrix pairTermSystem(int n, double c) {
  std::vector<Eigen::Triplet<double>> t;
  const int m = n * n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      Eigen::Matrix2d diagonal = Eigen::Matrix2d::Identity();
      for (int di = -2; di <= 2; ++di)
        for (int dj = -2; dj <= 2; ++dj) {
          const double r = std::hypot(di, dj);
          if (r == 0.0 || r > 2.1) continue;
          const Eigen::Vector2d e(di / r, dj / r);
          const Eigen::Matrix2d block = c * (2.1 / r - 1.0) * 4.0 * e * e.transpose();
          diagonal += block;  // a neighbour past the edge is a wall at rest
          if (i + di < 0 || i + di >= n || j + dj < 0 || j + dj >= n) continue;
          for (int p = 0; p < 2; ++p)
            for (int q = 0; q < 2; ++q) t.emplace_back(p * m + i * n + j, q * m + (i + di) * n + j + dj, -block(p, q));
        }
      for (int p = 0; p < 2; ++p)
        for (int q = 0; q < 2; ++q) t.emplace_back(p * m + i * n + j, q * m + i * n + j, diagonal(p, q));
    }
  SparseMatrix A(2 * m, 2 * m);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

void expectSolves(LinearSolver& solver, const SparseMatrix& A) {
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 2.0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
  const SolveReport r = solver.solve(A, b, x);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_LT((b - A * x).norm(), 1e-7 * b.norm());
}

const char* iterativeName() { return multigridAvailable() ? "amg" : "cg"; }

TEST(AutoSolver, FactorsSmallSystems) {
  auto solver = makeLinearSolver({LinearSolverKind::Auto, 1e-9, 1000, 0.0});  // any factor is "too dear"
  EXPECT_STREQ(solver->name(), "auto");
  EXPECT_STREQ(solver->methodFor(400), "cholmod");  // below 2000 unknowns always direct
  EXPECT_TRUE(solver->factors(gridLaplacian(20)));
  expectSolves(*solver, gridLaplacian(20));
}

TEST(AutoSolver, KeepsTheFactorWhileItIsCheap) {
  auto solver = makeLinearSolver({LinearSolverKind::Auto, 1e-9, 1000, 1e9});
  const SparseMatrix A = gridLaplacian(60);  // 3600 unknowns
  expectSolves(*solver, A);
  EXPECT_STREQ(solver->methodFor(A.rows()), "cholmod");
  EXPECT_TRUE(solver->factors(A));
}

TEST(AutoSolver, MovesToMultigridWhenTheFactorIsDear) {
  auto solver = makeLinearSolver({LinearSolverKind::Auto, 1e-9, 1000, 1.0});
  const SparseMatrix A = gridLaplacian(60);
  EXPECT_STREQ(solver->methodFor(A.rows()), "cholmod");  // not judged yet
  expectSolves(*solver, A);                              // judged on this system, not factored
  EXPECT_STREQ(solver->methodFor(A.rows()), iterativeName());
  EXPECT_FALSE(solver->factors(A));
  EXPECT_STREQ(solver->methodFor(A.rows() + 100), iterativeName());  // about the same size
  EXPECT_STREQ(solver->methodFor(2 * A.rows()), "cholmod");        // a new size is judged anew
  expectSolves(*solver, A);
}

// Each system of the fluid step judges by its own crossover (mps/SystemSolverOptions.h).
// A viscous factor's grows with the solves it serves: a matrix whose factor costs about
// 10 000 operations per unknown is factored as a viscous system with 4 Uzawa iterations a
// step and solved by multigrid without them, or as a pressure system. A pressure system
// of about 5 000 is factored under a free surface and solved by multigrid in a container
// the fluid fills (whose hierarchy is kept).
TEST(AutoSolver, EachSystemLeavesTheFactorAtItsOwnCost) {
  const SparseMatrix dear = discLaplacian(105, 2.1);   // 11 025 unknowns
  const SparseMatrix middle = discLaplacian(60, 2.1);  // 3 600 unknowns
  SolverSettings uzawa, plain;
  uzawa.fluid.stokesIterations = 4;
  plain.fluid.stokesIterations = 0;
  const double dearOperations = makeCholmodSolver()->analysedOperationsPerUnknown(dear);
  const double middleOperations = makeCholmodSolver()->analysedOperationsPerUnknown(middle);
  ASSERT_GT(dearOperations, pressureSolverOptions(uzawa, true).crossover);
  ASSERT_GT(dearOperations, viscousSolverOptions(plain).crossover);
  ASSERT_LT(dearOperations, viscousSolverOptions(uzawa).crossover);
  ASSERT_LT(middleOperations, pressureSolverOptions(uzawa, true).crossover);
  ASSERT_GT(middleOperations, pressureSolverOptions(uzawa, false).crossover);
  struct Case {
    const SparseMatrix& matrix;
    LinearSolverOptions options;
    const char* method;
  };
  for (const Case& c : {Case{dear, pressureSolverOptions(uzawa, true), iterativeName()},
                        Case{dear, viscousSolverOptions(plain), iterativeName()},
                        Case{dear, viscousSolverOptions(uzawa), "cholmod"},
                        Case{middle, pressureSolverOptions(uzawa, true), "cholmod"},
                        Case{middle, pressureSolverOptions(uzawa, false), iterativeName()}}) {
    auto solver = makeLinearSolver(c.options);
    expectSolves(*solver, c.matrix);
    EXPECT_STREQ(solver->methodFor(c.matrix.rows()), c.method) << c.matrix.rows() << " unknowns, crossover " << c.options.crossover;
  }
}

TEST(AutoSolver, NeverFactorsPastTheLargestDirectSize) {
  LinearSolverOptions options{LinearSolverKind::Auto, 1e-9, 1000, 1e9};
  options.largestDirect = 3000;
  auto solver = makeLinearSolver(options);
  EXPECT_STREQ(solver->methodFor(2999), "cholmod");
  EXPECT_STREQ(solver->methodFor(3600), iterativeName());
  expectSolves(*solver, gridLaplacian(60));
}

// A with its unknowns renumbered: the order reversed from a third of the way on, so a
// large part of the rows moves.
SparseMatrix renumbered(const SparseMatrix& A) {
  Eigen::VectorXi order = Eigen::VectorXi::LinSpaced(A.rows(), 0, static_cast<int>(A.rows()) - 1);
  std::reverse(order.data() + A.rows() / 3, order.data() + A.rows());
  Eigen::PermutationMatrix<Eigen::Dynamic> P(order);
  SparseMatrix B(A.rows(), A.cols());
  B = A.twistedBy(P);
  return B;
}

// The iterations of one solve of M x = b from x = 0, b a ramp from -1 to 2.
long iterationsFromZero(LinearSolver& solver, const SparseMatrix& M) {
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(M.rows(), -1.0, 2.0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(M.rows());
  const SolveReport r = solver.solve(M, b, x);
  EXPECT_TRUE(r.ok) << r.message;
  return r.iterations;
}

// The same system with its unknowns renumbered: a hierarchy kept from the old numbering
// would precondition the wrong rows; told of the renumbering, amg builds a new one and
// takes the iterations of a fresh solve.
TEST(Multigrid, StartsAfreshWhenTheUnknownsChange) {
  if (!multigridAvailable()) GTEST_SKIP() << "built without hypre";
  const SparseMatrix A = gridLaplacian(80);
  const SparseMatrix B = renumbered(A);
  auto fresh = makeLinearSolver({LinearSolverKind::Multigrid, 1e-9, 1000});
  const long first = iterationsFromZero(*fresh, A);
  const long stale = iterationsFromZero(*fresh, B);  // A's hierarchy on B's rows
  auto told = makeLinearSolver({LinearSolverKind::Multigrid, 1e-9, 1000});
  iterationsFromZero(*told, A);
  iterationsFromZero(*told, A);  // a hierarchy that serves several solves: the next is classical too
  told->unknownsChanged();
  const long renewed = iterationsFromZero(*told, B);
  EXPECT_GT(stale, 2 * first) << "the kept hierarchy should not fit renumbered rows";
  EXPECT_LE(renewed, first + 1);
  std::printf("fresh %ld, kept across the renumbering %ld, renewed %ld iterations\n", first, stale, renewed);
}

// Systems whose unknowns change every time (a free-surface flow's pressure): after a
// hierarchy that served one solve, amg builds the next with aggressive coarsening, which
// takes more iterations (its mark here) and still solves to the tolerance.
TEST(Multigrid, CoarsensAggressivelyForSystemsThatNeverRepeat) {
  if (!multigridAvailable()) GTEST_SKIP() << "built without hypre";
  const SparseMatrix A = gridLaplacian(80);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 2.0);
  auto solver = makeLinearSolver({LinearSolverKind::Multigrid, 1e-9, 1000});
  std::vector<long> iterations;
  for (int k = 0; k < 3; ++k) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
    const SolveReport r = solver->solve(A, b, x);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_LT((b - A * x).norm(), 1e-9 * b.norm());
    iterations.push_back(r.iterations);
    solver->unknownsChanged();
  }
  std::printf("classical %ld, then aggressive %ld and %ld iterations\n", iterations[0], iterations[1], iterations[2]);
  EXPECT_GT(iterations[1], iterations[0]);
  EXPECT_EQ(iterations[2], iterations[1]);
  EXPECT_LT(iterations[1], 4 * iterations[0]);
}

// A vector system told its components (x, then y) is coarsened one component at a time:
// fewer iterations than one hierarchy across both, the same solution; and auto hands the
// components on to the multigrid it picks.
TEST(Multigrid, CoarsensEachComponentOfAVectorSystemApart) {
  if (!multigridAvailable()) GTEST_SKIP() << "built without hypre";
  const SparseMatrix A = pairTermSystem(60, 100.0);
  const Eigen::Index m = A.rows() / 2;
  std::vector<int> components(A.rows(), 1);
  std::fill_n(components.begin(), m, 0);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 2.0);
  const auto run = [&](LinearSolverOptions options, bool told) {
    auto solver = makeLinearSolver(options);
    if (told) solver->setComponents(components);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
    const SolveReport r = solver->solve(A, b, x);
    EXPECT_TRUE(r.ok) << r.message;
    EXPECT_LT((b - A * x).norm(), 1e-9 * b.norm());
    EXPECT_STREQ(solver->methodFor(A.rows()), "amg");
    return r.iterations;
  };
  const LinearSolverOptions amg{LinearSolverKind::Multigrid, 1e-9, 1000};
  LinearSolverOptions automatic{LinearSolverKind::Auto, 1e-9, 1000, 0.0};  // crossover 0: multigrid
  automatic.smallestJudged = 0;
  const long across = run(amg, false), apart = run(amg, true), throughAuto = run(automatic, true);
  std::printf("pair-term system of %ld unknowns: %ld iterations in one hierarchy, %ld by component (%ld through auto)\n",
              static_cast<long>(A.rows()), across, apart, throughAuto);
  EXPECT_LT(apart, across);
  EXPECT_EQ(throughAuto, apart);
}

// A solver that solves on the matrix's own arrays (amg, and auto when it picks amg) takes
// them: the matrix keeps only its size, and the solves from it agree with those of a
// solver that copied the matrix. The direct and CG solvers decline and leave it whole.
TEST(Multigrid, SolvesOnTheArraysOfAMatrixItHasTaken) {
  if (!multigridAvailable()) GTEST_SKIP() << "built without hypre";
  const SparseMatrix A = pairTermSystem(40, 100.0);  // a vector system: rows of mixed order
  const Eigen::MatrixXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 2.0);
  const LinearSolverOptions amg{LinearSolverKind::Multigrid, 1e-10, 1000};
  auto copying = makeLinearSolver(amg);
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(A.rows(), 1);
  const SolveReport reference = copying->solveColumns(A, b, expected);
  ASSERT_TRUE(reference.ok) << reference.message;
  LinearSolverOptions automatic{LinearSolverKind::Auto, 1e-10, 1000, 0.0};  // crossover 0: multigrid
  automatic.smallestJudged = 0;
  for (const LinearSolverOptions& options : {amg, automatic}) {
    auto solver = makeLinearSolver(options);
    SparseMatrix taken = A;
    ASSERT_TRUE(solver->takeMatrix(taken));
    EXPECT_EQ(taken.rows(), A.rows());
    EXPECT_EQ(taken.nonZeros(), 0);
    for (int solve = 0; solve < 2; ++solve) {
      Eigen::MatrixXd x = Eigen::MatrixXd::Zero(A.rows(), 1);
      const SolveReport r = solver->solveColumns(taken, b, x, true);
      ASSERT_TRUE(r.ok) << r.message;
      EXPECT_LT((b - A * x).norm(), 1e-10 * b.norm()) << nameOf(options.kind) << ", solve " << solve;
      EXPECT_LT((x - expected).norm(), 1e-8 * expected.norm());
      EXPECT_NEAR(r.iterations, reference.iterations, 1);
    }
  }
  SparseMatrix kept = A;
  EXPECT_FALSE(makeLinearSolver({LinearSolverKind::Cholmod})->takeMatrix(kept));
  EXPECT_FALSE(makeLinearSolver({LinearSolverKind::ConjugateGradient})->takeMatrix(kept));
  EXPECT_EQ(kept.nonZeros(), A.nonZeros());
}

// A hierarchy that served one solve, after one that did too, goes with its matrix: a
// renumbered system that follows (the unknowns not reported changed) gets a new one, not
// the stale one. A hierarchy that served several solves stays, stale on such a system.
TEST(Multigrid, DropsAHierarchyOfSingleSolvesWithItsMatrix) {
  if (!multigridAvailable()) GTEST_SKIP() << "built without hypre";
  const SparseMatrix A = gridLaplacian(80);
  const SparseMatrix B = renumbered(A);
  auto single = makeLinearSolver({LinearSolverKind::Multigrid, 1e-9, 1000});
  iterationsFromZero(*single, A);
  single->unknownsChanged();
  const long aggressive = iterationsFromZero(*single, A);  // the second single-solve hierarchy
  single->releaseMatrix();
  const long afterRelease = iterationsFromZero(*single, B);
  auto repeated = makeLinearSolver({LinearSolverKind::Multigrid, 1e-9, 1000});
  const long first = iterationsFromZero(*repeated, A);
  iterationsFromZero(*repeated, A);
  repeated->releaseMatrix();
  const long stale = iterationsFromZero(*repeated, B);
  std::printf("single solves: %ld, after the release on renumbered rows %ld; repeated: %ld, stale %ld iterations\n",
              aggressive, afterRelease, first, stale);
  EXPECT_LE(afterRelease, aggressive + 1);
  EXPECT_GT(stale, 2 * first);
}

// A kept hierarchy is judged against solves to the same tolerance: a step's loose Uzawa
// solves take a few iterations, its last one many more, and that is no sign of age. The
// probe: a renumbered system after them finds the hierarchy still kept (stale on its rows).
TEST(Multigrid, JudgesAKeptHierarchyBySolvesToTheSameTolerance) {
  if (!multigridAvailable()) GTEST_SKIP() << "built without hypre";
  const SparseMatrix A = gridLaplacian(80);
  const SparseMatrix B = renumbered(A);
  auto solver = makeLinearSolver({LinearSolverKind::Multigrid, 1e-1, 1000});
  const long loose = iterationsFromZero(*solver, A);
  solver->setTolerance(1e-9);
  const long tight = iterationsFromZero(*solver, A);
  const long probe = iterationsFromZero(*solver, B);
  std::printf("to 1e-1 %ld, to 1e-9 %ld iterations on the same hierarchy; renumbered rows then %ld\n", loose, tight,
              probe);
  ASSERT_GT(tight, 2 * loose + 2) << "the tight solve must look aged against the loose one";
  EXPECT_GT(probe, 2 * tight) << "the hierarchy was dropped after the tight solve";
}

TEST(AutoSolver, DefaultIsAuto) {
  EXPECT_EQ(LinearSolverOptions{}.kind, LinearSolverKind::Auto);
  EXPECT_EQ(std::string(nameOf(LinearSolverKind::Multigrid)), "amg");
}

}  // namespace
}  // namespace fibermps
