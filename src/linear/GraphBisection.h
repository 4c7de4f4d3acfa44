#pragma once
// Splits the unknowns of a sparse symmetric matrix into two parts that no entry joins and
// the separator between them, so that a direct solver can factor the parts on two cores.
// The separator is one level of a breadth-first search from a far unknown: in a particle
// matrix such a level is a band about one smoothing length wide across the flow, so a
// channel 20 particles wide is cut by about 40 unknowns whatever its shape.
#include <vector>

#include "linear/LinearSolver.h"

namespace fibermps {

enum class Side : unsigned char { first, second, separator };

struct Bisection {
  std::vector<Side> side;  // per unknown; empty when no cut was found
  int count[3] = {0, 0, 0};  // unknowns on each Side
  bool found() const { return !side.empty(); }
};

struct BisectionLimits {
  double minShare = 0.3;   // each part holds at least this fraction of the unknowns
  // The separator becomes a dense block: at most maxSeparator unknowns, or
  // separatorPerRootUnknown x sqrt(n) in a larger matrix. The block costs about s^3 and a 2D
  // matrix's factor about n^1.5, so a bound that grows as sqrt(n) keeps the block's share
  // while a balanced level stays admissible as the domain widens (across the 1e5-particle
  // mold's wider channels a level holds about 600 unknowns).
  int maxSeparator = 200;
  double separatorPerRootUnknown = 2.0;
  int separatorLimit(int n) const;
  // How much more the first part costs per unknown than the second: the parts are
  // balanced by firstWeight x (first part's unknowns) against the second's.
  double firstWeight = 1.0;
};

// A stores both triangles. Components that the search does not reach go whole to the
// smaller part.
Bisection bisectByLevels(const SparseMatrix& A, const BisectionLimits& limits = {});

}  // namespace fibermps
