// The implicit viscous predictor with fibers kept rigid inside the solve (see the header).
// Unknowns: (u_x, u_y) of each movable non-fiber particle, then (v_x, v_y, omega) of each
// fiber. Every neighbour pair (i, j) adds c w beta |a_i - a_j|^2 to the dissipation, where
// a is the velocity of the pair's end point: the particle velocity for fluid, the fiber's
// rigid velocity at a lever's length from the fiber particle towards the other particle,
// the prescribed velocity for a wall. The matrix is the mass term plus the sum of these
// squares, so it is symmetric positive definite by construction.
#include <array>

#include "mps/NoSlip.h"
#include "mps/ViscosityImplicit.h"

namespace fibermps {
namespace {

// A component of an end-point velocity as a combination of at most two unknowns.
struct Row {
  std::array<int, 2> col{-1, -1};
  std::array<double, 2> coef{0.0, 0.0};
};
struct EndPoint {
  Row x, y;
  bool fixed = false;  // a wall: its velocity is data, not unknowns
};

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
    unknownOf_[i] = 2 * static_cast<int>(particleOf_.size());
    particleOf_.push_back(i);
  }
  const int fiberBase = 2 * static_cast<int>(particleOf_.size());
  const int size = fiberBase + 3 * fiberCount;
  const double rho = fluidDensity_, rhoFiber = fibers.density, mu = nu * rho;
  const double dt = dt_;
  const double c = dt * mu * 2.0 * Kernel::dim / (nb.kernel.lambda * nb.kernel.n0);

  // Where fiber particle i meets a neighbour at displacement r: a lever of
  // FiberSet::lever x l0 out from its centre towards the neighbour, so the shear of the
  // fluid beside a fiber has an arm to turn it (see FiberSet::lever).
  const double reach = fibers.lever * nb.kernel.l0;
  const auto lever = [&](int i, const Vec2& r) {
    const Fiber& f = fibers.fibers[particles.fiberId[i]];
    return Vec2(fibers.offset(f, particles.id[i] - f.firstId) + (reach / r.norm()) * r);
  };
  const auto endPoint = [&](int i, const Vec2& towardsOther) {
    EndPoint e;
    if (particles.kind[i] == ParticleKind::Fluid) {
      e.x.col[0] = unknownOf_[i];
      e.x.coef[0] = 1.0;
      e.y.col[0] = unknownOf_[i] + 1;
      e.y.coef[0] = 1.0;
    } else if (particles.kind[i] == ParticleKind::Fiber) {
      const int base = fiberBase + 3 * particles.fiberId[i];
      const Vec2 d = lever(i, towardsOther);  // a = v + omega (-d_y, d_x)
      e.x.col = {base, base + 2};
      e.x.coef = {1.0, -d.y()};
      e.y.col = {base + 1, base + 2};
      e.y.coef = {1.0, d.x()};
    } else {
      e.fixed = true;
    }
    return e;
  };

  Eigen::VectorXd& b = rhs_[0];
  Eigen::VectorXd& x = solution_[0];
  b.setZero(size);
  x.resize(size);
  triplets_.clear();
  // Mass term and right-hand side (per unit volume l0^2 x depth).
  for (std::size_t row = 0; row < particleOf_.size(); ++row) {
    const int i = particleOf_[row];
    const Vec2 rhs = particles.velocity[i] + dt * gravity;
    const int u = 2 * static_cast<int>(row);
    triplets_.emplace_back(u, u, rho);
    triplets_.emplace_back(u + 1, u + 1, rho);
    b[u] = rho * rhs.x();
    b[u + 1] = rho * rhs.y();
    x[u] = particles.velocity[i].x();
    x[u + 1] = particles.velocity[i].y();
  }
  for (int f = 0; f < fiberCount; ++f) {
    const Fiber& fiber = fibers.fibers[f];
    const int base = fiberBase + 3 * f;
    const double mass = rhoFiber * fiber.count;
    const double inertia = fibers.inertia(fiber) / (nb.kernel.l0 * nb.kernel.l0);
    triplets_.emplace_back(base, base, mass);
    triplets_.emplace_back(base + 1, base + 1, mass);
    triplets_.emplace_back(base + 2, base + 2, inertia);
    const Vec2 fiberGravity = gravity + fiberGravity_;
    b[base] = mass * (fiber.velocity.x() + dt * fiberGravity.x());
    b[base + 1] = mass * (fiber.velocity.y() + dt * fiberGravity.y());
    b[base + 2] = inertia * fiber.angularVelocity;
    x[base] = fiber.velocity.x();
    x[base + 1] = fiber.velocity.y();
    x[base + 2] = fiber.angularVelocity;
  }
  // Pair terms: each pair once (from its lower index, or from the movable side of a wall),
  // gathered in parallel in particle order. A wall's velocity goes to the right-hand side
  // of i's own unknowns: its fluid rows directly, its fiber's rows through fiberWallRight_
  // (the particles of one fiber may be in different threads' blocks).
  using Triplet = MatrixEntry;
  const auto addSquare = [](const Row& row, double weight, std::vector<Triplet>& out) {
    for (int p = 0; p < 2; ++p)
      for (int q = 0; q < 2; ++q)
        if (row.col[p] >= 0 && row.col[q] >= 0) out.emplace_back(row.col[p], row.col[q], weight * row.coef[p] * row.coef[q]);
  };
  fiberWallRight_.assign(n, {0.0, 0.0, 0.0});
  appendRows(n, rowBuffers_, triplets_, nullptr, [&](int i, std::vector<Triplet>& out) {
    if (!isMovable(particles.kind[i])) return;
    forEachNeighbour(nb, i, AllNeighbours{}, [&](int j, const Vec2& r, double, double w) {
      const bool wall = !isMovable(particles.kind[j]);
      if (!wall && j < i) return;
      if (particles.fiberId[i] >= 0 && particles.fiberId[i] == particles.fiberId[j]) return;  // rigid
      const double weight = c * w * (wall ? noSlipFactor(particles, j, r, nb.kernel.l0) : 1.0);
      if (weight == 0.0) return;
      const EndPoint a = endPoint(i, r);
      if (wall) {
        addSquare(a.x, weight, out);
        addSquare(a.y, weight, out);
        const Vec2 right = weight * particles.velocity[j];  // times a's coefficients
        if (particles.kind[i] == ParticleKind::Fluid) {
          b[a.x.col[0]] += right.x();
          b[a.y.col[0]] += right.y();
        } else {
          std::array<double, 3>& f = fiberWallRight_[i];
          f[0] += right.x();
          f[1] += right.y();
          f[2] += right.x() * a.x.coef[1] + right.y() * a.y.coef[1];
        }
        return;
      }
      const EndPoint e = endPoint(j, Vec2(-r));
      // (a_i - a_j) as one combination of up to four unknowns per component.
      for (int component = 0; component < 2; ++component) {
        const Row& ri = component == 0 ? a.x : a.y;
        const Row& rj = component == 0 ? e.x : e.y;
        std::array<int, 4> col{ri.col[0], ri.col[1], rj.col[0], rj.col[1]};
        std::array<double, 4> coef{ri.coef[0], ri.coef[1], -rj.coef[0], -rj.coef[1]};
        for (int p = 0; p < 4; ++p)
          for (int q = 0; q < 4; ++q)
            if (col[p] >= 0 && col[q] >= 0) out.emplace_back(col[p], col[q], weight * coef[p] * coef[q]);
      }
    });
  });
  for (int i = 0; i < n; ++i) {
    if (particles.kind[i] != ParticleKind::Fiber) continue;
    const int base = fiberBase + 3 * particles.fiberId[i];
    for (int k = 0; k < 3; ++k) b[base + k] += fiberWallRight_[i][k];
  }
  matrix_.resize(size, size);
  matrix_.setFromTriplets(triplets_.begin(), triplets_.end());
}

ImplicitViscosityReport ImplicitViscosity::solveWithFibers(ParticleSet& particles, const std::vector<Vec2>* extra) {
  const FiberSet& fibers = *assembledFibers_;
  const int n = static_cast<int>(particles.size());
  const int fiberBase = 2 * static_cast<int>(particleOf_.size());
  const double rho = fluidDensity_, dt = dt_;
  Eigen::VectorXd& b = b_;
  Eigen::VectorXd& x = solution_[0];
  b = rhs_[0];
  if (extra) {
    for (std::size_t row = 0; row < particleOf_.size(); ++row) {
      const Vec2& a = (*extra)[particleOf_[row]];
      b[2 * row] += rho * dt * a.x();
      b[2 * row + 1] += rho * dt * a.y();
    }
    // an extra force density rho a_i on each fiber particle (a pressure gradient)
    for (int i = 0; i < n; ++i) {
      if (particles.kind[i] != ParticleKind::Fiber) continue;
      const Fiber& f = fibers.fibers[particles.fiberId[i]];
      const Vec2 d = fibers.offset(f, particles.id[i] - f.firstId);
      const Vec2 force = rho * (*extra)[i];
      const int base = fiberBase + 3 * particles.fiberId[i];
      b[base] += dt * force.x();
      b[base + 1] += dt * force.y();
      b[base + 2] += dt * (d.x() * force.y() - d.y() * force.x());
    }
  }
  ImplicitViscosityReport report;
  const SolveReport r = solver_->solve(matrix_, b, x);
  report.iterations = r.iterations;
  report.rigidFibers = fibers.size();
  if (!r.ok) {
    report.ok = false;
    report.message = "implicit viscosity with rigid fibers: " + r.message;
  }
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (!isMovable(particles.kind[i])) continue;
    if (particles.kind[i] == ParticleKind::Fluid) {
      particles.velocity[i] = Vec2(x[unknownOf_[i]], x[unknownOf_[i] + 1]);
    } else {
      const int f = particles.fiberId[i];
      const Fiber& fiber = fibers.fibers[f];
      const Vec2 d = fibers.offset(fiber, particles.id[i] - fiber.firstId);
      const int base = fiberBase + 3 * f;  // the fiber's (v_x, v_y, omega)
      particles.velocity[i] = Vec2(x[base], x[base + 1]) + x[base + 2] * Vec2(-d.y(), d.x());
    }
  }
  return report;
}

}  // namespace fibermps
