// Conjugate gradients preconditioned by one V-cycle of hypre's BoomerAMG (classical AMG:
// HMIS coarsening, extended+i interpolation, Gauss-Seidel smoothing), so the iterations
// stay about constant as the system grows. Warm-started from x.
//
// Building the hierarchy costs about as much as a solve. A hierarchy is kept for later
// matrices (the particles move little in a step) while they converge in at most
// kReuseIterationGrowth times the iterations of its first solve to the same tolerance,
// plus two (a step's loose Uzawa solves and its tight last one are judged apart): the
// solve always runs the current matrix, and the V-cycle's finest smoothing uses it too,
// only the coarse levels are old. A solve that fails on a kept hierarchy is redone on a
// new one. A hierarchy is dropped when the caller says the unknowns changed
// (unknownsChanged): the same number of rows may stand for other particles.
//
// When the last hierarchy served a single solve (a free-surface flow's pressure system,
// whose unknowns change every step), the next is coarsened aggressively on its first
// level (multipass interpolation): its setup costs about 0.4 of the classical one's and
// its solves about twice the iterations, 30 % less in all for such a system; a hierarchy
// that serves several solves stays classical.
//
// A vector system (setComponents) is coarsened and interpolated one component at a time
// (hypre's unknown approach): coupled x and y in one hierarchy took about twice the
// iterations.
//
// hypre is built with MPI: each system is one process's (MPI_COMM_SELF). When no launcher
// started MPI, this file initialises it for the process and finalises it at exit.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <string>
#include <vector>

#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <_hypre_parcsr_mv.h>
#include <mpi.h>

#include "linear/LinearSolver.h"

namespace fibermps {
namespace {

static_assert(sizeof(HYPRE_Int) == sizeof(SparseMatrix::StorageIndex), "hypre's and Eigen's indices differ");
static_assert(sizeof(HYPRE_BigInt) == sizeof(SparseMatrix::StorageIndex), "hypre's and Eigen's indices differ");

constexpr double kReuseIterationGrowth = 1.5;

void finalizeMpi() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

bool startMpi(std::string& problem) {
  static std::string why = [] {
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (initialized) return std::string();
    int provided = 0;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
      return std::string("MPI_Init failed: hypre's multigrid needs MPI (Open MPI) to start");
    std::atexit(finalizeMpi);
    return std::string();
  }();
  problem = why;
  return why.empty();
}

// Row numbers 0 .. n-1, as hypre's IJ interface takes them.
std::vector<HYPRE_BigInt> rowNumbers(int n) {
  std::vector<HYPRE_BigInt> rows(n);
  std::iota(rows.begin(), rows.end(), HYPRE_BigInt(0));
  return rows;
}

// hypre's matrix of an Eigen one. A is symmetric with both triangles stored, so its
// compressed columns read as compressed rows. Every row is this process's, all of it in
// the diagonal block: given those exact sizes hypre writes the entries straight into its
// compressed rows (given only row sizes it first copies them into a buffer per row, one
// more copy of the matrix at the peak).
class HypreMatrix {
 public:
  explicit HypreMatrix(const SparseMatrix& A) {
    const HYPRE_BigInt last = static_cast<HYPRE_BigInt>(A.rows()) - 1;
    HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, last, 0, last, &ij_);
    HYPRE_IJMatrixSetObjectType(ij_, HYPRE_PARCSR);
    const int n = static_cast<int>(A.rows());
    std::vector<HYPRE_Int> counts(n);
    const std::vector<HYPRE_BigInt> rows = rowNumbers(n);
    for (int r = 0; r < n; ++r) counts[r] = A.outerIndexPtr()[r + 1] - A.outerIndexPtr()[r];
    const std::vector<HYPRE_Int> offDiagonalBlock(n, 0);
    HYPRE_IJMatrixSetDiagOffdSizes(ij_, counts.data(), offDiagonalBlock.data());
    HYPRE_IJMatrixInitialize(ij_);
    HYPRE_IJMatrixSetValues(ij_, n, counts.data(), rows.data(), A.innerIndexPtr(), A.valuePtr());
    HYPRE_IJMatrixAssemble(ij_);
    HYPRE_IJMatrixGetObject(ij_, reinterpret_cast<void**>(&parcsr_));
  }
  // hypre's matrix over A's own arrays, taken from A, which keeps only its size: no copy.
  // hypre wants each row's diagonal first (its smoothers read it there): swapped to the
  // front, the rest of the row in its order. Built on hypre's ParCSR internals (the IJ
  // interface always copies); hypre does not own the arrays, owned_ does.
  explicit HypreMatrix(SparseMatrix&& A) {
    const int n = static_cast<int>(A.rows());
    owned_.swap(A);
    A.resize(n, n);
    int* start = owned_.outerIndexPtr();
    int* column = owned_.innerIndexPtr();
    double* value = owned_.valuePtr();
    for (int r = 0; r < n; ++r)
      for (int k = start[r]; k < start[r + 1]; ++k)
        if (column[k] == r) {
          std::swap(column[k], column[start[r]]);
          std::swap(value[k], value[start[r]]);
          break;
        }
    HYPRE_BigInt rowStarts[2] = {0, n};
    auto* matrix = hypre_ParCSRMatrixCreate(MPI_COMM_SELF, n, n, rowStarts, rowStarts, 0,
                                            static_cast<HYPRE_Int>(owned_.nonZeros()), 0);
    hypre_CSRMatrix* diagonalBlock = hypre_ParCSRMatrixDiag(matrix);
    hypre_CSRMatrixI(diagonalBlock) = start;
    hypre_CSRMatrixJ(diagonalBlock) = column;
    hypre_CSRMatrixData(diagonalBlock) = value;
    hypre_CSRMatrixOwnsData(diagonalBlock) = 0;
    hypre_CSRMatrixInitialize(hypre_ParCSRMatrixOffd(matrix));  // its row starts, no entries
    hypre_ParCSRMatrixSetNumNonzeros(matrix);
    hypre_ParCSRMatrixSetDNumNonzeros(matrix);
    parcsr_ = reinterpret_cast<HYPRE_ParCSRMatrix>(matrix);
  }
  ~HypreMatrix() {
    if (ij_) {
      HYPRE_IJMatrixDestroy(ij_);
      return;
    }
    // hypre frees a block's row starts even when it does not own the data: ours.
    hypre_CSRMatrix* diagonalBlock = hypre_ParCSRMatrixDiag(reinterpret_cast<hypre_ParCSRMatrix*>(parcsr_));
    hypre_CSRMatrixI(diagonalBlock) = nullptr;
    hypre_CSRMatrixJ(diagonalBlock) = nullptr;
    hypre_CSRMatrixData(diagonalBlock) = nullptr;
    hypre_ParCSRMatrixDestroy(reinterpret_cast<hypre_ParCSRMatrix*>(parcsr_));
  }
  HypreMatrix(const HypreMatrix&) = delete;
  HypreMatrix& operator=(const HypreMatrix&) = delete;
  HYPRE_ParCSRMatrix get() const { return parcsr_; }

 private:
  HYPRE_IJMatrix ij_ = nullptr;  // the copy's; none over taken arrays
  HYPRE_ParCSRMatrix parcsr_ = nullptr;
  SparseMatrix owned_;  // the taken arrays
};

class HypreVector {
 public:
  explicit HypreVector(const Eigen::VectorXd& v) {
    const int n = static_cast<int>(v.size());
    HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n - 1, &ij_);
    HYPRE_IJVectorSetObjectType(ij_, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(ij_);
    HYPRE_IJVectorSetValues(ij_, n, rowNumbers(n).data(), v.data());
    HYPRE_IJVectorAssemble(ij_);
    HYPRE_IJVectorGetObject(ij_, reinterpret_cast<void**>(&par_));
  }
  ~HypreVector() { HYPRE_IJVectorDestroy(ij_); }
  HypreVector(const HypreVector&) = delete;
  HypreVector& operator=(const HypreVector&) = delete;
  HYPRE_ParVector get() const { return par_; }
  void copyTo(Eigen::VectorXd& v) const {
    const int n = static_cast<int>(v.size());
    HYPRE_IJVectorGetValues(ij_, n, rowNumbers(n).data(), v.data());
  }

 private:
  HYPRE_IJVector ij_ = nullptr;
  HYPRE_ParVector par_ = nullptr;
};

// The preconditioner's setup when a kept hierarchy serves a new matrix: nothing to do.
HYPRE_Int keepHierarchy(HYPRE_Solver, HYPRE_Matrix, HYPRE_Vector, HYPRE_Vector) { return 0; }

class MultigridSolver final : public LinearSolver {
 public:
  explicit MultigridSolver(const LinearSolverOptions& options)
      : tolerance_(options.tolerance), maxIterations_(options.maxIterations), reuse_(options.reuseHierarchy) {}
  ~MultigridSolver() override { dropHierarchy(); }
  const char* name() const override { return "amg"; }

  SolveReport solve(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    return solveOne(A, b, x, false);
  }
  // The kept hierarchy does not refer to it: each V-cycle takes its finest operator from
  // the solve's matrix. A hierarchy that served one solve, after one that did too (a
  // system whose unknowns change every step), goes with it: the next matrix will not keep
  // it, and it is not held through the rest of the step.
  void releaseMatrix() override {
    matrix_.reset();
    if (served_ == 1 && lastServed_ == 1) dropHierarchy();
  }
  bool takeMatrix(SparseMatrix& A) override {
    std::string problem;
    if (A.rows() == 0 || !A.isCompressed() || !startMpi(problem)) return false;
    matrix_.reset();
#if HYPRE_RELEASE_NUMBER >= 22600  // the ParCSR internals as checked on hypre 2.26
    matrix_ = std::make_unique<HypreMatrix>(std::move(A));
#else  // an older hypre: a copy, and A's entries freed after it
    const Eigen::Index size = A.rows();
    matrix_ = std::make_unique<HypreMatrix>(static_cast<const SparseMatrix&>(A));
    SparseMatrix(size, size).swap(A);
#endif
    return true;
  }
  void unknownsChanged() override { dropHierarchy(); }
  void setTolerance(double tolerance) override { tolerance_ = tolerance; }
  void setComponents(const std::vector<int>& componentOfUnknown) override {
    if (componentOfUnknown == components_) return;
    components_ = componentOfUnknown;
    dropHierarchy();  // built for the old components
  }

 protected:
  SolveReport solveColumn(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                          bool sameMatrix) override {
    return solveOne(A, b, x, sameMatrix && matrix_ != nullptr);
  }

 private:
  SolveReport solveOne(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x, bool sameMatrix) {
    SolveReport report;
    if (!startMpi(report.message)) {
      report.ok = false;
      return report;
    }
    if (A.rows() == 0) return report;
    if (!A.isCompressed()) {
      SparseMatrix compressed = A;
      compressed.makeCompressed();
      return solveOne(compressed, b, x, false);
    }
    if (!sameMatrix) {  // the old copy goes first: two would be held at once at the peak
      matrix_.reset();
      matrix_ = std::make_unique<HypreMatrix>(A);
    }
    const bool fresh = !hierarchy_ || hierarchyRows_ != A.rows() || !reuse_;
    if (fresh) buildHierarchy(A.rows());
    report = runCg(b, x, fresh ? HYPRE_PtrToSolverFcn(HYPRE_BoomerAMGSetup) : HYPRE_PtrToSolverFcn(keepHierarchy));
    ++served_;
    if (fresh) hierarchyRows_ = A.rows();
    const long* baseline = baselineIterations();
    if (!baseline) {  // the first solve to this tolerance on the hierarchy sets its mark
      if (report.ok) baseline_.emplace_back(tolerance_, report.iterations);
      if (report.ok || fresh) return report;
    }
    const bool aged = baseline && report.iterations > kReuseIterationGrowth * *baseline + 2;
    if (report.ok && !aged) return report;
    // The kept hierarchy no longer serves: the next matrix gets a new one, and a failed
    // solve is redone on it now.
    dropHierarchy();
    if (report.ok) return report;
    const long spent = report.iterations;
    buildHierarchy(A.rows());
    report = runCg(b, x, HYPRE_PtrToSolverFcn(HYPRE_BoomerAMGSetup));
    served_ = 1;
    hierarchyRows_ = A.rows();
    if (report.ok) baseline_.emplace_back(tolerance_, report.iterations);
    report.iterations += spent;
    return report;
  }

  void buildHierarchy(Eigen::Index rows) {
    dropHierarchy();
    HYPRE_BoomerAMGCreate(&hierarchy_);
    HYPRE_BoomerAMGSetPrintLevel(hierarchy_, 0);
    HYPRE_BoomerAMGSetMaxIter(hierarchy_, 1);  // one V-cycle per application
    HYPRE_BoomerAMGSetTol(hierarchy_, 0.0);
    HYPRE_BoomerAMGSetCoarsenType(hierarchy_, 10);  // HMIS
    HYPRE_BoomerAMGSetInterpType(hierarchy_, 6);    // extended+i
    HYPRE_BoomerAMGSetPMaxElmts(hierarchy_, 4);
    HYPRE_BoomerAMGSetStrongThreshold(hierarchy_, 0.25);  // hypre's advice for 2D
    // Gauss-Seidel forward on the way down and backward on the way up (hypre's l1 hybrid
    // forms, which are plain Gauss-Seidel on one process): a symmetric V-cycle, as
    // conjugate gradients need; Gaussian elimination on the coarsest level.
    HYPRE_BoomerAMGSetCycleRelaxType(hierarchy_, 13, 1);
    HYPRE_BoomerAMGSetCycleRelaxType(hierarchy_, 14, 2);
    HYPRE_BoomerAMGSetCycleRelaxType(hierarchy_, 9, 3);
    const int components = components_.empty() ? 1 : 1 + *std::max_element(components_.begin(), components_.end());
    if (components > 1 && static_cast<Eigen::Index>(components_.size()) == rows) {
      HYPRE_BoomerAMGSetNumFunctions(hierarchy_, components);
      // hypre keeps the array and frees it with the hierarchy (its host memory is malloc's).
      auto* function = static_cast<HYPRE_Int*>(std::malloc(sizeof(HYPRE_Int) * components_.size()));
      std::copy(components_.begin(), components_.end(), function);
      HYPRE_BoomerAMGSetDofFunc(hierarchy_, function);
    }
    if (reuse_ && lastServed_ == 1) {  // see the top of the file
      HYPRE_BoomerAMGSetAggNumLevels(hierarchy_, 1);
      HYPRE_BoomerAMGSetAggInterpType(hierarchy_, 4);  // multipass
    }
  }
  void dropHierarchy() {
    if (hierarchy_) {
      HYPRE_BoomerAMGDestroy(hierarchy_);
      lastServed_ = served_;
    }
    hierarchy_ = nullptr;
    hierarchyRows_ = -1;
    served_ = 0;
    baseline_.clear();
  }
  // The iterations of the hierarchy's first solve to the current tolerance, if any.
  const long* baselineIterations() const {
    for (const auto& [tolerance, iterations] : baseline_)
      if (tolerance == tolerance_) return &iterations;
    return nullptr;
  }

  SolveReport runCg(const Eigen::VectorXd& b, Eigen::VectorXd& x, HYPRE_PtrToSolverFcn setup) {
    SolveReport report;
    HypreVector hb(b), hx(x);
    HYPRE_Solver cg = nullptr;
    HYPRE_ParCSRPCGCreate(MPI_COMM_SELF, &cg);
    HYPRE_PCGSetTol(cg, tolerance_);
    HYPRE_PCGSetMaxIter(cg, maxIterations_);
    HYPRE_PCGSetTwoNorm(cg, 1);  // |b - Ax| / |b|, as the other solvers measure it
    HYPRE_PCGSetPrecond(cg, HYPRE_PtrToSolverFcn(HYPRE_BoomerAMGSolve), setup, hierarchy_);
    HYPRE_ParCSRPCGSetup(cg, matrix_->get(), hb.get(), hx.get());
    HYPRE_ParCSRPCGSolve(cg, matrix_->get(), hb.get(), hx.get());
    HYPRE_Int iterations = 0, converged = 0;
    double residual = 0.0;
    HYPRE_PCGGetNumIterations(cg, &iterations);
    HYPRE_PCGGetFinalRelativeResidualNorm(cg, &residual);
    HYPRE_PCGGetConverged(cg, &converged);
    HYPRE_ParCSRPCGDestroy(cg);
    HYPRE_ClearAllErrors();  // a miss is reported below, not left in hypre's error flag
    hx.copyTo(x);
    report.iterations = iterations;
    report.residual = residual;
    // A zero right-hand side returns x = 0 at once, with hypre's converged flag unset.
    if (!std::isfinite(residual) || (!converged && residual > tolerance_)) {
      report.ok = false;
      report.message = "multigrid conjugate gradients did not converge in " + std::to_string(iterations) +
                       " iterations (relative residual " + std::to_string(residual) + ")";
    }
    return report;
  }

  double tolerance_;
  int maxIterations_;
  bool reuse_;
  std::unique_ptr<HypreMatrix> matrix_;  // the matrix solved last, in hypre's form
  HYPRE_Solver hierarchy_ = nullptr;
  Eigen::Index hierarchyRows_ = -1;
  // Per tolerance, the iterations of the hierarchy's first solve to it: a kept hierarchy
  // is judged against solves to the same tolerance (a step's Uzawa solves are looser than
  // its last).
  std::vector<std::pair<double, long>> baseline_;
  long served_ = 0;               // solves on the current hierarchy
  long lastServed_ = 0;           // solves on the one before it
  std::vector<int> components_;   // setComponents'
};

}  // namespace

std::unique_ptr<LinearSolver> makeMultigridSolver(const LinearSolverOptions& options) {
  return std::make_unique<MultigridSolver>(options);
}
bool multigridAvailable() { return true; }

}  // namespace fibermps
