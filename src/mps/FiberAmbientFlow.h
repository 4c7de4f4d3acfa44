#pragma once
// The flow around each fiber, for Jeffery's equation in the rigid stage (core/Jeffery.h):
// the least-squares fit u = u0 + L x to the velocities of the movable particles (fluid and
// other fibers') between kFitInner and the fit radius of the fiber's axis, all weighted
// alike, taken from the viscous predictor (the fluid solver calls it there). The fit is
// exact for a linear flow on any arrangement whose points span the plane.
// - The predictor's velocities, not the corrected ones: the implicit viscous solve leaves a
//   smooth field, the pressure correction adds particle-scale noise (its divergence moves
//   by about 10 1/s from step to step in the 500 1/s shear box), and a fiber near
//   alignment turns at only gamma_dot / (r_e^2 + 1).
// - The shell within kFitInner is left out: the fluid next to the fiber moves with the
//   fiber's own rotation in the predictor, and folding it in drags the fitted rotation
//   towards the fiber's (in the shear box the period at r_e 10 came out 2.7 % short
//   against 1.4 %, the first half-turn at r_e 40 3.1 % against 0.6 %).
// - The fit radius is the fiber's length (N l0), and at least kFitRadius. A rigid fiber
//   disturbs the flow around it over about its own length, faster than the far flow at its
//   ends, and a shell inside that reads the shear too high: with a 5 l0 shell the periods
//   in the shear box (r_e 10) came out 1.9 % short with 4 particles and 2.0 % with 10;
//   with the fiber's length, 0.6 % short and 0.5 % long (docs/benchmarks.md). A fit over
//   re alone carries the particle-scale noise into L.
#include <vector>

#include "core/FiberSet.h"
#include "core/Jeffery.h"
#include "core/ParticleSet.h"
#include "mps/Operators.h"

namespace fibermps {

constexpr double kFitInner = 2.0;   // in l0
constexpr double kFitRadius = 6.0;  // in l0, the least fit radius

// out[f] for every fiber. The particles are found by a flood fill over nb.list from the
// fiber's particles through those within the fit radius. Returns how many fibers could not
// be fitted.
int fiberAmbientFlow(const Neighbourhood& nb, const ParticleSet& particles, const FiberSet& fibers,
                     std::vector<AmbientFlow>& out);

}  // namespace fibermps
