#pragma once
// The particles a linear system's unknowns stand for, by stable id, so that a solver that
// keeps a setup across matrices (amg's hierarchy) hears when they change: particles come
// or go, take or leave a row (the free surface), or are re-sorted (the neighbour search
// sorts them by cell). Any of these leaves a kept setup serving the wrong rows.
#include <cstddef>
#include <vector>

#include "core/ParticleSet.h"
#include "linear/LinearSolver.h"

namespace fibermps {

class UnknownSet {
 public:
  // Records the particles of the rows (particleOfUnknown) and tells the solver when they
  // are not those of the last call.
  void update(const ParticleSet& particles, const std::vector<int>& particleOfUnknown, LinearSolver& solver) {
    bool same = ids_.size() == particleOfUnknown.size();
    for (std::size_t row = 0; same && row < ids_.size(); ++row) same = ids_[row] == particles.id[particleOfUnknown[row]];
    if (same) return;
    ids_.resize(particleOfUnknown.size());
    for (std::size_t row = 0; row < ids_.size(); ++row) ids_[row] = particles.id[particleOfUnknown[row]];
    solver.unknownsChanged();
  }

 private:
  std::vector<int> ids_;
};

}  // namespace fibermps
