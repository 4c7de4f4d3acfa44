#pragma once
// The time-step policy: dt = min(dt_max, the stable limit), the stable limit being
// Courant * l0 / u_max, the gravity limit gravityTimeStepLimit() and the explicit viscous
// limit when viscosity is explicit. "auto" takes explicit viscosity only
// when its limit does not shrink the step, implicit otherwise.
#include <string>

#include "core/Kernel.h"
#include "core/ParticleSet.h"
#include "mps/Settings.h"

namespace fibermps {

struct TimeStepChoice {
  double dt = 0.0;
  const char* limitedBy = "dt_max";  // courant | gravity | viscous | dt_max
  bool explicitViscosity = true;
};

// The explicit viscous limit diffusion_number * l0^2 / nu (+inf without viscosity).
double viscousTimeStepLimit(const SolverSettings& settings, const Kernel& kernel);
// Whether a step of dt uses explicit viscosity under the scene's scheme.
bool usesExplicitViscosity(const SolverSettings& settings, const Kernel& kernel, double dt);
double maxMovableSpeed(const ParticleSet& particles);
// 0.25 Courant sqrt(l0 / |g|) (+inf without gravity). From rest the Courant limit sees no
// speed; the pressure's answer to a step of gravity is what goes unstable. Empirical: the
// hydrostatic tank (l0 = 5 mm) is stable at 2e-3 s = 0.09 sqrt(l0/g) and on the edge at
// 4e-3 s (max |n - n0| / n0 0.86); at Courant 0.2 this limit is 0.05 sqrt(l0/g).
double gravityTimeStepLimit(const SolverSettings& settings, const Kernel& kernel);
// The largest dt the step may take (dt_max aside), and what sets it.
TimeStepChoice stableTimeStep(const ParticleSet& particles, const Kernel& kernel, const SolverSettings& settings);
TimeStepChoice chooseTimeStep(const ParticleSet& particles, const Kernel& kernel,
                              const SolverSettings& settings);

}  // namespace fibermps
