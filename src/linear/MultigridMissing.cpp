// The build without hypre: no multigrid solver ("amg" is refused by the scene loader).
#include "linear/SolverFactories.h"

namespace fibermps {

std::unique_ptr<LinearSolver> makeMultigridSolver(const LinearSolverOptions&) { return nullptr; }
bool multigridAvailable() { return false; }

}  // namespace fibermps
