#pragma once
// The one interface behind which the sparse symmetric positive-definite solvers sit
// (pressure Poisson now, implicit viscosity later). Chosen by name in the scene.
#include <memory>
#include <string>

#include <Eigen/Sparse>

#include "core/Parallel.h"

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
  // Solves A x = b; x holds the initial guess on entry (iterative solvers use it).
  virtual SolveReport solve(const SparseMatrix& A, const Eigen::VectorXd& b,
                            Eigen::VectorXd& x) = 0;
};

// "cg" (Jacobi-preconditioned conjugate gradients, warm-started) or "cholmod".
std::unique_ptr<LinearSolver> makeLinearSolver(const std::string& name, double tolerance,
                                               int maxIterations);
bool isKnownLinearSolver(const std::string& name);

}  // namespace fibermps
