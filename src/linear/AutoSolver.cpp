// "auto": each system goes to CHOLMOD when its factor is cheap and to multigrid (or, in a
// build without hypre, conjugate gradients) otherwise. What a factor costs depends on the
// domain's shape as much as on its size (the T-bifurcation's systems factor in under 2000
// operations per unknown, a square of 1e4 particles in over 10 000), so the choice is made
// on the factor itself: the first system of a new size gets CHOLMOD's symbolic analysis
// (its ordering and the count of the factor's operations, no numeric factor), and if the
// factor would take more than `crossover` operations per unknown, systems of about that
// size (within a factor kSizeClass) go to multigrid. Systems under smallestJudged unknowns
// are always factored, systems from largestDirect never are (their factor would take
// minutes and GiB).
// Counted, not timed: the same scene picks the same solvers on any machine.
#include <algorithm>
#include <cmath>

#include "linear/SolverFactories.h"

namespace fibermps {
namespace {

constexpr double kSizeClass = 1.25;

class AutoSolver final : public LinearSolver {
 public:
  explicit AutoSolver(const LinearSolverOptions& options) : options_(options) {
    // A crossover of 0: no factor is cheap enough, so every size from smallestJudged goes
    // to multigrid without a symbolic analysis to judge it.
    if (options_.crossover <= 0.0) options_.largestDirect = std::min(options_.largestDirect, options_.smallestJudged);
  }
  const char* name() const override { return "auto"; }
  bool factors(const SparseMatrix& A) override {
    decideFor(A);
    return direct(A.rows());
  }
  const char* methodFor(Eigen::Index unknowns) const override {
    if (direct(unknowns)) return "cholmod";
    return multigridAvailable() ? "amg" : "cg";
  }
  SolveReport solve(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    return pick(A).solve(A, b, x);
  }
  SolveReport solveColumns(const SparseMatrix& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& X,
                           bool sameMatrix) override {
    return pick(A).solveColumns(A, B, X, sameMatrix);
  }
  void releaseMatrix() override {
    if (iterative_) iterative_->releaseMatrix();
  }
  bool takeMatrix(SparseMatrix& A) override { return pick(A).takeMatrix(A); }
  void unknownsChanged() override {
    if (iterative_) iterative_->unknownsChanged();
  }
  void setComponents(const std::vector<int>& componentOfUnknown) override {
    components_ = componentOfUnknown;
    if (iterative_) iterative_->setComponents(components_);
  }
  void setNodes(const std::vector<int>& nodeOfUnknown) override { cholmod().setNodes(nodeOfUnknown); }
  void setTolerance(double tolerance) override {
    options_.tolerance = tolerance;
    if (iterative_) iterative_->setTolerance(tolerance);
  }

 private:
  // Whether a system of this size is factored, as far as the last decision knows.
  bool direct(Eigen::Index unknowns) const {
    if (unknowns < options_.smallestJudged) return true;
    if (unknowns >= options_.largestDirect) return false;
    return undecided(unknowns) || directDecided_;  // undecided: judged on its first system
  }
  // A size between the bounds that the last judgement does not cover.
  bool undecided(Eigen::Index unknowns) const {
    const bool sameClass = decidedAt_ > 0 && unknowns <= kSizeClass * decidedAt_ && unknowns * kSizeClass >= decidedAt_;
    return unknowns >= options_.smallestJudged && unknowns < options_.largestDirect && !sameClass;
  }
  // Judges A's size unless it is decided already.
  void decideFor(const SparseMatrix& A) {
    const Eigen::Index unknowns = A.rows();
    if (!undecided(unknowns)) return;
    decidedAt_ = unknowns;
    const double operations = cholmod().analysedOperationsPerUnknown(A);
    directDecided_ = operations >= 0.0 && operations < options_.crossover;
  }
  LinearSolver& pick(const SparseMatrix& A) {
    decideFor(A);
    if (direct(A.rows())) return cholmod();
    if (!iterative_) {
      iterative_ = makeMultigridSolver(options_);
      if (!iterative_) iterative_ = makeConjugateGradientSolver(options_.tolerance, options_.maxIterations);
      iterative_->setComponents(components_);
    }
    return *iterative_;
  }
  DirectSolver& cholmod() {
    if (!direct_) direct_ = makeCholmodSolver();
    return *direct_;
  }

  LinearSolverOptions options_;
  std::unique_ptr<DirectSolver> direct_;
  std::unique_ptr<LinearSolver> iterative_;
  std::vector<int> components_;  // setComponents', for an iterative solver made later
  Eigen::Index decidedAt_ = 0;  // the size of the last judged factor
  bool directDecided_ = true;
};

}  // namespace

std::string describe(const LinearSolverOptions& options) {
  if (options.kind != LinearSolverKind::Auto) return nameOf(options.kind);
  const std::string iterative = multigridAvailable() ? "amg" : "cg";
  if (options.crossover <= 0.0)
    return "auto: cholmod under " + std::to_string(options.smallestJudged) + " unknowns, " + iterative + " from there";
  return std::string("auto: cholmod while a factor takes under ") + std::to_string(static_cast<long>(options.crossover)) +
         " operations per unknown, " + iterative + " otherwise and from " +
         std::to_string(options.largestDirect) + " unknowns";
}

std::unique_ptr<LinearSolver> makeLinearSolver(const LinearSolverOptions& options) {
  switch (options.kind) {
    case LinearSolverKind::Cholmod: return makeCholmodSolver();
    case LinearSolverKind::ConjugateGradient: return makeConjugateGradientSolver(options.tolerance, options.maxIterations);
    case LinearSolverKind::Multigrid:
      if (auto amg = makeMultigridSolver(options)) return amg;
      break;  // the scene loader refuses "amg" in such a build; a direct request gets auto
    case LinearSolverKind::Auto: break;
  }
  return std::make_unique<AutoSolver>(options);
}

}  // namespace fibermps
