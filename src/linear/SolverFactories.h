#pragma once
// The concrete solvers' constructors, for the factory (linear/AutoSolver.cpp) and tests
// that compare methods; the rest of the program asks makeLinearSolver.
#include <memory>

#include "linear/LinearSolver.h"

namespace fibermps {

// A direct solver that tells what a factor costs.
class DirectSolver : public LinearSolver {
 public:
  // Floating-point operations per unknown of A's factor (CHOLMOD's count), from the
  // symbolic analysis alone (its ordering and column counts: no numeric factor, a small
  // part of a factorization's time and memory).
  virtual double analysedOperationsPerUnknown(const SparseMatrix& A) = 0;
};

std::unique_ptr<DirectSolver> makeCholmodSolver();
std::unique_ptr<LinearSolver> makeConjugateGradientSolver(double tolerance, int maxIterations);
// nullptr when the build has no hypre (multigridAvailable() is false).
std::unique_ptr<LinearSolver> makeMultigridSolver(const LinearSolverOptions& options);

}  // namespace fibermps
