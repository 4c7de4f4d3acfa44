#include "mps/SurfacePressure.h"

#include <algorithm>
#include <cmath>

#include "mps/FreeSurface.h"

namespace fibermps {

void extrapolateSurfacePressure(ParticleSet& particles, const Neighbourhood& nb,
                                const std::vector<int>& unknownOfParticle) {
  const int n = static_cast<int>(particles.size());
  const double l0 = nb.kernel.l0, delta = kSurfaceOffset * l0;
  std::vector<double> extrapolated(n, 0.0);
#pragma omp parallel for schedule(static)
  for (int j = 0; j < n; ++j) {
    if (!particles.freeSurface[j] || !isMovable(particles.kind[j])) continue;
    Vec2 normal = -neighbourMoment(nb, j).moment;  // outward: away from the neighbours
    if (!(normal.squaredNorm() > 0.0)) continue;
    normal.normalize();
    double sum = 0.0, weight = 0.0;
    forEachNeighbour(nb, j, AllNeighbours{}, [&](int k, const Vec2& r, double, double w) {
      if (unknownOfParticle[k] < 0) return;
      const double d = std::max(-r.dot(normal), 0.5 * l0);  // from k out to j
      sum += w * particles.pressure[k] * delta / (d + delta);
      weight += w;
    });
    if (weight > 0.0) extrapolated[j] = sum / weight;
  }
  for (int j = 0; j < n; ++j)
    if (extrapolated[j] != 0.0) particles.pressure[j] = extrapolated[j];
}

}  // namespace fibermps
