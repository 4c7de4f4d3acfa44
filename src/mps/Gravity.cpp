#include "mps/Gravity.h"

namespace fibermps {

void applyGravity(ParticleSet& particles, const Vec2& gravity, double dt) {
  const Vec2 increment = dt * gravity;
  const int n = static_cast<int>(particles.size());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i)
    if (isMovable(particles.kind[i])) particles.velocity[i] += increment;
}

}  // namespace fibermps
