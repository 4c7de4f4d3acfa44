#pragma once
// The linear solver options of the fluid step's two systems, built in one place for the
// step (FluidSolver) and for `fibermps check`'s description.
//
// "auto" judges each system by its own crossover (linear/AutoSolver.cpp): the operations
// per unknown of a factor above which multigrid is cheaper, measured in
// docs/benchmarks.md. A factor pays off over the solves it serves: a viscous factor
// serves the step's Uzawa iterations and its last solve (1 to 5 solves), a pressure
// factor a single solve, whose multigrid hierarchy is built anew every step when the
// free surface changes the unknowns.
#include "linear/LinearSolver.h"
#include "mps/Settings.h"

namespace fibermps {

// Viscous: 6000 with one solve a factor (jeffery_ar10 ties at 5340), 16 000 with five
// (the mold of bench_scale), linear in between.
inline double viscousCrossover(int stokesIterations) { return 6000.0 + 2500.0 * stokesIterations; }
// Pressure: 8000 where a free surface changes the unknowns, and so amg's hierarchy, every
// step; in a container the fluid fills the hierarchy is kept and amg was faster at every
// size measured (2 496 to 14 880 unknowns), so every size auto judges goes to it.
constexpr double kPressureCrossover = 8000.0;
constexpr double kFilledPressureCrossover = 0.0;

inline LinearSolverOptions viscousSolverOptions(const SolverSettings& s) {
  LinearSolverOptions options{s.fluid.viscositySolver, s.pressure.tolerance, s.pressure.maxIterations};
  options.crossover = viscousCrossover(s.fluid.stokesIterations);
  return options;
}

// freeSurface: the step searches for a free surface (FluidSolver::findsFreeSurface).
inline LinearSolverOptions pressureSolverOptions(const SolverSettings& s, bool freeSurface) {
  LinearSolverOptions options{s.pressure.solver, s.pressure.tolerance, s.pressure.maxIterations};
  options.crossover = freeSurface ? kPressureCrossover : kFilledPressureCrossover;
  return options;
}

}  // namespace fibermps
