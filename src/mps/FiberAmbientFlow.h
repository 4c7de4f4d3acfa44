#pragma once
// The flow around each fiber, for Jeffery's equation in the rigid stage (core/Jeffery.h):
// the least-squares fit u = u0 + L x to the velocities of the movable particles (fluid and
// other fibers') between kFitInner and kFitRadius of the fiber's axis, all weighted alike,
// taken from the viscous predictor (the fluid solver calls it there). The fit is exact for
// a linear flow on any arrangement whose points span the plane.
// - The predictor's velocities, not the corrected ones: the implicit viscous solve leaves a
//   smooth field, the pressure correction adds particle-scale noise (its divergence moves
//   by about 10 1/s from step to step in the 500 1/s shear box), and a fiber near
//   alignment turns at only gamma_dot / (r_e^2 + 1).
// - The shell within kFitInner is left out: the fluid next to the fiber moves with the
//   fiber's own rotation in the predictor, and folding it in drags the fitted rotation
//   towards the fiber's (in the shear box the period at r_e 10 came out 2.7 % short
//   against 1.4 %, the first half-turn at r_e 40 3.1 % against 0.6 %).
// - 5 l0 holds about 80 particles around a 4-particle fiber; a fit over re alone carries
//   the particle-scale noise into L.
#include <vector>

#include "core/FiberSet.h"
#include "core/Jeffery.h"
#include "core/ParticleSet.h"
#include "mps/Operators.h"

namespace fibermps {

constexpr double kFitInner = 2.0;   // in l0
constexpr double kFitRadius = 5.0;  // in l0

// out[f] for every fiber. The particles are found through the neighbours of the fiber's
// particles and theirs (two steps of nb.list), so the list's radius must be at least half
// the fit radius. Returns how many fibers could not be fitted.
int fiberAmbientFlow(const Neighbourhood& nb, const ParticleSet& particles, const FiberSet& fibers,
                     std::vector<AmbientFlow>& out);

}  // namespace fibermps
