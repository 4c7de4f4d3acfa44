#pragma once
// Guard against particles that come closer than a fraction of l0 (Koshizuka's collision
// model): the approach velocity of such a pair is reduced to `restitution` of itself,
// momentum conserving between movable particles (a fiber particle is as heavy as the
// fiber density makes it), and walls act as infinitely heavy.
#include <vector>

#include "core/ParticleSet.h"
#include "mps/Operators.h"
#include "mps/Settings.h"

namespace fibermps {

// Returns the number of colliding pairs seen (each pair counted from both sides).
int applyCollisionGuard(ParticleSet& particles, const Neighbourhood& nb,
                        const SolverSettings& settings, double dt, std::vector<Vec2>& scratch);

}  // namespace fibermps
