#pragma once
// Free-surface detection (paper 3.1): a particle is on the surface when its number
// density is below beta n0 and, as guards against interior particles that only
// momentarily lack density, it also has fewer than ratio * N0 neighbours and its
// neighbours lie to one side: |sum w_ij r_ij| / sum w_ij above asymmetry * l0 (the
// neighbour-centre criterion of Khayyer et al. 2009 and Tsukamoto et al. 2016; on a
// square lattice with re = 2.1 l0 it is 0.49 l0 on a flat surface, 0.015 l0 one row in),
// unless its density is below betaDepleted n0. Without the asymmetry test resin beside a
// wall or in a fast bend (n = 0.8-0.95 n0, 9-10 neighbours, neighbours all around) was
// pinned at P = 0 inside resin at MPa and thrown across the channel.
#include <vector>

#include "core/Domain.h"
#include "core/Kernel.h"
#include "core/ParticleSet.h"
#include "mps/Operators.h"
#include "mps/Settings.h"

namespace fibermps {

// The pressure settings' surface test (mps/Settings.h has the defaults and their meaning).
struct SurfaceCriteria {
  explicit SurfaceCriteria(const PressureSettings& p = PressureSettings{})
      : beta(p.freeSurfaceBeta), neighbourRatio(p.surfaceNeighbourRatio), asymmetry(p.surfaceAsymmetry),
        betaDepleted(p.surfaceBetaDepleted) {}
  double beta;
  double neighbourRatio;
  double asymmetry;     // in l0; 0 leaves the test out
  double betaDepleted;  // below this x n0 a candidate is on the surface however its neighbours lie
};

// The weighted offsets of particle i's neighbours: moment = sum_j w_ij (x_j - x_i) and
// weight = sum_j w_ij. Their centre lies moment / weight from i; at a free surface
// -moment points out of the fluid.
struct NeighbourMoment {
  Vec2 moment = Vec2::Zero();
  double weight = 0.0;
};
NeighbourMoment neighbourMoment(const Neighbourhood& nb, int i);

// Marks particles.freeSurface; dummy walls are never on the surface.
// Returns the number of surface particles.
int detectFreeSurface(ParticleSet& particles, const Neighbourhood& nb,
                      const std::vector<int>& neighbourCount, const SurfaceCriteria& criteria);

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
