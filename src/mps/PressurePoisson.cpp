#include "mps/PressurePoisson.h"

#include <cmath>

#include "mps/SurfacePressure.h"

namespace fibermps {

void assemblePressureSystem(const ParticleSet& particles, const Neighbourhood& nb,
                            const PressureSettings& settings, double density, double dt,
                            PressureSystem& system) {
  const int n = static_cast<int>(particles.size());
  system.unknownOfParticle.assign(n, -1);
  system.particleOfUnknown.clear();
  for (int i = 0; i < n; ++i) {
    if (!isPressureUnknown(particles, i)) continue;
    system.unknownOfParticle[i] = static_cast<int>(system.particleOfUnknown.size());
    system.particleOfUnknown.push_back(i);
  }
  const int m = static_cast<int>(system.particleOfUnknown.size());
  const Kernel& k = nb.kernel;
  const double laplaceCoefficient = 2.0 * Kernel::dim / (k.lambda * k.n0);
  const double compressibilityDiagonal = settings.compressibility * density / (dt * dt);
  const bool mixed = settings.source == PressureSource::Mixed;
  const bool extrapolated = settings.surface == SurfacePressure::Extrapolated;
  const std::vector<Vec2>& u = particles.velocity;

  system.rhs.resize(m);
  system.solution.resize(m);
  produceRows(m, system.rowBuffers, [&](int row, std::vector<MatrixEntry>& out) {
    const int i = system.particleOfUnknown[row];
    double diagonal = compressibilityDiagonal, divergenceSum = 0.0;
    // One pass: the Laplacian over the pressure carriers, the divergence (the model of
    // divergenceAt) over every neighbour.
    forEachNeighbour(nb, i, AllNeighbours{}, [&](int j, const Vec2& r, double r2, double w) {
      if (mixed) divergenceSum += (u[j] - u[i]).dot(r) * w / r2;
      if (!particles.carriesPressure[j]) return;
      double a = laplaceCoefficient * w;
      if (extrapolated && particles.freeSurface[j] && system.unknownOfParticle[j] < 0)
        a *= surfacePairFactor(std::sqrt(r2), k.l0);
      diagonal += a;
      const int col = system.unknownOfParticle[j];
      if (col >= 0) out.emplace_back(row, col, -a);
    });
    out.emplace_back(row, row, diagonal);

    const double compression = (particles.pnd[i] - k.n0) / k.n0;
    const double divergence = (Kernel::dim / k.n0) * divergenceSum;
    system.rhs[row] = settings.pndRelaxation * density / (dt * dt) * compression -
                      (mixed ? density / dt * divergence : 0.0);
    system.solution[row] = particles.pressure[i];
  }, nb.list.index.size() + static_cast<std::size_t>(m));  // at most a neighbour each, and the diagonal
  assembleSparse(system.rowBuffers, m, m, system.matrix, system.assembly);
}

void scatterPressure(const PressureSystem& system, bool clampNegative, ParticleSet& particles) {
  std::fill(particles.pressure.begin(), particles.pressure.end(), 0.0);
  for (std::size_t row = 0; row < system.particleOfUnknown.size(); ++row) {
    double p = system.solution[static_cast<Eigen::Index>(row)];
    if (clampNegative && p < 0.0) p = 0.0;
    particles.pressure[system.particleOfUnknown[row]] = p;
  }
}

}  // namespace fibermps
