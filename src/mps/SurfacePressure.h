#pragma once
// The free surface's P = 0 half a spacing outside the surface particles, where the resin
// ends, instead of at their centres (pressure.surface "extrapolated"). With P = 0 at the
// centres the tank's pressure lacks the head of that half spacing: the bottom row of the
// hydrostatic tank read 0.988 of rho g depth at l0 = 5 mm and 0.994 at 2.5 mm.
// - In the Poisson rows, an unknown i next to a surface particle j takes j's pressure as
//   linear from P_i to 0 at delta = l0/2 beyond j along the pair's line, so the pair adds
//   a d / (d + delta) of its weight to i's diagonal (d = |x_j - x_i|); the matrix stays
//   symmetric positive definite.
// - After the solve, each surface particle takes the weighted mean over its unknown
//   neighbours k of P_k delta / (d_k + delta), d_k the distance from k to it along its
//   outward normal (at least l0/2), so the pressure gradient reads it.
#include <vector>

#include "core/ParticleSet.h"
#include "mps/Operators.h"

namespace fibermps {

constexpr double kSurfaceOffset = 0.5;  // in l0: delta, from the surface particles to P = 0

// The factor of the diagonal weight of unknown i's pair with surface particle j at
// distance d.
inline double surfacePairFactor(double d, double l0) { return d / (d + kSurfaceOffset * l0); }

// The surface particles' pressure extrapolated from their unknown neighbours
// (unknownOfParticle[k] >= 0), written to particles.pressure.
void extrapolateSurfacePressure(ParticleSet& particles, const Neighbourhood& nb,
                                const std::vector<int>& unknownOfParticle);

}  // namespace fibermps
