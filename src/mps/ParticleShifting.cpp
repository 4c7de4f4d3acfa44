#include "mps/ParticleShifting.h"

#include <algorithm>
#include <cmath>

#include "mps/VelocityGradient.h"

namespace fibermps {
ShiftingReport shiftParticles(ParticleSet& particles, const Neighbourhood& nb, double coefficient, double cap,
                              double dt, ShiftingBuffers& b) {
  const int n = static_cast<int>(particles.size());
  const Kernel& k = nb.kernel;
  const double l0 = k.l0, re = k.re;
  b.concentrationGradient.assign(n, Vec2::Zero());
  b.normal.assign(n, Vec2::Zero());
  b.move.assign(n, Vec2::Zero());
  b.which.assign(n, 0);
  // Outward normals of the surface particles: against the concentration gradient.
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (particles.kind[i] != ParticleKind::Fluid && particles.kind[i] != ParticleKind::Fiber) continue;
    Vec2 gradient = Vec2::Zero();
    forEachNeighbour(nb, i, AllNeighbours{}, [&](int, const Vec2& r, double r2, double) {
      const double d = std::sqrt(r2);
      gradient -= (k.smoothSlope(d) / (k.smooth0 * d)) * r;  // r points to j: C grows towards j
    });
    b.concentrationGradient[i] = gradient;
    if (particles.freeSurface[i] && gradient.squaredNorm() > 0.0) b.normal[i] = -gradient.normalized();
  }
  const double limit = cap * l0;
  int shifted = 0, limited = 0;
  double largest = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : shifted, limited) reduction(max : largest)
  for (int i = 0; i < n; ++i) {
    if (particles.kind[i] != ParticleKind::Fluid) continue;
    Vec2 normal = b.normal[i];
    if (!particles.freeSurface[i]) {  // next to the surface: its surface neighbours' normal
      forEachNeighbour(nb, i, [&](int j) { return particles.freeSurface[j] != 0; },
                       [&](int j, const Vec2&, double, double) { normal += b.normal[j]; });
      if (normal.squaredNorm() > 0.0) normal.normalize();
    }
    Vec2 dr = -(coefficient * re * particles.velocity[i].norm() * dt) * b.concentrationGradient[i];
    if (normal.squaredNorm() > 0.0) dr -= dr.dot(normal) * normal;
    const double length = dr.norm();
    if (length == 0.0) continue;
    if (length > limit) {
      dr *= limit / length;
      ++limited;
    }
    b.move[i] = dr;
    b.which[i] = 1;
    ++shifted;
    largest = std::max(largest, std::min(length, limit) / l0);
  }
  // The velocity at the new position, from the gradient at the old one.
  velocityGradients(nb, particles, b.which, b.gradient);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (!b.which[i]) continue;
    particles.velocity[i] += b.gradient[i] * b.move[i];
    particles.position[i] += b.move[i];
  }
  return {shifted, limited, largest};
}

}  // namespace fibermps
