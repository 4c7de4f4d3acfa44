#pragma once
// Predictor with implicit viscosity: (I - dt nu <lap>) u* = u^k + dt g over the movable
// particles, walls entering with their prescribed velocity on the right-hand side, so
// the matrix is symmetric, strictly diagonally dominant and positive definite; the two
// components are solved by the scene's linear solver (linear/LinearSolver.h), with the
// pair term of fluid.viscous_term "stress" as one system of both. Then r* = r + dt u*.
// Unlike the explicit scheme it has no viscous time-step limit (dt nu / l0^2 can be in the
// hundreds).
//
// assemble() builds the matrix and the fixed part of the right-hand side once per step;
// solve() may then be called many times with different extra accelerations (the Stokes
// pressure's Uzawa iterations), each reusing the matrix (and CHOLMOD's factor).
//
// With fibers (setFibers), each fiber is rigid inside the solve: its particles' velocities
// are v + omega x d of three unknowns per fiber, and the system is the Galerkin restriction
// P^T A P of the mass-weighted one (still symmetric positive definite), so the resin
// feels the fiber as a rigid body. The fiber's own turning is set after the step by
// Jeffery's equation (rigid/FiberCoupler.h). With the Laplacian only the rotations couple x
// and y: a direct solver factors the one matrix K of both layers and iterates on the
// rotations (ViscosityImplicitFibers.cpp); an iterative one gets the whole matrix. The pair
// term couples them everywhere: every solver gets the whole matrix.
#include <array>
#include <vector>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "core/FiberSet.h"
#include "core/Parallel.h"
#include "core/ParticleSet.h"
#include "linear/LinearSolver.h"
#include "mps/Operators.h"
#include "mps/SolverChoices.h"
#include "mps/UnknownSet.h"
#include "linear/SparseAssembly.h"

namespace fibermps {

struct ImplicitViscosityReport {
  long iterations = 0;  // both components
  std::size_t rigidFibers = 0;  // fibers held rigid in the solve
  const char* method = "";      // the linear solver's method ("auto" answers for its pick)
  bool ok = true;
  std::string message;
};

class ImplicitViscosity {
 public:
  // An iterative solver is warm-started from the last solution; a direct one factors each
  // assembled matrix once for both components and every solve of a step.
  // term: the Laplacian, or the pair term along each pair (mps/SolverChoices.h), which
  // couples the components: one system of both.
  explicit ImplicitViscosity(const LinearSolverOptions& solver, ViscousTerm term = ViscousTerm::Laplacian);
  // The system at the particles' current positions; u^k is particles.velocity.
  void assemble(const ParticleSet& particles, const Neighbourhood& nb, double nu, const Vec2& gravity,
                double dt);
  // u* of the assembled system with a per-particle acceleration added to gravity
  // (nullptr: none), written to particles.velocity of the movable particles.
  ImplicitViscosityReport solve(ParticleSet& particles, const std::vector<Vec2>* extraAcceleration = nullptr);
  // assemble, solve, then r* = r^k + dt u*.
  ImplicitViscosityReport predict(ParticleSet& particles, const Neighbourhood& nb, double nu,
                                  const Vec2& gravity, double dt);
  // Fibers to keep rigid in the solve (nullptr: none); their state is at r^k. The set may
  // be empty now and fill later (fibers from the inflow): each assemble() looks again.
  // gravity: what the gravity stage added to the particles' velocities (mps/Gravity.h),
  // added here to the fibers' own momentum, which the stage does not see.
  // Frees the assembled system's large matrices and the solver's copy, once the step's
  // solves are done; the next assemble() builds them again.
  void releaseMatrices();
  // The next solves stop at a relative residual of max(tolerance, the solver's own)
  // (iterative methods); loosen(0) goes back to the solver's own.
  void loosen(double tolerance);
  void setFibers(const FiberSet* fibers, double fluidDensity, const Vec2& gravity = Vec2::Zero()) {
    fibers_ = fibers;
    fluidDensity_ = fluidDensity;
    fiberGravity_ = gravity;
  }

 private:
  void assembleFluid(const ParticleSet& particles, const Neighbourhood& nb, double nu, const Vec2& gravity);
  void assembleStress(const ParticleSet& particles, const Neighbourhood& nb, double c, const Vec2& gravity);
  void assembleWithFibers(const ParticleSet& particles, const Neighbourhood& nb, double nu,
                          const Vec2& gravity);
  ImplicitViscosityReport solveFluid(ParticleSet& particles, const std::vector<Vec2>* extraAcceleration);
  ImplicitViscosityReport solveWithFibers(ParticleSet& particles, const std::vector<Vec2>* extraAcceleration);
  // The fiber system from layerB_ / rotationB_ into layerSolution_ / rotation_: split (a
  // direct solver) or whole (an iterative one). false: failed, report says why.
  bool solveSplit(ImplicitViscosityReport& report);
  bool solveWhole(ImplicitViscosityReport& report);

  const FiberSet* fibers_ = nullptr;
  const FiberSet* assembledFibers_ = nullptr;  // fibers_ when assemble() ran
  double fluidDensity_ = 1.0;
  Vec2 fiberGravity_ = Vec2::Zero();
  double dt_ = 0.0;

  std::unique_ptr<LinearSolver> solver_;
  double tolerance_;  // the solver's own relative residual
  ViscousTerm term_;
  std::vector<int> unknownOf_, particleOf_;
  UnknownSet unknowns_;  // particleOf_'s particles, for the solver's kept setup
  std::vector<int> components_;  // of the solved system's unknowns (LinearSolver::setComponents)
  std::vector<int> nodes_;       // and their particles' (LinearSolver::setNodes)
  MatrixEntries triplets_;  // with fibers: the mass terms, ahead of the pair rows
  RowBuffers<MatrixEntry> rowBuffers_;  // the assembly's per-thread rows
  SparseAssemblyBuffers assembly_;
  std::vector<std::array<double, 3>> fiberWallRight_;  // per fiber particle, see assembleWithFibers
  SparseMatrix matrix_;  // one layer's: K with fibers, both components' without
  // Right-hand sides and solutions, one column per component (a layer: the fluid particles'
  // velocity component, then with fibers the fibers' translation).
  Eigen::MatrixXd layerRhs_, layerB_, layerWork_, layerSolution_, searchLayers_;
  // With fibers (see ViscosityImplicitFibers.cpp): the rotations' coupling to the x and y
  // layers (Bx, By), their own block D and its factor, and the rotations' iterate.
  SparseMatrix blocks_;  // K, Bx, By and D side by side, as assembled
  SparseMatrix couplingX_, couplingY_, rotationMatrix_;
  SparseMatrix coupledMatrix_;  // the whole system, for an iterative solver
  bool splitSolve_ = false;     // the solver factors K: split (else coupledMatrix_), per assembly
  Eigen::SimplicialLDLT<SparseMatrix> rotationFactor_;
  Eigen::VectorXd rotationRhs_, rotationB_, rotation_, halfLength_;
  static constexpr double kRotationTolerance = 1e-4;  // see solveWithFibers
  static constexpr int kMaxRotationIterations = 200;
  // The solver has the assembled matrix (solved with, or taken) since assemble(): a direct
  // solver need not compare it, and a taken one is held here by its size alone.
  bool matrixSolved_ = false;
};

}  // namespace fibermps
