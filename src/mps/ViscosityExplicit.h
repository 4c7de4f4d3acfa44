#pragma once
// Predictor with explicit viscosity (the paper's scheme, Koshizuka 1998):
// u* = u + dt nu <lap u>, r* = r + dt u*, for movable particles (gravity is a stage of its
// own before it, mps/Gravity.h).
// Stable for dt <= ~0.25 l0^2 / nu. Fiber particles use the fiber density (nu = mu / rho_f).
#include "core/ParticleSet.h"
#include "mps/Operators.h"
#include "mps/Settings.h"

namespace fibermps {

void predictExplicitViscosity(ParticleSet& particles, const Neighbourhood& nb,
                              const SolverSettings& settings, double dt, std::vector<Vec2>& scratch);

}  // namespace fibermps
