#pragma once
// Free-surface detection (paper 3.1): a particle is on the surface when its number
// density is below beta n0 and, as a guard against interior particles that only
// momentarily lack density, it also has fewer than ratio * N0 neighbours.
#include <vector>

#include "core/Domain.h"
#include "core/Kernel.h"
#include "core/ParticleSet.h"
#include "mps/Operators.h"

namespace fibermps {

// Marks particles.freeSurface; dummy walls are never on the surface.
// Returns the number of surface particles.
int detectFreeSurface(ParticleSet& particles, const std::vector<int>& neighbourCount,
                      const Kernel& kernel, double beta, double neighbourRatio);

// Whether the fluid fills its container: no empty cell (of `cell` metres, about 2 l0,
// so voids some 3 cells across are found) borders a cell holding a movable particle, with the walls' outside and the periodic
// seams taken into account. A filled container (a periodic shear box) has no free surface
// to find, and looking for one there does harm: particles packed irregularly around
// fibers fall below beta n0, pin the pressure at 0 for a step, and the rest of the box
// (whose pressure level is then set only by the weak compressibility, MPa away) kicks
// them.
bool fluidFillsContainer(const ParticleSet& particles, const Domain& domain, double cell);

// Marks which particles carry pressure this step (ParticleSet::carriesPressure): a wall
// layer away from the fluid would otherwise drag the pressure of the wall next to it
// down (behind a piston, above a free surface) and let the fluid into the wall.
void markPressureCarriers(ParticleSet& particles, const Neighbourhood& nb);

}  // namespace fibermps
