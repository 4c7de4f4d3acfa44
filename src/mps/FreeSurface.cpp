#include "mps/FreeSurface.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fibermps {

NeighbourMoment neighbourMoment(const Neighbourhood& nb, int i) {
  NeighbourMoment m;
  forEachNeighbour(nb, i, AllNeighbours{}, [&](int, const Vec2& r, double, double w) {
    m.moment += w * r;
    m.weight += w;
  });
  return m;
}

namespace {

// Distance from particle i to the weighted centre of its neighbours, in l0.
double neighbourAsymmetry(const Neighbourhood& nb, int i) {
  const NeighbourMoment m = neighbourMoment(nb, i);
  if (m.weight == 0.0) return std::numeric_limits<double>::infinity();
  return m.moment.norm() / (m.weight * nb.kernel.l0);
}

}  // namespace

int detectFreeSurface(ParticleSet& particles, const Neighbourhood& nb,
                      const std::vector<int>& neighbourCount, const SurfaceCriteria& criteria) {
  const int n = static_cast<int>(particles.size());
  const double pndLimit = criteria.beta * nb.kernel.n0;
  const double countLimit = criteria.neighbourRatio * nb.kernel.neighbours0;
  const double depletedLimit = criteria.betaDepleted * nb.kernel.n0;
  int surface = 0;
#pragma omp parallel for schedule(static) reduction(+ : surface)
  for (int i = 0; i < n; ++i) {
    bool onSurface = particles.kind[i] != ParticleKind::DummyWall && particles.pnd[i] < pndLimit &&
                     neighbourCount[i] < countLimit;
    if (onSurface && criteria.asymmetry > 0.0 && particles.pnd[i] >= depletedLimit)
      onSurface = neighbourAsymmetry(nb, i) > criteria.asymmetry;
    particles.freeSurface[i] = onSurface ? 1 : 0;
    surface += onSurface;
  }
  return surface;
}

void markPressureCarriers(ParticleSet& particles, const Neighbourhood& nb) {
  const int n = static_cast<int>(particles.size());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const ParticleKind kind = particles.kind[i];
    if (kind != ParticleKind::Wall) {
      particles.carriesPressure[i] = kind != ParticleKind::DummyWall;
      continue;
    }
    bool nearFluid = false;
    forEachNeighbour(nb, i, [&](int j) { return isMovable(particles.kind[j]); },
                     [&](int, const Vec2&, double, double) { nearFluid = true; });
    particles.carriesPressure[i] = nearFluid;
  }
}

bool fluidFillsContainer(const ParticleSet& particles, const Domain& domain, double cell) {
  if (particles.size() == 0) return false;
  // Cells over the particles' bounding box, padded by one cell on open axes (the outside
  // of the walls); a periodic axis is cut into whole cells of its period.
  Vec2 lo = particles.position[0], hi = lo;
  for (const Vec2& p : particles.position) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  int count[2];
  double size[2];
  for (int a = 0; a < 2; ++a) {
    if (domain.periodic[a]) {
      count[a] = std::max(1, static_cast<int>(std::floor(domain.length(a) / cell)));
      size[a] = domain.length(a) / count[a];
      lo[a] = domain.lo[a];
    } else {
      lo[a] -= cell;
      count[a] = static_cast<int>(std::ceil((hi[a] + cell - lo[a]) / cell)) + 1;
      size[a] = cell;
    }
  }
  const auto index = [&](int a, double x) {
    return std::clamp(static_cast<int>(std::floor((x - lo[a]) / size[a])), 0, count[a] - 1);
  };
  std::vector<std::uint8_t> occupied(static_cast<std::size_t>(count[0]) * count[1], 0);  // 1 any, 2 movable
  for (std::size_t i = 0; i < particles.size(); ++i) {
    Vec2 p = particles.position[i];
    domain.wrap(p);
    std::uint8_t& c = occupied[static_cast<std::size_t>(index(1, p.y())) * count[0] + index(0, p.x())];
    c = std::max<std::uint8_t>(c, isMovable(particles.kind[i]) ? 2 : 1);
  }
  for (int y = 0; y < count[1]; ++y)
    for (int x = 0; x < count[0]; ++x) {
      if (occupied[static_cast<std::size_t>(y) * count[0] + x] != 2) continue;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          int nx = x + dx, ny = y + dy;
          if (domain.periodic[0]) nx = (nx + count[0]) % count[0];
          if (domain.periodic[1]) ny = (ny + count[1]) % count[1];
          if (nx < 0 || ny < 0 || nx >= count[0] || ny >= count[1]) return false;
          if (occupied[static_cast<std::size_t>(ny) * count[0] + nx] == 0) return false;
        }
    }
  return true;
}

}  // namespace fibermps
