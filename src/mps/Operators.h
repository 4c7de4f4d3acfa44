#pragma once
// MPS particle-interaction models: number density (Eq. 2), gradient (Eq. 3),
// Laplacian (Eq. 4) and divergence, evaluated over a neighbour list.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/CellGrid.h"
#include "core/Domain.h"
#include "core/Kernel.h"
#include "core/Vec2.h"

namespace fibermps {

// What the operators need to see of the particles: where they are and who is near.
struct Neighbourhood {
  const std::vector<Vec2>& position;
  const NeighbourList& list;
  const Kernel& kernel;
  const Domain& domain;

  Vec2 displacement(int i, int j) const { return domain.minimumImage(position[j] - position[i]); }
};

struct AllNeighbours {
  bool operator()(int) const { return true; }
};

// A pair the operators count: closer than re, and not on top of each other (no branch).
inline bool withinSupport(double r2, double re2) { return (r2 < re2) & (r2 != 0.0); }

// Calls f(j, r_ij, |r_ij|^2, w_ij) for each neighbour j of i within re that include(j)
// accepts (include must have no side effects), in the list's order; the list may reach
// further (its skin), those pairs are skipped. The pairs are sorted out a chunk at a time
// without a branch, then f is called: whether a pair of the skin is in is a coin toss for
// the branch predictor, and its misses took a third of the passes over such a list.
template <class Include, class F>
void forEachNeighbour(const Neighbourhood& nb, int i, Include include, F&& f) {
  constexpr int kChunk = 32;
  const double re2 = nb.kernel.re * nb.kernel.re;
  int kept[kChunk];
  Vec2 displacement[kChunk];
  double distance2[kChunk];
  const int end = nb.list.end(i);
  for (int from = nb.list.begin(i); from < end; from += kChunk) {
    const int to = std::min(from + kChunk, end);
    int k = 0;
    for (int s = from; s < to; ++s) {
      const int j = nb.list.index[s];
      const Vec2 r = nb.displacement(i, j);
      const double r2 = r.squaredNorm();
      kept[k] = j;
      displacement[k] = r;
      distance2[k] = r2;
      k += withinSupport(r2, re2) & static_cast<bool>(include(j)) ? 1 : 0;
    }
    for (int m = 0; m < k; ++m) f(kept[m], displacement[m], distance2[m], nb.kernel.weight(std::sqrt(distance2[m])));
  }
}

// n_i and the number of neighbours within re, for every particle.
void numberDensity(const Neighbourhood& nb, std::vector<double>& pnd, std::vector<int>& count);
// numberDensity over wide, and in the same pass the pairs it counted, in wide's order:
// every operator at these positions over support makes exactly the calls, in the same
// order, that it makes over wide, without testing the skin's pairs again (over half of a
// list whose skin is one spacing, at Courant 0.4).
void numberDensity(const Neighbourhood& wide, std::vector<double>& pnd, std::vector<int>& count,
                   NeighbourList& support, RowBuffers<int>& buffers);

// Eq. 3 with phi_i replaced by phiRef (phiRef = phi_i is the plain model; the minimum
// over the neighbourhood gives the repulsive minimum-pressure form).
template <class Include = AllNeighbours>
Vec2 gradientAt(const Neighbourhood& nb, int i, const std::vector<double>& phi, double phiRef,
                Include include = {}) {
  Vec2 sum = Vec2::Zero();
  forEachNeighbour(nb, i, include, [&](int j, const Vec2& r, double r2, double w) {
    sum += ((phi[j] - phiRef) * w / r2) * r;
  });
  return (Kernel::dim / nb.kernel.n0) * sum;
}

// Eq. 4 for a scalar or a vector field.
template <class Field, class Include = AllNeighbours>
Field laplacianAt(const Neighbourhood& nb, int i, const std::vector<Field>& phi,
                  Include include = {}) {
  Field sum = phi[i] - phi[i];  // zero of the field's type
  forEachNeighbour(nb, i, include,
                   [&](int j, const Vec2&, double, double w) { sum += (phi[j] - phi[i]) * w; });
  return (2.0 * Kernel::dim / (nb.kernel.lambda * nb.kernel.n0)) * sum;
}

// d/n0 sum (u_j - u_i).r_ij w_ij / |r_ij|^2 (the divergence model matching Eq. 3).
template <class Include = AllNeighbours>
double divergenceAt(const Neighbourhood& nb, int i, const std::vector<Vec2>& u,
                    Include include = {}) {
  double sum = 0.0;
  forEachNeighbour(nb, i, include, [&](int j, const Vec2& r, double r2, double w) {
    sum += (u[j] - u[i]).dot(r) * w / r2;
  });
  return (Kernel::dim / nb.kernel.n0) * sum;
}

}  // namespace fibermps
