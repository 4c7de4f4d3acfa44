#pragma once
// Correction (paper 3.1): u' = u* - dt/rho <grad P>, r' = r* + dt (u' - u*), with the
// minimum-pressure gradient (Koshizuka 1998) so that pressure forces stay repulsive.
// Particles that carry no pressure (dummies, walls away from the fluid) are left out.
#include <vector>

#include "core/ParticleSet.h"
#include "mps/Operators.h"
#include "mps/Settings.h"

namespace fibermps {

// -(1/rho_i) <grad P> (minimum-pressure form) for every movable particle, zero for others;
// rho_i is the fiber density for fiber particles, so a fiber gets the right acceleration.
void pressureAcceleration(const ParticleSet& particles, const Neighbourhood& nb,
                          const SolverSettings& settings, std::vector<Vec2>& out);

// Returns the number of particles whose correction was cut to pressure.maxCorrection.
int correctWithPressureGradient(ParticleSet& particles, const Neighbourhood& nb,
                                const SolverSettings& settings, double dt, std::vector<Vec2>& scratch);

}  // namespace fibermps
