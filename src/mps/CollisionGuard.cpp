#include "mps/CollisionGuard.h"

namespace fibermps {

int applyCollisionGuard(ParticleSet& particles, const Neighbourhood& nb,
                        const CollisionSettings& settings, double dt,
                        std::vector<Vec2>& velocityChange) {
  const int n = static_cast<int>(particles.size());
  const double limit = settings.distanceRatio * nb.kernel.l0;
  const double limit2 = limit * limit;
  int collisions = 0;
  velocityChange.assign(n, Vec2::Zero());
  // Jacobi style (changes from the velocities before the guard): independent of order.
#pragma omp parallel for schedule(static) reduction(+ : collisions)
  for (int i = 0; i < n; ++i) {
    // Fluid against fluid and walls only (see the header for why not fibers).
    if (particles.kind[i] != ParticleKind::Fluid) continue;
    forEachNeighbour(nb, i, AllNeighbours{}, [&](int j, const Vec2& r, double r2, double) {
      if (r2 >= limit2) return;
      if (particles.kind[j] == ParticleKind::Fiber) return;
      const Vec2 normal = r / std::sqrt(r2);
      const double approach = (particles.velocity[i] - particles.velocity[j]).dot(normal);
      if (approach <= 0.0) return;
      // Two fluid particles share the exchange equally; against a wall i takes all of it.
      const double share = isMovable(particles.kind[j]) ? 0.5 : 1.0;
      velocityChange[i] -= (share * (1.0 + settings.restitution) * approach) * normal;
      ++collisions;
    });
  }
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (particles.kind[i] != ParticleKind::Fluid) continue;
    particles.velocity[i] += velocityChange[i];
    particles.position[i] += dt * velocityChange[i];
  }
  return collisions;
}

}  // namespace fibermps
