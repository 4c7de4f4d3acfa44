// Jacobi-preconditioned conjugate gradients (Eigen), warm-started from x.
#include <Eigen/IterativeLinearSolvers>

#include "linear/LinearSolver.h"

namespace fibermps {
namespace {

class ConjugateGradientSolver final : public LinearSolver {
 public:
  ConjugateGradientSolver(double tolerance, int maxIterations) {
    cg_.setTolerance(tolerance);
    cg_.setMaxIterations(maxIterations);
  }
  const char* name() const override { return "cg"; }
  void setTolerance(double tolerance) override { cg_.setTolerance(tolerance); }
  SolveReport solve(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    SolveReport report;
    cg_.compute(A);
    x = cg_.solveWithGuess(b, x);
    report.iterations = cg_.iterations();
    report.residual = cg_.error();
    if (cg_.info() != Eigen::Success) {
      report.ok = false;
      report.message = "conjugate gradients did not converge in " +
                       std::to_string(cg_.iterations()) + " iterations (relative residual " +
                       std::to_string(cg_.error()) + ")";
    }
    return report;
  }

 private:
  Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper,
                           Eigen::DiagonalPreconditioner<double>>
      cg_;
};

}  // namespace

std::unique_ptr<LinearSolver> makeConjugateGradientSolver(double tolerance, int maxIterations) {
  return std::make_unique<ConjugateGradientSolver>(tolerance, maxIterations);
}

}  // namespace fibermps
