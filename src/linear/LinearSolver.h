#pragma once
// The one interface behind which the sparse symmetric positive-definite solvers sit (the
// pressure Poisson system and the implicit viscosity's). Chosen by name in the scene.
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Sparse>

#include "core/Parallel.h"
#include "linear/SolverKind.h"

namespace fibermps {

using SparseMatrix = Eigen::SparseMatrix<double>;

// One entry for SparseMatrix::setFromTriplets (duplicates are summed). Unlike
// Eigen::Triplet it is trivial, so a GatheredRows of them grows without being zeroed.
struct MatrixEntry {
  int r, c;
  double v;
  MatrixEntry() = default;
  MatrixEntry(int row, int col, double value) : r(row), c(col), v(value) {}
  int row() const { return r; }
  int col() const { return c; }
  double value() const { return v; }
};
using MatrixEntries = GatheredRows<MatrixEntry>;

struct SolveReport {
  long iterations = 0;    // 1 for a direct solve
  double residual = 0.0;  // relative residual |b - Ax| / |b| (iterative; a direct solve leaves 0)
  bool ok = true;
  std::string message;
};

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  virtual const char* name() const = 0;
  // Whether A is factored (a direct solve): solving with the same matrix again then only
  // substitutes, so a caller may split a system into solves with one matrix. "auto" makes
  // its choice for A's size here, and keeps it for the solves that follow.
  virtual bool factors(const SparseMatrix& A) {
    (void)A;
    return false;
  }
  // The method that solves a system of this many unknowns ("auto" answers for its pick).
  virtual const char* methodFor(Eigen::Index unknowns) const {
    (void)unknowns;
    return name();
  }
  // Drops the copy of the last matrix the solver keeps, once the caller is done with that
  // matrix; what serves later matrices (amg's hierarchy) stays, unless the last ones served
  // one solve each.
  virtual void releaseMatrix() {}
  // Takes A's entries ahead of the solves (amg: hypre solves on A's own arrays) and says
  // whether it did: then A keeps only its size, and the solves that follow with sameMatrix
  // read no more of it. false (the default): A is left whole, the solves need it.
  virtual bool takeMatrix(SparseMatrix& A) {
    (void)A;
    return false;
  }
  // The next system's unknowns are not those of the last one (other particles, or the same
  // re-sorted): what the solver keeps of earlier matrices (amg's hierarchy) would serve
  // the wrong rows, and is dropped.
  virtual void unknownsChanged() {}
  // The component each unknown of the next systems stands for (0, 1, ...: a velocity's x
  // and y, a rigid body's rotation); empty: one. Multigrid coarsens and interpolates each
  // component apart (hypre's unknown approach), which the vector systems need; the other
  // methods ignore it.
  virtual void setComponents(const std::vector<int>& componentOfUnknown) { (void)componentOfUnknown; }
  // The node each unknown of the next systems belongs to (the unknowns of one particle: its
  // x and y velocity, which have the same neighbours); empty: each its own. CHOLMOD orders
  // the graph of the nodes instead of the unknowns; the other methods ignore it.
  virtual void setNodes(const std::vector<int>& nodeOfUnknown) { (void)nodeOfUnknown; }
  // The relative residual |b - Ax| / |b| the iterative methods stop at from the next solve
  // on; a direct solve ignores it.
  virtual void setTolerance(double tolerance) { (void)tolerance; }
  // Solves A x = b; x holds the initial guess on entry (iterative solvers use it).
  virtual SolveReport solve(const SparseMatrix& A, const Eigen::VectorXd& b,
                            Eigen::VectorXd& x) = 0;
  // A X = B for each column (X holds the initial guesses); a direct solver does them in one
  // pass over its factor. sameMatrix: the caller's word that A is the matrix of its last
  // call, unchanged (a direct solver then skips comparing it with the one it factored).
  virtual SolveReport solveColumns(const SparseMatrix& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& X,
                                   bool sameMatrix = false) {
    SolveReport total;
    total.iterations = 0;
    Eigen::VectorXd b, x;
    for (Eigen::Index c = 0; c < B.cols(); ++c) {
      b = B.col(c);
      x = X.col(c);
      const SolveReport r = solveColumn(A, b, x, sameMatrix || c > 0);
      X.col(c) = x;
      total.iterations += r.iterations;
      total.residual = std::max(total.residual, r.residual);
      if (!r.ok) return r;
    }
    return total;
  }

 protected:
  // One column of solveColumns; sameMatrix: A is the matrix of the previous solve (a
  // solver that keeps something of a matrix may reuse it).
  virtual SolveReport solveColumn(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                  bool sameMatrix) {
    (void)sameMatrix;
    return solve(A, b, x);
  }
};

struct LinearSolverOptions {
  LinearSolverKind kind = LinearSolverKind::Auto;
  double tolerance = 1e-8;  // relative residual |b - Ax| / |b| of the iterative methods
  int maxIterations = 2000;
  // auto (linear/AutoSolver.cpp): a system whose factor takes more than this many
  // operations per unknown goes to multigrid, as does every one from largestDirect
  // unknowns. The fluid step sets each system's own (mps/SystemSolverOptions.h).
  double crossover = 16000.0;
  long largestDirect = 200000;
  long smallestJudged = 2000;  // below this many unknowns auto always factors
  // amg: keep a multigrid hierarchy for later matrices while they converge in few more
  // iterations than the one it was built on (false: a new hierarchy for every matrix).
  bool reuseHierarchy = true;
};

std::unique_ptr<LinearSolver> makeLinearSolver(const LinearSolverOptions& options);
// Whether this build has the multigrid solver (hypre); without it "amg" is refused and
// "auto" takes conjugate gradients above the crossover.
bool multigridAvailable();
// The choice in words, for `fibermps check`: "cholmod", or for auto which method takes
// which sizes.
std::string describe(const LinearSolverOptions& options);

}  // namespace fibermps
