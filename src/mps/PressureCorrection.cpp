#include "mps/PressureCorrection.h"

#include <algorithm>

namespace fibermps {

void pressureAcceleration(const ParticleSet& particles, const Neighbourhood& nb,
                          const SolverSettings& settings, std::vector<Vec2>& out) {
  const int n = static_cast<int>(particles.size());
  const auto carriesPressure = [&](int j) { return particles.carriesPressure[j] != 0; };
  out.assign(n, Vec2::Zero());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (!isMovable(particles.kind[i])) continue;
    double minimum = particles.pressure[i];
    forEachNeighbour(nb, i, carriesPressure, [&](int j, const Vec2&, double, double) {
      minimum = std::min(minimum, particles.pressure[j]);
    });
    out[i] = (-1.0 / settings.densityOf(particles.kind[i])) * gradientAt(nb, i, particles.pressure, minimum, carriesPressure);
  }
}

int correctWithPressureGradient(ParticleSet& particles, const Neighbourhood& nb,
                                const SolverSettings& settings, double dt, std::vector<Vec2>& acceleration) {
  pressureAcceleration(particles, nb, settings, acceleration);
  const double limit = settings.pressure.maxCorrection * nb.kernel.l0;
  const int n = static_cast<int>(particles.size());
  int limited = 0;
#pragma omp parallel for schedule(static) reduction(+ : limited)
  for (int i = 0; i < n; ++i) {
    if (!isMovable(particles.kind[i])) continue;
    const double shift = dt * dt * acceleration[i].norm();
    if (limit > 0.0 && shift > limit) {
      acceleration[i] *= limit / shift;
      ++limited;
    }
    particles.velocity[i] += dt * acceleration[i];
    particles.position[i] += dt * dt * acceleration[i];
  }
  return limited;
}

}  // namespace fibermps
