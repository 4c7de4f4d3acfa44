// Sparse Cholesky through Eigen's CholmodSupport (SuiteSparse). The pattern changes as
// particles move, so the analysis is redone for every new matrix; asked again with the
// same matrix (the implicit viscosity solves one matrix for two components and every
// Uzawa iteration of a step) it reuses the factor: one comparison of the arrays instead.
// No residual is computed (a product with the matrix per solve, 3 % of a T-bifurcation
// step): a factor that failed is reported by CHOLMOD, and a non-finite solution is caught
// by the step's checks.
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
  bool factorsMatrix() const override { return true; }
  SolveReport solve(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    SolveReport report = factor(A);
    if (report.ok) x = llt_.solve(b);
    return report;
  }
  SolveReport solveColumns(const SparseMatrix& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& X,
                           bool sameMatrix) override {
    SolveReport report;
    report.iterations = 1;
    if (!(sameMatrix && factored_)) report = factor(A);
    if (report.ok) X = llt_.solve(B);
    return report;
  }

 private:
  // Factors A unless it is the matrix already factored.
  SolveReport factor(const SparseMatrix& A) {
    if (!A.isCompressed()) {  // sameAsFactored reads compressed columns
      SparseMatrix compressed = A;
      compressed.makeCompressed();
      return factor(compressed);
    }
    SolveReport report;
    report.iterations = 1;
    if (!sameAsFactored(A)) {
      factored_ = false;
      lower_ = A.triangularView<Eigen::Lower>();
      lower_.makeCompressed();  // already is; sameAsFactored relies on it
      llt_.compute(lower_);
      if (llt_.info() != Eigen::Success) {
        report.ok = false;
        report.message = "CHOLMOD factorization failed (matrix not positive definite)";
        return report;
      }
      factored_ = true;
    }
    return report;
  }

  Eigen::CholmodSimplicialLLT<SparseMatrix, Eigen::Lower> llt_;
  // The lower triangle of the matrix llt_ holds the factor of: all that CHOLMOD reads
  // (given the whole matrix it copied and transposed both halves in every analysis and
  // factorization), and all a symmetric matrix needs to be recognised when asked again.
  SparseMatrix lower_;
  bool factored_ = false;

  // Column-major with sorted rows, compressed (solve() sees to it), so each column's lower
  // part is a suffix: compared in place, without a copy for each of a step's solves.
  static const int* lowerBegin(const SparseMatrix& A, Eigen::Index column) {
    const int* first = A.innerIndexPtr() + A.outerIndexPtr()[column];
    const int* last = A.innerIndexPtr() + A.outerIndexPtr()[column + 1];
    return std::lower_bound(first, last, static_cast<int>(column));
  }

  bool sameAsFactored(const SparseMatrix& A) const {
    if (!factored_ || A.rows() != lower_.rows() || A.cols() != lower_.cols()) return false;
    for (Eigen::Index c = 0; c < A.cols(); ++c) {
      const int* first = lowerBegin(A, c);
      const Eigen::Index from = first - A.innerIndexPtr(), to = A.outerIndexPtr()[c + 1];
      const Eigen::Index mine = lower_.outerIndexPtr()[c];
      if (to - from != lower_.outerIndexPtr()[c + 1] - mine ||
          !std::equal(A.innerIndexPtr() + from, A.innerIndexPtr() + to, lower_.innerIndexPtr() + mine) ||
          !std::equal(A.valuePtr() + from, A.valuePtr() + to, lower_.valuePtr() + mine))
        return false;
    }
    return true;
  }
};

}  // namespace

std::unique_ptr<LinearSolver> makeCholmodSolver() { return std::make_unique<CholmodSolver>(); }

}  // namespace fibermps
