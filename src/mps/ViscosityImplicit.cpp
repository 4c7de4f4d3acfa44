#include "mps/ViscosityImplicit.h"

#include <algorithm>

#include "mps/NoSlip.h"

namespace fibermps {

ImplicitViscosity::ImplicitViscosity(const LinearSolverOptions& solver, ViscousTerm term)
    : solver_(makeLinearSolver(solver)), tolerance_(solver.tolerance), term_(term) {}

void ImplicitViscosity::loosen(double tolerance) { solver_->setTolerance(std::max(tolerance, tolerance_)); }

void ImplicitViscosity::assemble(const ParticleSet& particles, const Neighbourhood& nb, double nu,
                                 const Vec2& gravity, double dt) {
  dt_ = dt;
  matrixSolved_ = false;
  assembledFibers_ = fibers_ && !fibers_->empty() ? fibers_ : nullptr;
  if (assembledFibers_)
    assembleWithFibers(particles, nb, nu, gravity);
  else
    assembleFluid(particles, nb, nu, gravity);
  // A system of both components (the pair term, or the fibers' whole matrix) is
  // [x layer, y layer, rotations]; one layer's K is a single component.
  const bool whole = term_ == ViscousTerm::Stress || (assembledFibers_ && !splitSolve_);
  const std::size_t layer = layerRhs_.rows(), rotations = assembledFibers_ ? assembledFibers_->size() : 0;
  // Its nodes: a layer unknown's x and y rows, and a fiber's rotation with its translation.
  components_.clear();
  nodes_.clear();
  if (whole) {
    components_.assign(2 * layer + rotations, 2);
    std::fill_n(components_.begin(), layer, 0);
    std::fill_n(components_.begin() + layer, layer, 1);
    nodes_.resize(2 * layer + rotations);
    for (std::size_t k = 0; k < nodes_.size(); ++k)
      nodes_[k] = static_cast<int>(k < 2 * layer ? k % layer : layer - rotations + (k - 2 * layer));
  }
  solver_->setComponents(components_);
  solver_->setNodes(nodes_);
  unknowns_.update(particles, particleOf_, *solver_);
  // A solver that solves on the matrix's own arrays (amg) takes them now: no copy is made,
  // and ours keeps only its size.
  SparseMatrix& solved = assembledFibers_ && !splitSolve_ ? coupledMatrix_ : matrix_;
  if (solver_->takeMatrix(solved)) matrixSolved_ = true;
}

ImplicitViscosityReport ImplicitViscosity::solve(ParticleSet& particles, const std::vector<Vec2>* extra) {
  return assembledFibers_ ? solveWithFibers(particles, extra) : solveFluid(particles, extra);
}

void ImplicitViscosity::releaseMatrices() {
  solver_->releaseMatrix();
  for (SparseMatrix* m : {&matrix_, &blocks_, &coupledMatrix_, &couplingX_, &couplingY_}) releaseIfLarge(*m);
  matrixSolved_ = false;
}

ImplicitViscosityReport ImplicitViscosity::predict(ParticleSet& particles, const Neighbourhood& nb, double nu,
                                                   const Vec2& gravity, double dt) {
  assemble(particles, nb, nu, gravity, dt);
  const ImplicitViscosityReport report = solve(particles);
  releaseMatrices();
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (isMovable(particles.kind[i])) particles.position[i] += dt * particles.velocity[i];
  return report;
}

void ImplicitViscosity::assembleFluid(const ParticleSet& particles, const Neighbourhood& nb, double nu,
                                      const Vec2& gravity) {
  const int n = static_cast<int>(particles.size());
  unknownOf_.assign(n, -1);
  particleOf_.clear();
  for (int i = 0; i < n; ++i) {
    if (!isMovable(particles.kind[i])) continue;
    unknownOf_[i] = static_cast<int>(particleOf_.size());
    particleOf_.push_back(i);
  }
  const int m = static_cast<int>(particleOf_.size());
  const double c = dt_ * nu * 2.0 * Kernel::dim / (nb.kernel.lambda * nb.kernel.n0);
  layerRhs_.resize(m, 2);
  layerSolution_.resize(m, 2);
  if (term_ == ViscousTerm::Stress) {
    assembleStress(particles, nb, c, gravity);
    return;
  }
  produceRows(m, rowBuffers_, [&](int row, std::vector<MatrixEntry>& out) {
    const int i = particleOf_[row];
    double diagonal = 1.0;
    Vec2 rhs = particles.velocity[i] + dt_ * gravity;
    forEachNeighbour(nb, i, AllNeighbours{}, [&](int j, const Vec2& r, double, double w) {
      const int col = unknownOf_[j];
      if (col >= 0) {
        diagonal += c * w;
        out.emplace_back(row, col, -c * w);
      } else {  // wall: prescribed velocity, extrapolated for no-slip at its surface
        const double a = c * w * noSlipFactor(particles, j, r, nb.kernel.l0);
        diagonal += a;
        rhs += a * particles.velocity[j];
      }
    });
    out.emplace_back(row, row, diagonal);
    layerRhs_.row(row) = rhs.transpose();
    layerSolution_.row(row) = particles.velocity[i].transpose();
  }, nb.list.index.size() + static_cast<std::size_t>(m));  // at most a neighbour each, and the diagonal
  assembleSparse(rowBuffers_, m, m, matrix_, assembly_);
}

// Both components in one system of 2m rows (x rows, then y rows): each neighbour j adds
// the 2x2 block a (4 e e^T), e the unit vector from i to j and a = c w (times the no-slip
// factor for a wall), so the matrix is the identity plus a sum of positive semidefinite
// pair terms: symmetric positive definite.
void ImplicitViscosity::assembleStress(const ParticleSet& particles, const Neighbourhood& nb, double c,
                                       const Vec2& gravity) {
  const int m = static_cast<int>(particleOf_.size());
  produceRows(m, rowBuffers_, [&](int row, std::vector<MatrixEntry>& out) {
    const int i = particleOf_[row];
    Mat2 diagonal = Mat2::Identity();
    Vec2 rhs = particles.velocity[i] + dt_ * gravity;
    forEachNeighbour(nb, i, AllNeighbours{}, [&](int j, const Vec2& r, double r2, double w) {
      const int col = unknownOf_[j];
      const double a = c * w * (col >= 0 ? 1.0 : noSlipFactor(particles, j, r, nb.kernel.l0));
      const Mat2 block = (4.0 * a / r2) * (r * r.transpose());
      diagonal += block;
      if (col < 0) {  // wall: prescribed velocity
        rhs += block * particles.velocity[j];
        return;
      }
      for (int p = 0; p < 2; ++p)
        for (int q = 0; q < 2; ++q) out.emplace_back(p * m + row, q * m + col, -block(p, q));
    });
    for (int p = 0; p < 2; ++p)
      for (int q = 0; q < 2; ++q) out.emplace_back(p * m + row, q * m + row, diagonal(p, q));
    layerRhs_.row(row) = rhs.transpose();
    layerSolution_.row(row) = particles.velocity[i].transpose();
  }, 4 * (nb.list.index.size() + static_cast<std::size_t>(m)));
  assembleSparse(rowBuffers_, 2 * m, 2 * m, matrix_, assembly_);
}

ImplicitViscosityReport ImplicitViscosity::solveFluid(ParticleSet& particles, const std::vector<Vec2>* extra) {
  const int m = static_cast<int>(particleOf_.size());
  ImplicitViscosityReport report;
  layerB_ = layerRhs_;
  if (extra)
    for (int row = 0; row < m; ++row) layerB_.row(row) += dt_ * (*extra)[particleOf_[row]].transpose();
  SolveReport r;
  if (term_ == ViscousTerm::Stress) {  // both components in one system
    Eigen::MatrixXd b(2 * m, 1), x(2 * m, 1);
    b << layerB_.col(0), layerB_.col(1);
    x << layerSolution_.col(0), layerSolution_.col(1);
    r = solver_->solveColumns(matrix_, b, x, matrixSolved_);
    layerSolution_.col(0) = x.col(0).head(m);
    layerSolution_.col(1) = x.col(0).tail(m);
  } else {
    r = solver_->solveColumns(matrix_, layerB_, layerSolution_, matrixSolved_);
  }
  report.method = solver_->methodFor(matrix_.rows());
  matrixSolved_ = true;
  report.iterations = r.iterations;
  if (!r.ok) {
    report.ok = false;
    report.message = "implicit viscosity: " + r.message;
  }
#pragma omp parallel for schedule(static)
  for (int row = 0; row < m; ++row)
    particles.velocity[particleOf_[row]] = Vec2(layerSolution_(row, 0), layerSolution_(row, 1));
  return report;
}

}  // namespace fibermps
