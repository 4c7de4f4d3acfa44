#pragma once
// The MPS weight function (Eq. 1) and the constants n0 and lambda (Eq. 2, 5),
// computed once from a perfect square lattice of spacing l0.

namespace fibermps {

struct Kernel {
  double l0 = 0.0;      // particle spacing
  double re = 0.0;      // influence radius
  double n0 = 0.0;      // PND of a particle with full support on the lattice
  double lambda = 0.0;  // Laplacian constant (Eq. 5)
  int neighbours0 = 0;  // neighbours within re on the lattice
  double smooth0 = 0.0; // sum of smoothWeight over the lattice's neighbours
  static constexpr int dim = 2;

  double weight(double r) const { return (r > 0.0 && r < re) ? re / r - 1.0 : 0.0; }
  // The Wendland C2 shape (1 - q)^4 (4 q + 1), q = r / re, for gradients of the particle
  // concentration (mps/ParticleShifting.h): smooth where weight() is singular at r = 0.
  double smoothWeight(double r) const {
    if (r >= re) return 0.0;
    const double s = 1.0 - r / re;
    return s * s * s * s * (4.0 * r / re + 1.0);
  }
  // d smoothWeight / dr.
  double smoothSlope(double r) const {
    if (r >= re) return 0.0;
    const double s = 1.0 - r / re;
    return -20.0 * r / (re * re) * s * s * s;
  }
};

Kernel makeKernel(double l0, double reOverL0);

}  // namespace fibermps
