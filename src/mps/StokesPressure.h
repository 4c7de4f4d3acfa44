#pragma once
// Couples implicit viscosity with the pressure that drives the flow. At diffusion numbers
// nu dt / l0^2 in the hundreds, a viscous predictor without pressure nearly stops the
// fluid, and the projection puts the flow back as a plug that slips at the walls. Here a
// "Stokes pressure" Q is found by Uzawa iterations inside the step,
//   u = (I - dt nu L)^-1 (u^k + dt g - dt/rho <grad Q>),   Q <- Q - omega mu <div u>,
// on the movable particles, Q = 0 on the free surface.
// - Q is smoothed once per iteration (a weighted neighbour average, exact for linear
//   fields): its particle-scale modes do not converge under Uzawa and would accumulate.
//   The cost: Q loses about 1 % a step where it is MPa, which the Poisson step's P puts
//   back and pressure.max_correction cuts (scenes/README, "Known problems").
// - The Poisson step corrects what remains. The pressure written out is P + Q, and the next
//   step's Q starts from it (kept by particle id): Q converges across steps and P holds
//   only the step's change. Re-solving the whole pressure every step would kick the fluid
//   uniformly after the viscous solve, which the walls do not resist.
// - Walls are a zero-normal-gradient boundary for Q: a wall particle next to the fluid
//   takes the weighted mean of its fluid neighbours' Q, so the gradient at the first fluid
//   row has its full support.
// Off by default (fluid.stokes_iterations 0; the straight paths and the T-bifurcation use
// 4). omega has to suit the scene: next to a moving free-slip wall 0.5 and 0.8 diverge and
// 0.3 runs; on the straight path at l0 = 0.125 mm 0.8 diverges and 0.5 runs.
#include <cmath>
#include <vector>

#include "core/Parallel.h"
#include "core/ParticleSet.h"
#include "core/StateStream.h"
#include "mps/Operators.h"
#include "mps/ViscosityImplicit.h"

namespace fibermps {

struct StokesPressureSettings {
  int iterations = 0;      // Uzawa updates per step (0: plain implicit predictor)
  double relaxation = 0.8; // omega; the update is omega * mu * div u
  // Relative residual of the viscous solves before the last (iterative solvers; never
  // below their own). Only the last solve's velocity leaves the step; the earlier ones
  // feed Q's update, which the next iterations and steps correct (inexact Uzawa).
  double tolerance = 1e-6;
};

class StokesPressure {
 public:
  explicit StokesPressure(StokesPressureSettings settings) : settings_(settings) {}
  // The implicit predictor with the Stokes pressure: leaves u* in particles.velocity and
  // r* = r^k + dt u* in particles.position. Free-surface and carrier flags are the last
  // step's. Returns the viscous CG iterations.
  ImplicitViscosityReport predict(ParticleSet& particles, const Neighbourhood& nb,
                                  ImplicitViscosity& viscosity, double nu, double mu,
                                  double density, double dt);
  // Q of particle i of the current ordering (0 for particles it has not seen).
  double at(const ParticleSet& particles, std::size_t i) const;
  // The next step's Q starts from this step's whole pressure (particles.pressure, P + Q).
  void carryOver(const ParticleSet& particles);
  // Q by particle id, for checkpoints (the rest is rebuilt in every step).
  void saveState(StateWriter& out) const {
    out.tag("stokes pressure");
    out.putList(byId_);
  }
  void loadState(StateReader& in) {
    in.expectTag("stokes pressure");
    in.getList(byId_);
  }

 private:
  StokesPressureSettings settings_;
  std::vector<double> byId_;
  std::vector<double> q_, average_;
  std::vector<Vec2> force_;
  NeighbourList support_;  // the pairs within re, for the iterations and the viscous assembly

  void collectPairs(const ParticleSet& particles, const Neighbourhood& nb);
  // w_ij of a pair of support_, as forEachNeighbour computes it.
  static double pairWeight(const Neighbourhood& pairs, int i, int j) {
    return pairs.kernel.weight(std::sqrt(pairs.displacement(i, j).squaredNorm()));
  }
  void extendToWalls(const ParticleSet& particles, const Neighbourhood& pairs);
  // Adds w_ij Q_j and w_ij over the movable neighbours j of i.
  void addMovableNeighbours(const ParticleSet& particles, const Neighbourhood& pairs, int i, double& sum,
                            double& weight) const;
};

}  // namespace fibermps
