#pragma once
// The flow around each fiber, for Jeffery's equation in the rigid stage (core/Jeffery.h):
// the weighted least-squares fit u = u0 + L x to the velocities of the movable particles
// (fluid and other fibers') within kFitRadius of the fiber's axis, the fiber's own
// particles left out, each weighted like the MPS kernel of that radius by its distance to
// the axis. The fit is exact for a linear flow on any arrangement whose points span the
// plane. Its radius is wider than re because a fit over re alone (about 20 particles
// around a 4-particle fiber) carries the particle-scale noise of the velocities into L
// (its rotation part off by 5-20 % of the shear rate from step to step, measured in the
// shear box); 5 l0 holds about 140 particles.
#include <vector>

#include "core/FiberSet.h"
#include "core/Jeffery.h"
#include "core/ParticleSet.h"
#include "mps/Operators.h"

namespace fibermps {

constexpr double kFitRadius = 5.0;  // in l0

// out[f] for every fiber. The particles are found through the neighbours of the fiber's
// particles and theirs (two steps of nb.list), so the list's radius must be at least half
// the fit radius. Returns how many fibers could not be fitted.
int fiberAmbientFlow(const Neighbourhood& nb, const ParticleSet& particles, const FiberSet& fibers,
                     std::vector<AmbientFlow>& out);

}  // namespace fibermps
