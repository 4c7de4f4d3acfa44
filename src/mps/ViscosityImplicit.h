#pragma once
// Predictor with implicit viscosity: (I - dt nu <lap>) u* = u^k + dt g over the movable
// particles, walls entering with their prescribed velocity on the right-hand side, so
// the matrix is symmetric, strictly diagonally dominant and positive definite; the two
// components are solved by warm-started CG. Then r* = r + dt u*. Unlike the explicit
// scheme it has no viscous time-step limit (dt nu / l0^2 can be in the hundreds).
//
// With fibers (setFibers), each fiber is rigid inside the solve: its particles' velocities
// are v + omega x d of three unknowns per fiber, and the system is the Galerkin restriction
// P^T A P of the mass-weighted one (still symmetric positive definite; ../DESIGN notes:
// without it the solve forgets the fiber and it never tumbles). The fiber's rigid motion is
// compared with a neighbour's velocity at the neighbour's place (not at the fiber particle's
// centre), so rigid motion of fiber and fluid together costs nothing and the shear of the
// fluid beside a fiber has a lever arm and turns it (a line of centres has none).
#include <vector>

#include <Eigen/Sparse>

#include "core/FiberSet.h"
#include "core/ParticleSet.h"
#include "mps/LinearSolver.h"
#include "mps/Operators.h"

namespace fibermps {

struct ImplicitViscosityReport {
  long iterations = 0;  // both components
  bool ok = true;
  std::string message;
};

class ImplicitViscosity {
 public:
  // solver: "cg" (warm-started from the current velocity) or "cholmod" (one factor per
  // matrix, reused for both components and every Uzawa iteration of a step).
  ImplicitViscosity(const std::string& solver, double tolerance, int maxIterations);
  // extraAcceleration: per-particle acceleration added to gravity; startVelocity: u^k when
  // particles.velocity no longer holds it (then positions are left alone).
  ImplicitViscosityReport predict(ParticleSet& particles, const Neighbourhood& nb, double nu,
                                  const Vec2& gravity, double dt,
                                  const std::vector<Vec2>* extraAcceleration = nullptr,
                                  const std::vector<Vec2>* startVelocity = nullptr);
  // Fibers to keep rigid in the solve (nullptr or empty: none); their state is at r^k.
  void setFibers(const FiberSet* fibers, double fluidDensity) {
    fibers_ = fibers && !fibers->empty() ? fibers : nullptr;
    fluidDensity_ = fluidDensity;
  }

 private:
  ImplicitViscosityReport predictWithFibers(ParticleSet& particles, const Neighbourhood& nb,
                                            double nu, const Vec2& gravity, double dt,
                                            const std::vector<Vec2>* extraAcceleration,
                                            const std::vector<Vec2>* startVelocity);
  const FiberSet* fibers_ = nullptr;
  double fluidDensity_ = 1.0;

  std::unique_ptr<LinearSolver> solver_;
  std::vector<int> unknownOf_, particleOf_;
  std::vector<Eigen::Triplet<double>> triplets_;
  SparseMatrix matrix_;
};

}  // namespace fibermps
