#include "core/CellGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fibermps {

void CellGrid::build(const std::vector<Vec2>& position, const Domain& domain, double cellSize) {
  const int n = static_cast<int>(position.size());
  for (int a = 0; a < 2; ++a) {
    periodic_[a] = domain.periodic[a];
    if (periodic_[a]) {
      origin_[a] = domain.lo[a];
      cells_[a] = std::max(1, static_cast<int>(std::floor(domain.length(a) / cellSize)));
      size_[a] = domain.length(a) / cells_[a];
    } else {
      double lo = std::numeric_limits<double>::max(), hi = -lo;
      for (const Vec2& p : position) {
        lo = std::min(lo, p[a]);
        hi = std::max(hi, p[a]);
      }
      if (n == 0) lo = hi = 0.0;
      origin_[a] = lo;
      size_[a] = cellSize;
      cells_[a] = static_cast<int>(std::floor((hi - lo) / cellSize)) + 1;
    }
  }
  const int cellCount = cells_[0] * cells_[1];
  particleCell_.resize(n);
  cellStart_.assign(cellCount + 1, 0);
  for (int i = 0; i < n; ++i) {
    particleCell_[i] = cellOf(position[i], domain);
    ++cellStart_[particleCell_[i] + 1];
  }
  for (int c = 0; c < cellCount; ++c) cellStart_[c + 1] += cellStart_[c];
  sortedParticle_.resize(n);
  std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (int i = 0; i < n; ++i) sortedParticle_[fill[particleCell_[i]]++] = i;
}

int CellGrid::cellOf(const Vec2& p, const Domain& domain) const {
  Vec2 q = p;
  domain.wrap(q);
  int c[2];
  for (int a = 0; a < 2; ++a)
    c[a] = std::clamp(static_cast<int>(std::floor((q[a] - origin_[a]) / size_[a])), 0,
                      cells_[a] - 1);
  return c[1] * cells_[0] + c[0];
}

// The distinct cells next to cell c along one axis (itself included).
void CellGrid::neighbourCells(int axis, int c, int out[3], int& count) const {
  const int n = cells_[axis];
  count = 0;
  if (periodic_[axis] && n < 3) {
    for (int k = 0; k < n; ++k) out[count++] = k;
    return;
  }
  for (int d = -1; d <= 1; ++d) {
    int k = c + d;
    if (periodic_[axis]) k = (k + n) % n;
    else if (k < 0 || k >= n) continue;
    out[count++] = k;
  }
}

void CellGrid::findNeighbours(const std::vector<Vec2>& position, const Domain& domain,
                              double radius, NeighbourList& out) {
  const int n = static_cast<int>(position.size());
  const double r2 = radius * radius;
  const bool anyPeriodic = periodic_[0] || periodic_[1];
  // The positions in cell order: the candidates of a cell row are then read in one sweep.
  sortedPosition_.resize(n);
#pragma omp parallel for schedule(static)
  for (int s = 0; s < n; ++s) sortedPosition_[s] = position[sortedParticle_[s]];
  out.index.clear();
  appendRows(n, buffers_, out.index, &out.offset, [&](int i, std::vector<int>& row) {
    const int ci = particleCell_[i];
    const Vec2 pi = position[i];
    int xs[3], ys[3], nxs, nys;
    neighbourCells(0, ci % cells_[0], xs, nxs);
    neighbourCells(1, ci / cells_[0], ys, nys);
    for (int b = 0; b < nys; ++b) {
      // Cells side by side in x hold consecutive runs of the sorted particles.
      for (int a = 0; a < nxs;) {
        int last = a;
        while (last + 1 < nxs && xs[last + 1] == xs[last] + 1) ++last;
        const int rowStart = ys[b] * cells_[0];
        const int from = cellStart_[rowStart + xs[a]], to = cellStart_[rowStart + xs[last] + 1];
        // Without a branch: a third of the candidates are kept, a coin toss for the branch
        // predictor, whose misses took most of the search.
        const std::size_t first = row.size();
        row.resize(first + (to - from));
        int* kept = row.data() + first;
        int k = 0;
        for (int s = from; s < to; ++s) {
          Vec2 d = sortedPosition_[s] - pi;
          if (anyPeriodic) d = domain.minimumImage(d);
          const int j = sortedParticle_[s];
          kept[k] = j;
          k += d.squaredNorm() < r2 && j != i ? 1 : 0;
        }
        row.resize(first + k);
        a = last + 1;
      }
    }
  });
}

}  // namespace fibermps
