#include "mps/StokesPressure.h"

namespace fibermps {

double StokesPressure::at(const ParticleSet& p, std::size_t i) const {
  const int id = p.id[i];
  return id < static_cast<int>(byId_.size()) ? byId_[id] : 0.0;
}

void StokesPressure::carryOver(const ParticleSet& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int id = p.id[i];
    if (id >= static_cast<int>(byId_.size())) byId_.resize(id + 1, 0.0);
    byId_[id] = isMovable(p.kind[i]) && !p.freeSurface[i] ? p.pressure[i] : 0.0;
  }
}

void StokesPressure::extendToWalls(const ParticleSet& p, const Neighbourhood& nb) {
  const auto movable = [&](int j) { return isMovable(p.kind[j]); };
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (isMovable(p.kind[i])) continue;
    double sum = 0.0, weight = 0.0;
    forEachNeighbour(nb, static_cast<int>(i), movable, [&](int j, const Vec2&, double, double w) {
      sum += w * q_[j];
      weight += w;
    });
    q_[i] = weight > 0.0 ? sum / weight : 0.0;
  }
}

ImplicitViscosityReport StokesPressure::predict(ParticleSet& p, const Neighbourhood& nb,
                                                ImplicitViscosity& viscosity, double nu, double mu,
                                                double density, const Vec2& gravity, double dt) {
  const std::size_t n = p.size();
  q_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) q_[i] = at(p, i);
  start_ = p.velocity;
  startPosition_ = p.position;
  force_.assign(n, Vec2::Zero());
  // Q is solved on the movable particles and extended to the walls beside them; its
  // divergence sees every neighbour, so walls still hold the fluid.
  const auto movable = [&](int j) { return isMovable(p.kind[j]); };
  const auto solving = [&](std::size_t i) { return isMovable(p.kind[i]) && !p.freeSurface[i]; };

  ImplicitViscosityReport report;
  long iterations = 0;
  for (int m = 0;; ++m) {
    extendToWalls(p, nb);
    for (std::size_t i = 0; i < n; ++i)
      force_[i] = isMovable(p.kind[i])
                      ? Vec2((-1.0 / density) * gradientAt(nb, static_cast<int>(i), q_, q_[i]))
                      : Vec2::Zero();
    report = viscosity.predict(p, nb, nu, gravity, dt, &force_, &start_);
    iterations += report.iterations;
    if (!report.ok || m == settings_.iterations) break;
    const double step = settings_.relaxation * mu;
    for (std::size_t i = 0; i < n; ++i)
      q_[i] = solving(i) ? q_[i] - step * divergenceAt(nb, static_cast<int>(i), p.velocity) : 0.0;
    average_ = q_;
    for (std::size_t i = 0; i < n; ++i) {
      if (!solving(i)) continue;
      double sum = q_[i], weight = 1.0;
      forEachNeighbour(nb, static_cast<int>(i), movable, [&](int j, const Vec2&, double, double w) {
        sum += w * q_[j];
        weight += w;
      });
      average_[i] = sum / weight;
    }
    q_.swap(average_);
  }
  report.iterations = iterations;
  for (std::size_t i = 0; i < n; ++i)
    if (isMovable(p.kind[i])) p.position[i] = startPosition_[i] + dt * p.velocity[i];
  for (std::size_t i = 0; i < n; ++i) {
    const int id = p.id[i];
    if (id >= static_cast<int>(byId_.size())) byId_.resize(id + 1, 0.0);
    byId_[id] = q_[i];
  }
  return report;
}

}  // namespace fibermps
