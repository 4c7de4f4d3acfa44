#pragma once
// Cell-linked list for the neighbour search: cells at least as large as the search
// radius, so a particle's neighbours lie in its own and the 8 surrounding cells.
// Periodic axes use the minimum image.
#include <vector>

#include "core/Domain.h"
#include "core/Parallel.h"
#include "core/Vec2.h"

namespace fibermps {

// Neighbours of every particle in compressed rows: the neighbours of particle i are
// index[offset[i]] .. index[offset[i+1]-1]; a particle is never its own neighbour.
struct NeighbourList {
  std::vector<int> offset;
  std::vector<int> index;
  int begin(int i) const { return offset[i]; }
  int end(int i) const { return offset[i + 1]; }
};

class CellGrid {
 public:
  void build(const std::vector<Vec2>& position, const Domain& domain, double cellSize);
  void findNeighbours(const std::vector<Vec2>& position, const Domain& domain, double radius,
                      NeighbourList& out);
  // A permutation that lists particles cell by cell (for cache-friendly order).
  const std::vector<int>& particlesByCell() const { return sortedParticle_; }

 private:
  int cellOf(const Vec2& p, const Domain& domain) const;
  void neighbourCells(int axis, int c, int out[3], int& count) const;

  Vec2 origin_ = Vec2::Zero();
  double size_[2] = {1.0, 1.0};
  int cells_[2] = {1, 1};
  bool periodic_[2] = {false, false};
  std::vector<int> cellStart_;       // cells_[0]*cells_[1] + 1 entries
  std::vector<int> sortedParticle_;  // particles grouped by cell
  std::vector<int> particleCell_;
  std::vector<Vec2> sortedPosition_;  // findNeighbours' positions in sortedParticle_ order
  RowBuffers<int> buffers_;  // findNeighbours' per-thread rows
};

}  // namespace fibermps
