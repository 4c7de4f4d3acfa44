#pragma once
// Particle shifting (Fickian form, Lind, Xu, Stansby & Rogers 2012): after the
// correction, each resin particle moves down the gradient of the particle concentration,
//   dr_i = -D_i grad C_i,  C_i = sum_j smoothWeight(r_ij) / smooth0 (core/Kernel.h, 1 on the lattice),
// with D_i = A re |u_i| dt (Skillen et al. 2013), so that over a stretch of flow the shift
// depends on the distance travelled, not on the number of steps taken. Walls and fibers
// count in C (resin is pushed off them) but are never shifted. On the free surface and
// next to it the shift's part along the outward normal is removed, so the surface is not
// pushed outward. The velocity is carried to the new position to first order,
// u_i += L_i dr_i, with L the corrected velocity gradient (mps/VelocityGradient.h).
#include <vector>

#include "core/ParticleSet.h"
#include "mps/Operators.h"

namespace fibermps {

struct ShiftingReport {
  int shifted = 0;   // particles moved
  int limited = 0;   // shifts cut to the cap
  double largest = 0.0;  // largest shift, in l0
};

struct ShiftingBuffers {
  std::vector<Vec2> concentrationGradient;
  std::vector<Vec2> normal;  // outward, of surface particles
  std::vector<Vec2> move;    // the shift
  std::vector<std::uint8_t> which;
  std::vector<Mat2> gradient;
};

// coefficient: A; cap: the largest shift in a step, in l0. Free-surface flags are the
// step's (particles.freeSurface).
ShiftingReport shiftParticles(ParticleSet& particles, const Neighbourhood& nb, double coefficient, double cap,
                              double dt, ShiftingBuffers& buffers);

}  // namespace fibermps
