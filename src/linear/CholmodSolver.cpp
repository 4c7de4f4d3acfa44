// Sparse Cholesky with CHOLMOD (SuiteSparse), simplicial LL'. The pattern changes as
// particles move, so the analysis is redone for every new matrix: an order carried over
// from the last step by particle id ages too fast to serve (a fresh order's factor has
// far fewer entries within a few steps; the measurement is in the commit log). Asked
// again with the same matrix (the implicit viscosity solves one matrix for two components
// and every Uzawa iteration of a step) it reuses the factor: one comparison of the arrays
// instead.
// Told the nodes of a vector system (setNodes: one particle's x and y velocity), it orders
// the graph of the nodes, a quarter of the entries, and places each node's unknowns
// together (orderNodes).
// No residual is computed (a product with the matrix per solve, 3 % of a T-bifurcation
// step): a factor that failed is reported by CHOLMOD, and a non-finite solution is caught
// by the step's checks.
// Simplicial, not supernodal: these 2D particle matrices (1e4 unknowns, ~20 per row) make
// small supernodes, where the supernodal path's BLAS calls cost more than they save (the
// T-bifurcation's first 0.06 s: predictor 9.1 s supernodal, 6.1 s simplicial).
//
// Two cores: CHOLMOD's ordering, analysis and simplicial factor are serial, and were half
// of a T-bifurcation step while the second core waited. A large matrix is therefore cut
// in two parts that no entry joins and a separator S (linear/GraphBisection.h). Each part's
// matrix M_pp is ordered (CAMD) with the unknowns next to S last and factored on its own
// core, P M_pp P' = L L'. Then W_p = L^-1 P M_pS is nonzero in the last rows only, a small
// dense block, and the separator's unknowns solve the dense Schur complement
//   C = M_SS - sum_p W_p' W_p,   C x_S = b_S - sum_p W_p' L^-1 P b_p,
// after which each part substitutes back, again one per core.
#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <cholmod.h>

#include "linear/GraphBisection.h"
#include "linear/SolverFactories.h"

namespace fibermps {
namespace {

// Below this many unknowns one factor on one core is cheap enough.
constexpr int kSplitFrom = 3000;

// The lower triangle of a symmetric n x n matrix in compressed columns, as CHOLMOD reads it
// (values null: its pattern alone).
cholmod_sparse viewLower(int n, int* columnStart, int* rows, double* values) {
  cholmod_sparse A{};
  A.nrow = A.ncol = n;
  A.nzmax = columnStart[n];
  A.p = columnStart;
  A.i = rows;
  A.x = values;
  A.stype = -1;
  A.itype = CHOLMOD_INT;
  A.xtype = values ? CHOLMOD_REAL : CHOLMOD_PATTERN;
  A.dtype = CHOLMOD_DOUBLE;
  A.sorted = 1;
  A.packed = 1;
  return A;
}

// The same for an Eigen matrix that holds a lower triangle (compressed, as an assignment
// from a triangular view leaves it).
cholmod_sparse viewLower(SparseMatrix& lower) {
  return viewLower(static_cast<int>(lower.rows()), lower.outerIndexPtr(), lower.innerIndexPtr(), lower.valuePtr());
}

cholmod_dense viewDense(Eigen::MatrixXd& M) {
  cholmod_dense D{};
  D.nrow = M.rows();
  D.ncol = M.cols();
  D.nzmax = M.size();
  D.d = M.rows();
  D.x = M.data();
  D.xtype = CHOLMOD_REAL;
  D.dtype = CHOLMOD_DOUBLE;
  return D;
}

// One CHOLMOD factor with its own workspace (cholmod_common), so that two of them can
// work at the same time on two threads.
class CholmodFactor {
 public:
  CholmodFactor() {
    cholmod_start(&common_);
    common_.print = 0;
    common_.supernodal = CHOLMOD_SIMPLICIAL;
    common_.final_ll = 1;
  }
  ~CholmodFactor() {
    cholmod_free_factor(&factor_, &common_);
    for (cholmod_dense** d : {&x_, &y_, &e_}) cholmod_free_dense(d, &common_);
    cholmod_finish(&common_);
  }
  CholmodFactor(const CholmodFactor&) = delete;
  CholmodFactor& operator=(const CholmodFactor&) = delete;

  // Factors the matrix whose lower triangle is given. last (one flag per unknown, may be
  // null): the flagged unknowns take the last places of the elimination order. node (one
  // id per unknown, may be null): the unknowns of one node are ordered as one (see
  // orderNodes); a node with a flagged unknown goes last whole, and all its unknowns are
  // flagged on return.
  bool factor(cholmod_sparse& A, std::vector<int>* last, const int* node = nullptr) {
    if (!analyse(A, last, node)) return false;
    cholmod_factorize(&A, factor_, &common_);
    return common_.status == CHOLMOD_OK && factor_->minor == factor_->n;
  }

  // The operations a factor of A would take (CHOLMOD's count from its analysis, which picks
  // the ordering): the symbolic analysis only, no numeric factor. Negative if it failed.
  double analysedOperations(cholmod_sparse& A) { return analyse(A, nullptr, nullptr) ? common_.fl : -1.0; }

  // The operations the factor took and the entries it holds (CHOLMOD's counts).
  double operations() const { return common_.fl; }
  double entries() const { return common_.lnz; }

  // The elimination order: place k holds unknown order()[k].
  const int* order() const { return static_cast<const int*>(factor_->Perm); }

  // The last `size` rows and columns of L, dense.
  Eigen::MatrixXd lastBlock(int size) const {
    const int n = static_cast<int>(factor_->n), from = n - size;
    const int* p = static_cast<const int*>(factor_->p);
    const int* rows = static_cast<const int*>(factor_->i);
    const int* count = static_cast<const int*>(factor_->nz);
    const double* x = static_cast<const double*>(factor_->x);
    Eigen::MatrixXd block = Eigen::MatrixXd::Zero(size, size);
    for (int c = from; c < n; ++c)
      for (int k = p[c]; k < p[c] + count[c]; ++k) block(rows[k] - from, c - from) = x[k];
    return block;
  }

  // In place: sys CHOLMOD_A solves A x = b, CHOLMOD_L L y = b, CHOLMOD_Lt L' y = b.
  bool solve(int sys, Eigen::MatrixXd& b) {
    cholmod_dense B = viewDense(b);
    if (!cholmod_solve2(sys, factor_, &B, nullptr, &x_, nullptr, &y_, &e_, &common_)) return false;
    std::copy_n(static_cast<const double*>(x_->x), b.size(), b.data());
    return true;
  }

 private:
  // The ordering and the symbolic factor (see factor for last and node).
  bool analyse(cholmod_sparse& A, std::vector<int>* last, const int* node) {
    cholmod_free_factor(&factor_, &common_);
    if (node) {
      if (!orderNodes(A, node, last)) return false;
      common_.nmethods = 1;
      common_.method[0].ordering = CHOLMOD_GIVEN;
      common_.postorder = last ? 0 : 1;  // a postorder could move the flagged unknowns off the end
      factor_ = cholmod_analyze_p(&A, perm_.data(), nullptr, 0, &common_);
    } else if (last) {
      std::vector<int> member = *last;
      perm_.resize(A.nrow);
      if (!cholmod_camd(&A, nullptr, 0, member.data(), perm_.data(), &common_)) return false;
      common_.nmethods = 1;
      common_.method[0].ordering = CHOLMOD_GIVEN;
      common_.postorder = 0;  // a postorder could move the flagged unknowns off the end
      factor_ = cholmod_analyze_p(&A, perm_.data(), nullptr, 0, &common_);
    } else {
      common_.nmethods = 0;  // CHOLMOD's default: AMD, postordered
      common_.postorder = 1;
      factor_ = cholmod_analyze(&A, &common_);
    }
    return factor_ != nullptr;
  }

  // perm_ from an ordering of the graph of A's nodes, each node's unknowns in a row: the
  // unknowns of one particle (its x and y velocity) have the same neighbours, so the node
  // graph (a quarter of the entries with two unknowns a node) is cheaper to order.
  bool orderNodes(cholmod_sparse& A, const int* node, std::vector<int>* last) {
    const int n = static_cast<int>(A.nrow);
    const int* start = static_cast<const int*>(A.p);
    const int* rows = static_cast<const int*>(A.i);
    // Nodes numbered 0.. in order of their first unknown; their unknowns listed by node.
    nodeIndex_.assign(n, -1);
    int nodes = 0;
    {
      std::vector<int>& first = nodeWork_;  // node id -> index, over the ids seen
      first.clear();
      for (int k = 0; k < n; ++k) {
        const int id = node[k];
        if (id >= static_cast<int>(first.size())) first.resize(id + 1, -1);
        if (first[id] < 0) first[id] = nodes++;
        nodeIndex_[k] = first[id];
      }
    }
    unknownStart_.assign(nodes + 1, 0);
    for (int k = 0; k < n; ++k) ++unknownStart_[nodeIndex_[k] + 1];
    for (int v = 0; v < nodes; ++v) unknownStart_[v + 1] += unknownStart_[v];
    unknownOfNode_.resize(n);
    nodeWork_.assign(unknownStart_.begin(), unknownStart_.end() - 1);
    for (int k = 0; k < n; ++k) unknownOfNode_[nodeWork_[nodeIndex_[k]]++] = k;
    // The node graph's lower triangle: an entry (i, j) of A joins the nodes of i and j, and
    // goes to the column of the smaller one; sorted, repeats dropped.
    std::vector<std::pair<int, int>>& edges = edges_;
    edges.clear();
    for (int j = 0; j < n; ++j)
      for (int k = start[j]; k < start[j + 1]; ++k) {
        const int a = nodeIndex_[rows[k]], b = nodeIndex_[j];
        if (a != b) edges.emplace_back(std::max(a, b), std::min(a, b));
      }
    graphStart_.assign(nodes + 1, 0);
    for (const auto& e : edges) ++graphStart_[e.second + 1];
    for (int v = 0; v < nodes; ++v) graphStart_[v + 1] += graphStart_[v];
    graphRows_.resize(edges.size());
    nodeWork_.assign(graphStart_.begin(), graphStart_.end() - 1);
    for (const auto& e : edges) graphRows_[nodeWork_[e.second]++] = e.first;
    int written = 0;
    for (int v = 0; v < nodes; ++v) {  // sorted, repeats dropped, in place
      const int from = graphStart_[v], to = graphStart_[v + 1];
      std::sort(graphRows_.begin() + from, graphRows_.begin() + to);
      graphStart_[v] = written;
      for (int k = from; k < to; ++k)
        if (k == from || graphRows_[k] != graphRows_[k - 1]) graphRows_[written++] = graphRows_[k];
    }
    graphStart_[nodes] = written;
    cholmod_sparse G = viewLower(nodes, graphStart_.data(), graphRows_.data(), nullptr);
    nodeOrder_.resize(nodes);
    bool ok;
    if (last) {
      nodeLast_.assign(nodes, 0);
      for (int k = 0; k < n; ++k)
        if ((*last)[k]) nodeLast_[nodeIndex_[k]] = 1;
      for (int k = 0; k < n; ++k) (*last)[k] = nodeLast_[nodeIndex_[k]];
      ok = cholmod_camd(&G, nullptr, 0, nodeLast_.data(), nodeOrder_.data(), &common_);
    } else {
      ok = cholmod_amd(&G, nullptr, 0, nodeOrder_.data(), &common_);
    }
    if (!ok) return false;
    perm_.resize(n);
    int place = 0;
    for (int v : nodeOrder_)
      for (int k = unknownStart_[v]; k < unknownStart_[v + 1]; ++k) perm_[place++] = unknownOfNode_[k];
    return true;
  }

  cholmod_common common_;
  cholmod_factor* factor_ = nullptr;
  cholmod_dense *x_ = nullptr, *y_ = nullptr, *e_ = nullptr;
  std::vector<int> perm_;
  // orderNodes' arrays, kept for the next analysis.
  std::vector<int> nodeIndex_, nodeWork_, unknownStart_, unknownOfNode_, graphStart_, graphRows_, nodeOrder_,
      nodeLast_;
  std::vector<std::pair<int, int>> edges_;
};

// One part of a cut matrix: its unknowns (global indices, increasing), its factor, and
// W = L^-1 P M_pS restricted to the last `boundary` rows.
struct Part {
  std::vector<int> global;
  std::vector<int> nextToSeparator;  // per local unknown
  std::vector<int> node;             // per local unknown, when the solver has nodes
  int boundary = 0;
  std::vector<int> columnStart, rows;  // its block of the lower triangle
  std::vector<double> values;
  CholmodFactor factor;
  Eigen::MatrixXd w;         // boundary x separator
  Eigen::MatrixXd schur;     // W' W, separator x separator
  Eigen::MatrixXd work;      // the permuted right-hand sides
  std::string problem;       // why its factor failed
};

class CholmodSolver final : public DirectSolver {
 public:
  const char* name() const override { return "cholmod"; }
  bool factors(const SparseMatrix&) override { return true; }
  void setNodes(const std::vector<int>& nodeOfUnknown) override { nodes_ = nodeOfUnknown; }
  double analysedOperationsPerUnknown(const SparseMatrix& A) override {
    if (A.rows() == 0) return 0.0;
    SparseMatrix lower = A.triangularView<Eigen::Lower>();
    cholmod_sparse view = viewLower(lower);
    CholmodFactor probe;
    return probe.analysedOperations(view) / static_cast<double>(A.rows());
  }
  SolveReport solve(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    SolveReport report = factor(A);
    if (!report.ok) return report;
    Eigen::MatrixXd columns = b;
    if (!substitute(columns)) return failed("CHOLMOD solve failed");
    x = columns.col(0);
    return report;
  }
  SolveReport solveColumns(const SparseMatrix& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& X,
                           bool sameMatrix) override {
    SolveReport report;
    report.iterations = 1;
    if (!(sameMatrix && factored_)) report = factor(A);
    if (!report.ok) return report;
    X = B;
    if (!substitute(X)) return failed("CHOLMOD solve failed");
    return report;
  }

 private:
  static SolveReport failed(const std::string& message) {
    SolveReport report;
    report.ok = false;
    report.message = message;
    return report;
  }

  // Factors A unless it is the matrix already factored.
  SolveReport factor(const SparseMatrix& A) {
    if (!A.isCompressed()) {  // sameAsFactored and the cut read compressed columns
      SparseMatrix compressed = A;
      compressed.makeCompressed();
      return factor(compressed);
    }
    SolveReport report;
    report.iterations = 1;
    if (sameAsFactored(A)) return report;
    factored_ = false;
    if (cut_.found()) learnBalance();
    matrix_ = A;
    BisectionLimits limits;
    limits.firstWeight = firstPartWeight_;
    cut_ = A.rows() >= kSplitFrom ? bisectByLevels(A, limits) : Bisection{};
    bool ok;
    std::string problem = "matrix not positive definite";
    if (cut_.found()) {
      ok = factorParts(A);
      for (const Part& part : parts_)
        if (!part.problem.empty()) problem = part.problem;
    } else {
      lower_ = A.triangularView<Eigen::Lower>();
      cholmod_sparse whole = viewLower(lower_);
      ok = whole_.factor(whole, nullptr, nodesOf(A));
    }
    if (!ok) return failed("CHOLMOD factorization failed (" + problem + ")");
    factored_ = true;
    return report;
  }

  // What the last cut's parts cost per unknown, so that the next cut balances them:
  // counted, not timed, so that a run does not depend on the machine's load. In time on
  // the T-bifurcation's matrices, a pass over the factor for one column costs about half
  // an operation of the factorization per entry, and the ordering and analysis about 150
  // operations per entry of the part's matrix.
  void learnBalance() {
    double cost[2];
    for (int p = 0; p < 2; ++p)
      cost[p] = (parts_[p].factor.operations() + 0.5 * columnsSolved_ * parts_[p].factor.entries() +
                 150.0 * parts_[p].rows.size()) / cut_.count[p];
    // Halfway (geometrically) from the old weight: the cost per unknown is not uniform in a
    // part, so the full correction moves the cut too far and the next one back.
    if (cost[0] > 0.0 && cost[1] > 0.0)
      firstPartWeight_ = std::clamp(std::sqrt(firstPartWeight_ * cost[0] / cost[1]), 0.25, 4.0);
  }

  bool factorParts(const SparseMatrix& A) {
    const int n = static_cast<int>(A.rows());
    // Local numbering, increasing with the global one, so each block's lower triangle is
    // the global lower triangle's.
    local_.resize(n);
    separator_.clear();
    for (Part& part : parts_) part.global.clear();
    for (int g = 0; g < n; ++g) {
      const Side s = cut_.side[g];
      std::vector<int>& list = s == Side::separator ? separator_ : parts_[s == Side::first ? 0 : 1].global;
      local_[g] = static_cast<int>(list.size());
      list.push_back(g);
    }
    const int ns = static_cast<int>(separator_.size());
    const int* start = A.outerIndexPtr();
    const int* rows = A.innerIndexPtr();
    const double* values = A.valuePtr();
    for (Part& part : parts_) part.nextToSeparator.assign(part.global.size(), 0);
    Eigen::MatrixXd mss = Eigen::MatrixXd::Zero(ns, ns);
    for (int j = 0; j < ns; ++j)
      for (int k = start[separator_[j]]; k < start[separator_[j] + 1]; ++k) {
        const Side s = cut_.side[rows[k]];
        if (s == Side::separator)
          mss(local_[rows[k]], j) = values[k];
        else
          parts_[s == Side::first ? 0 : 1].nextToSeparator[local_[rows[k]]] = 1;
      }

    bool ok[2] = {true, true};
#pragma omp parallel for num_threads(threadCount() >= 2 ? 2 : 1) schedule(static, 1)
    for (int p = 0; p < 2; ++p) ok[p] = factorPart(A, p);
    if (!ok[0] || !ok[1]) return false;
    schur_.compute(mss - parts_[0].schur - parts_[1].schur);
    columnsSolved_ = 0;
    return schur_.info() == Eigen::Success;
  }

  bool factorPart(const SparseMatrix& A, int p) {
    Part& part = parts_[p];
    const Side mine = p == 0 ? Side::first : Side::second;
    const int np = static_cast<int>(part.global.size()), ns = static_cast<int>(separator_.size());
    // The part's block of the lower triangle.
    part.columnStart.assign(1, 0);
    part.rows.clear();
    part.values.clear();
    const int* ls = A.outerIndexPtr();
    const int* lr = A.innerIndexPtr();
    const double* lv = A.valuePtr();
    for (int g : part.global) {
      for (int k = static_cast<int>(lowerBegin(A, g) - lr); k < ls[g + 1]; ++k)
        if (cut_.side[lr[k]] == mine) {
          part.rows.push_back(local_[lr[k]]);
          part.values.push_back(lv[k]);
        }
      part.columnStart.push_back(static_cast<int>(part.rows.size()));
    }
    cholmod_sparse block = viewLower(np, part.columnStart.data(), part.rows.data(), part.values.data());
    part.problem.clear();
    const int* nodes = nodesOf(A);
    if (nodes) {
      part.node.resize(np);
      for (int k = 0; k < np; ++k) part.node[k] = nodes[part.global[k]];
    }
    if (!part.factor.factor(block, &part.nextToSeparator, nodes ? part.node.data() : nullptr)) {
      part.problem = "matrix not positive definite";
      return false;
    }

    // The unknowns next to the separator must hold the last places.
    part.boundary = static_cast<int>(std::count(part.nextToSeparator.begin(), part.nextToSeparator.end(), 1));
    const int from = np - part.boundary;
    const int* order = part.factor.order();
    std::vector<int> place(np);
    for (int k = 0; k < np; ++k) place[order[k]] = k;
    for (int k = from; k < np; ++k)
      if (!part.nextToSeparator[order[k]]) {
        part.problem = "CHOLMOD did not keep the constrained order";
        return false;
      }

    Eigen::MatrixXd coupling = Eigen::MatrixXd::Zero(part.boundary, ns);
    const int* start = A.outerIndexPtr();
    const int* rows = A.innerIndexPtr();
    const double* values = A.valuePtr();
    for (int j = 0; j < ns; ++j)
      for (int k = start[separator_[j]]; k < start[separator_[j] + 1]; ++k)
        if (cut_.side[rows[k]] == mine) coupling(place[local_[rows[k]]] - from, j) = values[k];
    part.w = part.factor.lastBlock(part.boundary).triangularView<Eigen::Lower>().solve(coupling);
    part.schur = part.w.transpose() * part.w;
    return true;
  }

  bool substitute(Eigen::MatrixXd& b) {
    if (!cut_.found()) return whole_.solve(CHOLMOD_A, b);
    const int k = static_cast<int>(b.cols()), ns = static_cast<int>(separator_.size());
    columnsSolved_ += k;
    bool ok[2] = {true, true};
#pragma omp parallel for num_threads(threadCount() >= 2 ? 2 : 1) schedule(static, 1)
    for (int p = 0; p < 2; ++p) {  // y_p = L^-1 P b_p
      Part& part = parts_[p];
      const int np = static_cast<int>(part.global.size());
      const int* order = part.factor.order();
      part.work.resize(np, k);
      for (int c = 0; c < k; ++c)
        for (int i = 0; i < np; ++i) part.work(i, c) = b(part.global[order[i]], c);
      ok[p] = part.factor.solve(CHOLMOD_L, part.work);
    }
    if (!ok[0] || !ok[1]) return false;
    Eigen::MatrixXd xs(ns, k);
    for (int j = 0; j < ns; ++j) xs.row(j) = b.row(separator_[j]);
    for (const Part& part : parts_) xs -= part.w.transpose() * part.work.bottomRows(part.boundary);
    xs = schur_.solve(xs);
#pragma omp parallel for num_threads(threadCount() >= 2 ? 2 : 1) schedule(static, 1)
    for (int p = 0; p < 2; ++p) {  // x_p = P' L^-T (y_p - W_p x_S)
      Part& part = parts_[p];
      const int np = static_cast<int>(part.global.size());
      part.work.bottomRows(part.boundary) -= part.w * xs;
      ok[p] = part.factor.solve(CHOLMOD_Lt, part.work);
      const int* order = part.factor.order();
      for (int c = 0; c < k; ++c)
        for (int i = 0; i < np; ++i) b(part.global[order[i]], c) = part.work(i, c);
    }
    for (int j = 0; j < ns; ++j) b.row(separator_[j]) = xs.row(j);
    return ok[0] && ok[1];
  }

  // The matrix factored, to recognise it when asked again, and its lower triangle, all
  // that CHOLMOD reads when it is factored whole (given the whole matrix it copied and
  // transposed both halves in every analysis and factorization).
  SparseMatrix matrix_, lower_;
  bool factored_ = false;
  std::vector<int> nodes_;  // setNodes'
  const int* nodesOf(const SparseMatrix& A) const {
    return static_cast<Eigen::Index>(nodes_.size()) == A.rows() && A.rows() > 0 ? nodes_.data() : nullptr;
  }
  Bisection cut_;
  double firstPartWeight_ = 1.0;   // BisectionLimits::firstWeight, from the last cut
  long columnsSolved_ = 0;         // with the current cut's factors
  CholmodFactor whole_;            // a matrix not cut
  Part parts_[2];                  // a cut one
  std::vector<int> separator_;     // its separator's unknowns
  std::vector<int> local_;         // global unknown -> index in its part or the separator
  Eigen::LLT<Eigen::MatrixXd> schur_;

  // Column-major with sorted rows, compressed (factor() sees to it), so each column's lower
  // part is a suffix.
  static const int* lowerBegin(const SparseMatrix& A, Eigen::Index column) {
    const int* first = A.innerIndexPtr() + A.outerIndexPtr()[column];
    const int* last = A.innerIndexPtr() + A.outerIndexPtr()[column + 1];
    return std::lower_bound(first, last, static_cast<int>(column));
  }

  bool sameAsFactored(const SparseMatrix& A) const {
    if (!factored_ || A.rows() != matrix_.rows() || A.cols() != matrix_.cols() ||
        A.nonZeros() != matrix_.nonZeros())
      return false;
    const Eigen::Index columns = A.cols(), entries = A.nonZeros();
    return std::equal(A.valuePtr(), A.valuePtr() + entries, matrix_.valuePtr()) &&
           std::equal(A.innerIndexPtr(), A.innerIndexPtr() + entries, matrix_.innerIndexPtr()) &&
           std::equal(A.outerIndexPtr(), A.outerIndexPtr() + columns + 1, matrix_.outerIndexPtr());
  }
};

}  // namespace

std::unique_ptr<DirectSolver> makeCholmodSolver() { return std::make_unique<CholmodSolver>(); }

}  // namespace fibermps
