#include "mps/ViscosityExplicit.h"

#include "mps/NoSlip.h"

namespace fibermps {

void predictExplicitViscosity(ParticleSet& particles, const Neighbourhood& nb,
                              const SolverSettings& settings, double dt, std::vector<Vec2>& acceleration) {
  const double mu = settings.fluid.viscosity;
  const int n = static_cast<int>(particles.size());
  acceleration.assign(n, Vec2::Zero());
  const double c = 2.0 * Kernel::dim / (nb.kernel.lambda * nb.kernel.n0);
  for (int i = 0; i < n; ++i) {
    if (!isMovable(particles.kind[i])) continue;
    Vec2 laplacian = Vec2::Zero();
    if (mu > 0.0) {
      // Eq. 4, walls entering with their prescribed velocity extrapolated for no-slip.
      forEachNeighbour(nb, i, AllNeighbours{}, [&](int j, const Vec2& r, double, double w) {
        const Vec2 du = particles.velocity[j] - particles.velocity[i];
        laplacian += isMovable(particles.kind[j]) ? w * du : (w * noSlipFactor(particles, j, r, nb.kernel.l0)) * du;
      });
    }
    acceleration[i] = (mu / settings.densityOf(particles.kind[i])) * c * laplacian;
  }
  for (int i = 0; i < n; ++i) {
    if (!isMovable(particles.kind[i])) continue;
    particles.velocity[i] += dt * acceleration[i];
    particles.position[i] += dt * particles.velocity[i];
  }
}

}  // namespace fibermps
