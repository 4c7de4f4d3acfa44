#pragma once
// The velocity gradient L = du_a/dx_b of every particle, from the MPS gradient model with
// the correction matrix: L_i = [sum_j w_ij (u_j - u_i) r_ij^T / |r_ij|^2] C_i with
// C_i = [sum_j w_ij r_ij r_ij^T / |r_ij|^2]^-1. The plain model (d/n0 in place of C_i)
// is exact for a linear field only on a perfect lattice with full support; the corrected
// one wherever the neighbours span the plane. Walls count with their velocity (no-slip);
// slip-wall particles are left out, as they are in the viscous term.
#include <Eigen/Core>
#include <Eigen/LU>  // 2x2 inverse and determinant
#include <vector>

#include "core/ParticleSet.h"
#include "mps/Operators.h"

namespace fibermps {

// Flow quantities of one gradient (2D, incompressible or not).
inline Mat2 strainRate(const Mat2& L) { return 0.5 * (L + L.transpose()); }
// sqrt(2 D:D), the shear rate of simple shear.
inline double shearRate(const Mat2& L) {
  const Mat2 d = strainRate(L);
  return std::sqrt(2.0 * (d.array() * d.array()).sum());
}
// dv/dx - du/dy (positive counter-clockwise).
inline double vorticity(const Mat2& L) { return L(1, 0) - L(0, 1); }

// L for every particle in `which` (the others get zero). A particle whose neighbours do
// not span the plane (det C^-1 below 1e-6 of its square trace: one row or none) gets the
// plain model. Returns how many did.
int velocityGradients(const Neighbourhood& nb, const ParticleSet& particles, const std::vector<std::uint8_t>& which,
                      std::vector<Mat2>& out);

}  // namespace fibermps
