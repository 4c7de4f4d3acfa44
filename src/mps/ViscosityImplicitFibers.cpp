// The implicit viscous predictor with fibers kept rigid inside the solve (see the header).
// Unknowns: (u_x, u_y) of each movable non-fiber particle and (v_x, v_y, omega) of each
// fiber. Every neighbour pair (i, j) adds c w beta |a_i - a_j|^2 to the dissipation, where
// a is the particle's velocity: its own for fluid, the fiber's rigid velocity at the
// particle for a fiber particle, the prescribed velocity for a wall (with the pair term,
// fluid.viscous_term "stress": 4 c w beta (e_ij . (a_i - a_j))^2, e_ij the pair's unit
// vector). The matrix is the mass term plus the sum of these squares, so it is symmetric
// positive definite by construction.
//
// With the Laplacian only the rotations couple x and y. With the unknowns as [x layer,
// y layer, rotations] (a layer: the fluid particles' component, then the fibers'
// translation) the matrix is
//   [ K    0    Bx ]
//   [ 0    K    By ]     one K for both layers
//   [ Bx'  By'  D  ]
// A direct solver factors K alone and the rotations are found by conjugate gradients on
// their Schur complement S = D - Bx' K^-1 Bx - By' K^-1 By, preconditioned by D, one solve
// of both layers per iteration. Factoring the whole matrix costs about five times as much
// (the rotations join the two layers everywhere, so no ordering keeps them apart); the
// iterations start from the last solve's rotations and take 2-4 solves of K in the
// T-bifurcation.

#include <algorithm>
#include <array>

#include "mps/NoSlip.h"
#include "mps/ViscosityImplicit.h"

namespace fibermps {
namespace {

// The entries of columns [firstColumn, +columns) and rows [firstRow, +rows) of A, shifted
// to start at (0, 0). A's rows are sorted in each column, so the block's are a run.
void copyBlock(const SparseMatrix& A, int firstColumn, int columns, int firstRow, int rows, SparseMatrix& out) {
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* value = A.valuePtr();
  const auto run = [&](int c) {
    const int* begin = std::lower_bound(inner + outer[c], inner + outer[c + 1], firstRow);
    const int* end = std::lower_bound(begin, inner + outer[c + 1], firstRow + rows);
    return std::make_pair(static_cast<int>(begin - inner), static_cast<int>(end - inner));
  };
  out.resize(rows, columns);
  int* start = out.outerIndexPtr();
  start[0] = 0;
  for (int c = 0; c < columns; ++c) {
    const auto [from, to] = run(firstColumn + c);
    start[c + 1] = start[c] + (to - from);
  }
  out.resizeNonZeros(start[columns]);
  for (int c = 0; c < columns; ++c) {
    const auto [from, to] = run(firstColumn + c);
    for (int k = from; k < to; ++k) {
      out.innerIndexPtr()[start[c] + k - from] = inner[k] - firstRow;
      out.valuePtr()[start[c] + k - from] = value[k];
    }
  }
}

// The whole system [K 0 Bx; 0 K By; Bx' By' D] for an iterative solver, written column by
// column: each block is compressed with sorted rows and they sit in increasing row ranges,
// so every column comes out sorted: the same matrix as setFromTriplets gives, without its
// serial sort of every entry.
void coupleBlocks(const SparseMatrix& K, const SparseMatrix& Bx, const SparseMatrix& By, const SparseMatrix& D,
                  SparseMatrix& out) {
  const int layer = static_cast<int>(K.cols()), fibers = static_cast<int>(D.cols());
  const SparseMatrix BxT = Bx.transpose(), ByT = By.transpose();
  out.resize(2 * layer + fibers, 2 * layer + fibers);
  out.resizeNonZeros(2 * K.nonZeros() + 2 * (Bx.nonZeros() + By.nonZeros()) + D.nonZeros());
  int* start = out.outerIndexPtr();
  int* row = out.innerIndexPtr();
  double* value = out.valuePtr();
  int k = 0, column = 0;
  const auto append = [&](const SparseMatrix& A, int col, int rowShift) {
    for (SparseMatrix::InnerIterator it(A, col); it; ++it, ++k) {
      row[k] = static_cast<int>(it.row()) + rowShift;
      value[k] = it.value();
    }
  };
  for (int c = 0; c < layer; ++c) {
    start[column++] = k;
    append(K, c, 0);
    append(BxT, c, 2 * layer);
  }
  for (int c = 0; c < layer; ++c) {
    start[column++] = k;
    append(K, c, layer);
    append(ByT, c, 2 * layer);
  }
  for (int f = 0; f < fibers; ++f) {
    start[column++] = k;
    append(Bx, f, 0);
    append(By, f, layer);
    append(D, f, 2 * layer);
  }
  start[column] = k;
}

}  // namespace

void ImplicitViscosity::assembleWithFibers(const ParticleSet& particles, const Neighbourhood& nb, double nu,
                                           const Vec2& gravity) {
  const FiberSet& fibers = *assembledFibers_;  // non-empty: assemble() checked it
  const int n = static_cast<int>(particles.size());
  const int fiberCount = static_cast<int>(fibers.size());
  unknownOf_.assign(n, -1);
  particleOf_.clear();
  for (int i = 0; i < n; ++i) {
    if (particles.kind[i] != ParticleKind::Fluid) continue;
    unknownOf_[i] = static_cast<int>(particleOf_.size());
    particleOf_.push_back(i);
  }
  const int fiberBase = static_cast<int>(particleOf_.size());  // layer index of fiber 0's translation
  const int layer = fiberBase + fiberCount;
  const double rho = fluidDensity_, rhoFiber = fibers.density, mu = nu * rho;
  const double dt = dt_;
  const double c = dt * mu * 2.0 * Kernel::dim / (nb.kernel.lambda * nb.kernel.n0);

  // An end point's velocity, per component: at most one layer unknown (coefficient 1, the
  // same in x and y) plus at most one rotation (coefficient -d_y in x, d_x in y).
  struct EndPoint {
    int layer = -1, rotation = -1;  // -1: none
    Vec2 arm = Vec2::Zero();        // (-d_y, d_x)
  };  // a wall has neither: its velocity is data
  const auto endPoint = [&](int i) {
    EndPoint e;
    if (particles.kind[i] == ParticleKind::Fluid) {
      e.layer = unknownOf_[i];
    } else if (particles.kind[i] == ParticleKind::Fiber) {
      const int f = particles.fiberId[i];
      const Fiber& fiber = fibers.fibers[f];
      const Vec2 d = fibers.offset(fiber, particles.id[i] - fiber.firstId);  // a = v + omega (-d_y, d_x)
      e.layer = fiberBase + f;
      e.rotation = f;
      e.arm = Vec2(-d.y(), d.x());
    }
    return e;
  };

  layerRhs_.setZero(layer, 2);
  layerSolution_.resize(layer, 2);
  rotationRhs_.setZero(fiberCount);
  rotation_.resize(fiberCount);
  triplets_.clear();
  // Mass terms (in the stress term's whole system a layer's mass sits in both its rows)
  // and right-hand sides (per unit volume l0^2 x depth).
  const bool stress = term_ == ViscousTerm::Stress;
  const auto addMass = [&](int row, double mass) {
    triplets_.emplace_back(row, row, mass);
    if (stress) triplets_.emplace_back(layer + row, layer + row, mass);
  };
  for (int row = 0; row < fiberBase; ++row) {
    const int i = particleOf_[row];
    const Vec2 rhs = particles.velocity[i] + dt * gravity;
    addMass(row, rho);
    layerRhs_.row(row) = rho * rhs.transpose();
    layerSolution_.row(row) = particles.velocity[i].transpose();
  }
  for (int f = 0; f < fiberCount; ++f) {
    const Fiber& fiber = fibers.fibers[f];
    const double mass = rhoFiber * fiber.count;
    const double inertia = fibers.inertia(fiber) / (nb.kernel.l0 * nb.kernel.l0);
    addMass(fiberBase + f, mass);
    const int rotationRow = (stress ? 2 * layer : layer) + f;  // D, see below
    triplets_.emplace_back(rotationRow, rotationRow, inertia);
    const Vec2 fiberGravity = gravity + fiberGravity_;
    layerRhs_.row(fiberBase + f) = mass * (fiber.velocity + dt * fiberGravity).transpose();
    rotationRhs_[f] = inertia * fiber.angularVelocity;
    layerSolution_.row(fiberBase + f) = fiber.velocity.transpose();
    rotation_[f] = fiber.angularVelocity;
  }
  fiberWallRight_.assign(n, {0.0, 0.0, 0.0});
  const auto addFiberWallRight = [&] {
    for (int i = 0; i < n; ++i) {
      if (particles.kind[i] != ParticleKind::Fiber) continue;
      const int f = particles.fiberId[i];
      layerRhs_(fiberBase + f, 0) += fiberWallRight_[i][0];
      layerRhs_(fiberBase + f, 1) += fiberWallRight_[i][1];
      rotationRhs_[f] += fiberWallRight_[i][2];
    }
  };
  if (stress) {
    // The pair term along each pair: the square b (e . (a - e_end))^2 of the velocity
    // difference's component along the pair's unit vector e, b = 4 c w. An end point's
    // e . a has the coefficients g = (e_x, e_y) on its x and y rows, and e . arm on its
    // rotation. Each particle writes its own end point's rows as above: -b g_a g_e' across
    // the pair, b g_a g_a' summed over its pairs (a 3x3 block for a fiber particle), a
    // wall's b g_a (e . v_wall) on the right. Unknowns [x layer, y layer, rotations]: one
    // system, solved whole (the pair term joins x and y everywhere, so the split has nothing
    // to keep apart).
    const int rows = 2 * layer + fiberCount;
    struct Along {
      int index[3];
      double value[3];
      int size;
    };
    const auto along = [&](const EndPoint& a, const Vec2& e) {
      Along g{{a.layer, layer + a.layer, 2 * layer + a.rotation}, {e.x(), e.y(), e.dot(a.arm)}, a.rotation >= 0 ? 3 : 2};
      return g;
    };
    produceRows(n, rowBuffers_, [&](int i, std::vector<MatrixEntry>& out) {
      if (!isMovable(particles.kind[i])) return;
      const EndPoint a = endPoint(i);
      Eigen::Matrix3d own = Eigen::Matrix3d::Zero();
      forEachNeighbour(nb, i, AllNeighbours{}, [&](int j, const Vec2& r, double r2, double w) {
        if (particles.fiberId[i] >= 0 && particles.fiberId[i] == particles.fiberId[j]) return;  // rigid
        const bool wall = !isMovable(particles.kind[j]);
        const double b = 4.0 * c * w * (wall ? noSlipFactor(particles, j, r, nb.kernel.l0) : 1.0);
        if (b == 0.0) return;
        const Vec2 e = r / std::sqrt(r2);
        const Along ga = along(a, e);
        const Eigen::Vector3d g(ga.value[0], ga.value[1], ga.value[2]);
        own += b * g * g.transpose();
        if (wall) {
          const double right = b * e.dot(particles.velocity[j]);
          if (particles.kind[i] == ParticleKind::Fluid) {
            layerRhs_(a.layer, 0) += right * e.x();
            layerRhs_(a.layer, 1) += right * e.y();
          } else {
            std::array<double, 3>& f = fiberWallRight_[i];
            for (int p = 0; p < 3; ++p) f[p] += right * ga.value[p];
          }
          return;
        }
        const Along ge = along(endPoint(j), e);
        for (int p = 0; p < ga.size; ++p)
          for (int q = 0; q < ge.size; ++q) out.emplace_back(ga.index[p], ge.index[q], -b * ga.value[p] * ge.value[q]);
      });
      if (own.isZero(0.0)) return;
      const Along self = along(a, Vec2::Zero());
      for (int p = 0; p < self.size; ++p)
        for (int q = 0; q < self.size; ++q) out.emplace_back(self.index[p], self.index[q], own(p, q));
    });
    addFiberWallRight();
    assembleSparse(rowBuffers_, rows, rows, coupledMatrix_, assembly_, &triplets_);
    releaseIfLarge(triplets_);
    splitSolve_ = false;
    return;
  }
  // Pair terms, gathered in parallel in particle order, the blocks told apart by their
  // index ranges: K (row, col < layer), Bx (row < layer, col = layer + f), By (row < layer,
  // col = layer + fiberCount + f), D (row = layer + f, col = layer + g). Each particle i
  // writes the rows of its own end point a: for a pair (a, e) of weight w, the square
  // w |a - e|^2 gives a's rows -w times e's coefficients (e's side writes the mirror
  // entries when it visits i) and +w times a's own, which only depend on the sum of i's
  // weights, so they are one entry per row and particle, not one per pair. A wall's
  // velocity goes to the right-hand side of i's own unknowns: a fluid particle's rows
  // directly, a fiber's through fiberWallRight_ (the particles of one fiber may be in
  // different threads' blocks).
  produceRows(n, rowBuffers_, [&](int i, std::vector<MatrixEntry>& out) {
    if (!isMovable(particles.kind[i])) return;
    const EndPoint a = endPoint(i);
    const int rotationX = layer + a.rotation, rotationY = layer + fiberCount + a.rotation;
    double own = 0.0;  // the sum of i's pair weights
    forEachNeighbour(nb, i, AllNeighbours{}, [&](int j, const Vec2& r, double, double w) {
      if (particles.fiberId[i] >= 0 && particles.fiberId[i] == particles.fiberId[j]) return;  // rigid
      const bool wall = !isMovable(particles.kind[j]);
      const double weight = c * w * (wall ? noSlipFactor(particles, j, r, nb.kernel.l0) : 1.0);
      if (weight == 0.0) return;
      own += weight;
      if (wall) {
        const Vec2 right = weight * particles.velocity[j];  // times a's coefficients
        if (particles.kind[i] == ParticleKind::Fluid) {
          layerRhs_(a.layer, 0) += right.x();
          layerRhs_(a.layer, 1) += right.y();
        } else {
          std::array<double, 3>& f = fiberWallRight_[i];
          f[0] += right.x();
          f[1] += right.y();
          f[2] += right.dot(a.arm);
        }
        return;
      }
      const EndPoint e = endPoint(j);
      out.emplace_back(a.layer, e.layer, -weight);
      if (e.rotation >= 0) {
        out.emplace_back(a.layer, layer + e.rotation, -weight * e.arm.x());
        out.emplace_back(a.layer, layer + fiberCount + e.rotation, -weight * e.arm.y());
      }
      // (e's layer against a's rotation is in e's rows: Bx and By hold layer rows only.)
      if (a.rotation >= 0 && e.rotation >= 0) out.emplace_back(rotationX, layer + e.rotation, -weight * a.arm.dot(e.arm));
    });
    if (own == 0.0) return;
    out.emplace_back(a.layer, a.layer, own);
    if (a.rotation >= 0) {
      out.emplace_back(a.layer, rotationX, own * a.arm.x());
      out.emplace_back(a.layer, rotationY, own * a.arm.y());
      out.emplace_back(rotationX, rotationX, own * a.arm.squaredNorm());
    }
  });
  addFiberWallRight();
  // All blocks as one matrix of layer + 2 fiberCount columns, assembled on both threads
  // from the fibers' own terms and the threads' pair terms in place; the blocks are its
  // column and row ranges. K's columns hold K's rows only: the stream writes Bx and By as
  // (layer row, rotation column) and D in the rotations' columns.
  assembleSparse(rowBuffers_, layer + fiberCount, layer + 2 * fiberCount, blocks_, assembly_, &triplets_);
  releaseIfLarge(triplets_);
  copyBlock(blocks_, 0, layer, 0, layer, matrix_);
  copyBlock(blocks_, layer, fiberCount, 0, layer, couplingX_);
  copyBlock(blocks_, layer + fiberCount, fiberCount, 0, layer, couplingY_);
  copyBlock(blocks_, layer, fiberCount, layer, fiberCount, rotationMatrix_);
  releaseIfLarge(blocks_);
  splitSolve_ = solver_->factors(matrix_);
  if (splitSolve_) {
    rotationFactor_.compute(rotationMatrix_);  // the Schur CG's preconditioner
  } else {
    // An iterative solver gains nothing from the split (each K solve would be a new
    // iteration): it gets the whole matrix, and the blocks are not needed again.
    coupleBlocks(matrix_, couplingX_, couplingY_, rotationMatrix_, coupledMatrix_);
    for (SparseMatrix* m : {&matrix_, &couplingX_, &couplingY_, &rotationMatrix_}) releaseIfLarge(*m);
  }
  // A rotation counts as settled when it changes the velocity at the fiber's ends by less
  // than a part in kRotationTolerance of the fastest velocity in the solve.
  halfLength_.resize(fiberCount);
  for (int f = 0; f < fiberCount; ++f) halfLength_[f] = 0.5 * fibers.length(fibers.fibers[f]);
}

ImplicitViscosityReport ImplicitViscosity::solveWithFibers(ParticleSet& particles, const std::vector<Vec2>* extra) {
  const FiberSet& fibers = *assembledFibers_;
  const int n = static_cast<int>(particles.size());
  const int fiberBase = static_cast<int>(particleOf_.size());
  const double rho = fluidDensity_, dt = dt_;
  layerB_ = layerRhs_;
  rotationB_ = rotationRhs_;
  if (extra) {
    for (int row = 0; row < fiberBase; ++row) layerB_.row(row) += (rho * dt) * (*extra)[particleOf_[row]].transpose();
    // an extra force density rho a_i on each fiber particle (a pressure gradient)
    for (int i = 0; i < n; ++i) {
      if (particles.kind[i] != ParticleKind::Fiber) continue;
      const int f = particles.fiberId[i];
      const Fiber& fiber = fibers.fibers[f];
      const Vec2 d = fibers.offset(fiber, particles.id[i] - fiber.firstId);
      const Vec2 force = rho * (*extra)[i];
      layerB_.row(fiberBase + f) += dt * force.transpose();
      rotationB_[f] += dt * (d.x() * force.y() - d.y() * force.x());
    }
  }
  ImplicitViscosityReport report;
  report.rigidFibers = fibers.size();
  if (!(splitSolve_ ? solveSplit(report) : solveWhole(report))) return report;
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (!isMovable(particles.kind[i])) continue;
    if (particles.kind[i] == ParticleKind::Fluid) {
      const int row = unknownOf_[i];
      particles.velocity[i] = Vec2(layerSolution_(row, 0), layerSolution_(row, 1));
    } else {
      const int f = particles.fiberId[i];
      const Fiber& fiber = fibers.fibers[f];
      const Vec2 d = fibers.offset(fiber, particles.id[i] - fiber.firstId);
      particles.velocity[i] = Vec2(layerSolution_(fiberBase + f, 0), layerSolution_(fiberBase + f, 1)) +
                              rotation_[f] * Vec2(-d.y(), d.x());
    }
  }
  return report;
}

bool ImplicitViscosity::solveWhole(ImplicitViscosityReport& report) {
  const int layer = static_cast<int>(layerB_.rows()), fiberCount = static_cast<int>(rotation_.size());
  Eigen::MatrixXd b(2 * layer + fiberCount, 1), x(2 * layer + fiberCount, 1);
  b << layerB_.col(0), layerB_.col(1), rotationB_;
  x << layerSolution_.col(0), layerSolution_.col(1), rotation_;
  const SolveReport r = solver_->solveColumns(coupledMatrix_, b, x, matrixSolved_);
  report.method = solver_->methodFor(coupledMatrix_.rows());
  matrixSolved_ = true;
  report.iterations = r.iterations;
  if (!r.ok) {
    report.ok = false;
    report.message = "implicit viscosity with rigid fibers: " + r.message;
    return false;
  }
  layerSolution_.col(0) = x.col(0).head(layer);
  layerSolution_.col(1) = x.col(0).segment(layer, layer);
  rotation_ = x.col(0).tail(fiberCount);
  return true;
}

// Conjugate gradients on the rotations' Schur complement S = D - Bx' K^-1 Bx - By' K^-1 By,
// preconditioned by D, from the last solve's rotations; the layers' solution is kept equal
// to K^-1 (b - B omega) along the way, one K solve (both layers) per iteration.
bool ImplicitViscosity::solveSplit(ImplicitViscosityReport& report) {
  const int fiberCount = static_cast<int>(rotation_.size());
  // K X = B, the layers' solve: factored once per assembled matrix.
  const auto solveLayers = [&](const Eigen::MatrixXd& rhs, Eigen::MatrixXd& solution) {
    const SolveReport r = solver_->solveColumns(matrix_, rhs, solution, matrixSolved_);
    report.method = solver_->methodFor(matrix_.rows());
    matrixSolved_ = true;
    report.iterations += r.iterations;
    if (!r.ok) {
      report.ok = false;
      report.message = "implicit viscosity with rigid fibers: " + r.message;
    }
    return r.ok;
  };
  const auto couple = [&](const Eigen::VectorXd& omega, Eigen::MatrixXd& out) {
    out.resize(couplingX_.rows(), 2);
    out.col(0) = couplingX_ * omega;
    out.col(1) = couplingY_ * omega;
  };
  const auto torque = [&](const Eigen::MatrixXd& layers) -> Eigen::VectorXd {
    return couplingX_.transpose() * layers.col(0) + couplingY_.transpose() * layers.col(1);
  };
  couple(rotation_, layerWork_);
  layerWork_ = layerB_ - layerWork_;
  if (!solveLayers(layerWork_, layerSolution_)) return false;
  Eigen::VectorXd residual = rotationB_ - torque(layerSolution_) - rotationMatrix_ * rotation_;
  Eigen::VectorXd z = rotationFactor_.solve(residual), direction, product;
  double rz = residual.dot(z), rzLast = 0.0;
  // D^-1 r is the rotations' next correction, near enough (D^-1 S has its eigenvalues in
  // (0, 1], about [0.5, 1] here): done when it moves the fibers' ends by less than a part
  // in kRotationTolerance of the fastest velocity in the solve.
  const auto settled = [&] {
    double size = 0.0;
    for (int f = 0; f < fiberCount; ++f) size = std::max(size, std::abs(z[f]) * halfLength_[f]);
    return !(size > kRotationTolerance * layerSolution_.cwiseAbs().maxCoeff());  // NaN too: the step's checks catch it
  };
  for (int iteration = 0; !settled(); ++iteration) {
    if (iteration == kMaxRotationIterations) {
      report.ok = false;
      report.message = "implicit viscosity with rigid fibers: the fiber rotations did not settle in " +
                       std::to_string(iteration) + " iterations";
      return false;
    }
    direction = iteration == 0 ? z : Eigen::VectorXd(z + (rz / rzLast) * direction);
    couple(direction, layerWork_);
    searchLayers_.setZero(layerWork_.rows(), 2);
    if (!solveLayers(layerWork_, searchLayers_)) return false;
    product = rotationMatrix_ * direction - torque(searchLayers_);
    const double alpha = rz / direction.dot(product);
    rotation_ += alpha * direction;
    layerSolution_ -= alpha * searchLayers_;
    residual -= alpha * product;
    z = rotationFactor_.solve(residual);
    rzLast = rz;
    rz = residual.dot(z);
  }
  return true;
}

}  // namespace fibermps
