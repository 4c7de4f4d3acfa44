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

void StokesPressure::collectPairs(const ParticleSet& p, const Neighbourhood& nb) {
  // The predictor moves no particle, so the pairs within re hold for every iteration:
  // found once, without the neighbour list's skin. Each keeps its index (4 bytes); the
  // weight and the gradient coefficient are recomputed from the positions where they are
  // used (pairWeight), to the bit what the search found (keeping the weight too took 12
  // bytes a pair, the coefficient 32). Counted first, then written in place.
  const int n = static_cast<int>(p.size());
  support_.offset.assign(static_cast<std::size_t>(n) + 1, 0);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    int count = 0;
    forEachNeighbour(nb, i, AllNeighbours{}, [&](int, const Vec2&, double, double) { ++count; });
    support_.offset[i + 1] = count;
  }
  for (int i = 0; i < n; ++i) support_.offset[i + 1] += support_.offset[i];
  support_.index.resize(support_.offset[n]);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    int s = support_.offset[i];
    forEachNeighbour(nb, i, AllNeighbours{}, [&](int j, const Vec2&, double, double) { support_.index[s++] = j; });
  }
}

void StokesPressure::addMovableNeighbours(const ParticleSet& p, const Neighbourhood& pairs, int i, double& sum,
                                          double& weight) const {
  for (int s = support_.begin(i); s < support_.end(i); ++s) {
    const int j = support_.index[s];
    if (!isMovable(p.kind[j])) continue;
    const double w = pairWeight(pairs, i, j);
    sum += w * q_[j];
    weight += w;
  }
}

void StokesPressure::extendToWalls(const ParticleSet& p, const Neighbourhood& pairs) {
  const int n = static_cast<int>(p.size());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (isMovable(p.kind[i])) continue;
    double sum = 0.0, weight = 0.0;
    addMovableNeighbours(p, pairs, i, sum, weight);
    q_[i] = weight > 0.0 ? sum / weight : 0.0;
  }
}

ImplicitViscosityReport StokesPressure::predict(ParticleSet& p, const Neighbourhood& nb,
                                                ImplicitViscosity& viscosity, double nu, double mu,
                                                double density, double dt) {
  const std::size_t n = p.size();
  const int count = static_cast<int>(n);
  q_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) q_[i] = at(p, i);
  force_.assign(n, Vec2::Zero());
  collectPairs(p, nb);
  const Neighbourhood pairs{nb.position, support_, nb.kernel, nb.domain};
  const double scale = Kernel::dim / nb.kernel.n0;
  // Pair s of i, d/n0 w r / |r|^2: grad and div of Eq. 3 are sums of it times differences.
  const auto coefficient = [&](int i, int s) {
    const int j = support_.index[s];
    const Vec2 r = pairs.displacement(i, j);
    return Vec2((scale * pairWeight(pairs, i, j) / r.squaredNorm()) * r);
  };
  // The viscous assembly visits the same pairs: over them it skips none of the skin's.
  viscosity.assemble(p, pairs, nu, Vec2::Zero(), dt);
  // Q is solved on the movable particles and extended to the walls beside them; its
  // divergence sees every neighbour, so walls still hold the fluid.
  const auto solving = [&](std::size_t i) { return isMovable(p.kind[i]) && !p.freeSurface[i]; };

  ImplicitViscosityReport report;
  long iterations = 0;
  for (int m = 0;; ++m) {
    extendToWalls(p, pairs);
#pragma omp parallel for schedule(static)
    for (int i = 0; i < count; ++i) {
      if (!isMovable(p.kind[i])) continue;
      Vec2 gradient = Vec2::Zero();
      for (int s = support_.begin(i); s < support_.end(i); ++s)
        gradient += (q_[support_.index[s]] - q_[i]) * coefficient(i, s);
      force_[i] = (-1.0 / density) * gradient;
    }
    viscosity.loosen(m < settings_.iterations ? settings_.tolerance : 0.0);
    report = viscosity.solve(p, &force_);
    iterations += report.iterations;
    if (!report.ok || m == settings_.iterations) break;
    const double step = settings_.relaxation * mu;
#pragma omp parallel for schedule(static)
    for (int i = 0; i < count; ++i) {
      if (!solving(i)) {
        if (isMovable(p.kind[i])) q_[i] = 0.0;
        continue;
      }
      double divergence = 0.0;
      for (int s = support_.begin(i); s < support_.end(i); ++s)
        divergence += (p.velocity[support_.index[s]] - p.velocity[i]).dot(coefficient(i, s));
      q_[i] -= step * divergence;
    }
    average_ = q_;
#pragma omp parallel for schedule(static)
    for (int i = 0; i < count; ++i) {
      if (!solving(i)) continue;
      double sum = q_[i], weight = 1.0;
      addMovableNeighbours(p, pairs, i, sum, weight);
      average_[i] = sum / weight;
    }
    q_.swap(average_);
  }
  viscosity.loosen(0.0);
  report.iterations = iterations;
  // Rebuilt in every step: freed now, they are not held beside the pressure step's arrays.
  viscosity.releaseMatrices();
  releaseIfLarge(support_.index);
  releaseIfLarge(force_);
  releaseIfLarge(average_);
  for (std::size_t i = 0; i < n; ++i)
    if (isMovable(p.kind[i])) p.position[i] += dt * p.velocity[i];
  for (std::size_t i = 0; i < n; ++i) {
    const int id = p.id[i];
    if (id >= static_cast<int>(byId_.size())) byId_.resize(id + 1, 0.0);
    byId_[id] = q_[i];
  }
  return report;
}

}  // namespace fibermps
