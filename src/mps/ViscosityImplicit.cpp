#include "mps/ViscosityImplicit.h"

#include "mps/NoSlip.h"

namespace fibermps {

ImplicitViscosity::ImplicitViscosity(const std::string& solver, double tolerance, int maxIterations)
    : solver_(makeLinearSolver(solver, tolerance, maxIterations)) {}

ImplicitViscosityReport ImplicitViscosity::predict(ParticleSet& particles, const Neighbourhood& nb,
                                                   double nu, const Vec2& gravity, double dt,
                                                   const std::vector<Vec2>* extra,
                                                   const std::vector<Vec2>* start) {
  if (fibers_) return predictWithFibers(particles, nb, nu, gravity, dt, extra, start);
  const int n = static_cast<int>(particles.size());
  unknownOf_.assign(n, -1);
  particleOf_.clear();
  for (int i = 0; i < n; ++i) {
    if (!isMovable(particles.kind[i])) continue;
    unknownOf_[i] = static_cast<int>(particleOf_.size());
    particleOf_.push_back(i);
  }
  const int m = static_cast<int>(particleOf_.size());
  const double c = dt * nu * 2.0 * Kernel::dim / (nb.kernel.lambda * nb.kernel.n0);
  Eigen::VectorXd bx(m), by(m), x(m), y(m);
  triplets_.clear();
  for (int row = 0; row < m; ++row) {
    const int i = particleOf_[row];
    double diagonal = 1.0;
    Vec2 rhs = (start ? (*start)[i] : particles.velocity[i]) + dt * gravity;
    if (extra) rhs += dt * (*extra)[i];
    forEachNeighbour(nb, i, AllNeighbours{}, [&](int j, const Vec2& r, double, double w) {
      const int col = unknownOf_[j];
      if (col >= 0) {
        diagonal += c * w;
        triplets_.emplace_back(row, col, -c * w);
      } else {  // wall: prescribed velocity, extrapolated for no-slip at its surface
        const double a = c * w * noSlipFactor(particles, j, r, nb.kernel.l0);
        diagonal += a;
        rhs += a * particles.velocity[j];
      }
    });
    triplets_.emplace_back(row, row, diagonal);
    bx[row] = rhs.x();
    by[row] = rhs.y();
    x[row] = particles.velocity[i].x();
    y[row] = particles.velocity[i].y();
  }
  matrix_.resize(m, m);
  matrix_.setFromTriplets(triplets_.begin(), triplets_.end());

  ImplicitViscosityReport report;
  for (auto [b, u] : {std::pair{&bx, &x}, std::pair{&by, &y}}) {
    const SolveReport r = solver_->solve(matrix_, *b, *u);
    report.iterations += r.iterations;
    if (!r.ok) {
      report.ok = false;
      report.message = "implicit viscosity: " + r.message;
    }
  }
  for (int row = 0; row < m; ++row) {
    const int i = particleOf_[row];
    particles.velocity[i] = Vec2(x[row], y[row]);
    if (!start) particles.position[i] += dt * particles.velocity[i];
  }
  return report;
}

}  // namespace fibermps
