// Sparse Cholesky through Eigen's CholmodSupport (SuiteSparse). The pattern changes as
// particles move, so the analysis is redone for every new matrix; asked again with the
// same matrix (the implicit viscosity solves one matrix for two components and every
// Uzawa iteration of a step) it reuses the factor: one comparison of the arrays instead.
// Simplicial, not supernodal: these 2D particle matrices (1e4 unknowns, ~20 per row) make
// small supernodes, where the supernodal path's BLAS calls cost more than they save (the
// T-bifurcation's first 0.06 s: predictor 9.1 s supernodal, 6.1 s simplicial).
#include <algorithm>

#include <Eigen/CholmodSupport>

#include "mps/LinearSolver.h"

namespace fibermps {
namespace {

class CholmodSolver final : public LinearSolver {
 public:
  CholmodSolver() { llt_.cholmod().print = 0; }
  const char* name() const override { return "cholmod"; }
  SolveReport solve(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    SolveReport report;
    report.iterations = 1;
    if (!sameAsFactored(A)) {
      factored_ = false;
      llt_.compute(A);
      if (llt_.info() != Eigen::Success) {
        report.ok = false;
        report.message = "CHOLMOD factorization failed (matrix not positive definite)";
        return report;
      }
      last_ = A;
      last_.makeCompressed();
      factored_ = true;
    }
    x = llt_.solve(b);
    const double bNorm = b.norm();
    report.residual = bNorm > 0.0 ? (b - A * x).norm() / bNorm : 0.0;
    return report;
  }

 private:
  Eigen::CholmodSimplicialLLT<SparseMatrix, Eigen::Lower> llt_;
  SparseMatrix last_;  // the matrix llt_ holds the factor of
  bool factored_ = false;

  bool sameAsFactored(const SparseMatrix& A) const {
    if (!factored_ || !A.isCompressed() || A.rows() != last_.rows() || A.cols() != last_.cols() ||
        A.nonZeros() != last_.nonZeros())
      return false;
    const auto nnz = A.nonZeros();
    return std::equal(A.outerIndexPtr(), A.outerIndexPtr() + A.outerSize() + 1, last_.outerIndexPtr()) &&
           std::equal(A.innerIndexPtr(), A.innerIndexPtr() + nnz, last_.innerIndexPtr()) &&
           std::equal(A.valuePtr(), A.valuePtr() + nnz, last_.valuePtr());
  }
};

}  // namespace

std::unique_ptr<LinearSolver> makeCholmodSolver() { return std::make_unique<CholmodSolver>(); }

}  // namespace fibermps
