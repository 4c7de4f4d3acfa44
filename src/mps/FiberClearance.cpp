#include "mps/FiberClearance.h"

#include <cmath>

namespace fibermps {

int keepFluidOutOfFibers(ParticleSet& particles, const Neighbourhood& nb, double clearance,
                         std::vector<Vec2>& move) {
  const int n = static_cast<int>(particles.size());
  const auto fiber = [&](int j) { return particles.kind[j] == ParticleKind::Fiber; };
  move.assign(n, Vec2::Zero());
  int moved = 0;
#pragma omp parallel for schedule(static) reduction(+ : moved)
  for (int i = 0; i < n; ++i) {
    if (particles.kind[i] != ParticleKind::Fluid) continue;
    bool close = false;
    forEachNeighbour(nb, i, fiber, [&](int, const Vec2& r, double r2, double) {
      const double d = std::sqrt(r2);
      if (d >= clearance) return;
      move[i] -= ((clearance - d) / d) * r;
      close = true;
    });
    moved += close;
  }
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    particles.position[i] += move[i];
    nb.domain.wrap(particles.position[i]);
  }
  return moved;
}

}  // namespace fibermps
