#pragma once
// The flow around each fiber, for Jeffery's equation in the rigid stage (core/Jeffery.h):
// the linear field u = u0 + L x fitted (least squares) to the velocities of the movable
// particles (fluid and other fibers') between kFitInner and the fit radius of the fiber's
// axis, taken from the viscous predictor (the fluid solver calls it there).
// - The fiber's own disturbance is left out: the far field of a force-free rigid body in
//   2D falls off as 1 / rho (its stresslet, and a rotlet while Jeffery turns it at another
//   rate than its drawn shape would turn), and a fit over a shell of mean squared radius
//   <rho^2> reads it as an error in L of order 1 / <rho^2>. So the points are split at
//   their mean rho^2 into an inner and an outer shell, each is fitted alone, and the two
//   fits are extrapolated to 1 / <rho^2> = 0:
//   L = (<rho^2>_out L_out - <rho^2>_in L_in) / (<rho^2>_out - <rho^2>_in).
//   Each fit is exact for a linear flow, so the extrapolation is too. Where a shell does
//   not span the plane, one fit over all the points serves.
// - The predictor's velocities, not the corrected ones: the implicit viscous solve leaves a
//   smooth field, the pressure correction adds particle-scale noise (its divergence moves
//   by about 10 1/s from step to step in the 500 1/s shear box), and a fiber near
//   alignment turns at only gamma_dot / (r_e^2 + 1).
// - The shell within kFitInner is left out: the fluid next to the fiber moves with the
//   fiber's own rotation in the predictor.
// - The fit radius is twice the fiber's axis ((N - 1) l0, from end centre to end centre),
//   and at least kFitRadius (a fit over re alone carries the particle-scale noise into L).
//   A rigid fiber disturbs the flow over about its own length; the shells' extrapolation
//   leaves part of it, more as the fiber's Reynolds number rho gamma_dot L^2 / mu grows, and
//   less the farther the fit reaches: near alignment in the 500 1/s shear box a 20-particle
//   fiber turns 3.9 % slower than Jeffery at two axes, 13.7 % at one fiber length
//   (docs/benchmarks.md).
#include <vector>

#include "core/FiberSet.h"
#include "core/Jeffery.h"
#include "core/ParticleSet.h"
#include "mps/Operators.h"

namespace fibermps {

constexpr double kFitInner = 2.0;   // in l0
constexpr double kFitRadius = 6.0;  // in l0, the least fit radius
constexpr double kFitRadiusPerAxis = 2.0;  // the fit radius in fiber axes, above kFitRadius

// out[f] for every fiber. The particles are found by a flood fill over nb.list from the
// fiber's particles through those within the fit radius. Returns how many fibers could not
// be fitted.
int fiberAmbientFlow(const Neighbourhood& nb, const ParticleSet& particles, const FiberSet& fibers,
                     std::vector<AmbientFlow>& out);

}  // namespace fibermps
