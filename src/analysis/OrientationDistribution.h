#pragma once
// The 2D fiber orientation distribution psi(phi) on [0, pi) of the continuum model
// (Folgar-Tucker without a closure): a 1D periodic Fokker-Planck equation
//   dpsi/dt = -d(psi phidot)/dphi + D_r d2psi/dphi2,   D_r = C_I * shear rate,
//   phidot = omega/2 + lambda [D12 cos 2phi - (D11 - D22)/2 sin 2phi]   (Jeffery),
// lambda = (r^2 - 1)/(r^2 + 1). Finite volumes: each cell holds the probability of its
// angles (they sum to 1 exactly, the fluxes cancel in pairs), MUSCL with the monotonized
// central limiter, SSP Runge-Kutta 2, and substeps short enough that no cell goes negative.
#include <vector>

#include "core/Jeffery.h"
#include "mps/VelocityGradient.h"

namespace fibermps {

struct PlanarTensor {
  double a11 = 0.5, a12 = 0.0;
  double a22() const { return 1.0 - a11; }
  // The principal direction, degrees in [0, 180).
  double principalAngleDegrees() const;
};

class OrientationGrid {
 public:
  explicit OrientationGrid(int cells);
  int cells() const { return cells_; }
  std::size_t scratchSize() const { return 6 * static_cast<std::size_t>(cells_) + 8; }
  double width() const { return width_; }

  // All fibers in the cell holding angle (radians, any value), or spread evenly.
  void aligned(double angle, double* p) const;
  void isotropic(double* p) const;
  // <p p> of the distribution (each cell's density taken constant over the cell).
  PlanarTensor tensor(const double* p) const;
  // Advances p (cells() probabilities) by dt; scratch holds scratchSize() doubles.
  // Returns the substeps taken.
  int advance(double* p, const JefferyRate& rate, double diffusion, double dt, double* scratch) const;

 private:
  // dp/dt of the discretisation into out, with the face velocities given.
  void rate(const double* p, const double* velocity, double diffusion, double* work, double* out) const;

  int cells_;
  double width_;
  std::vector<double> faceCos_, faceSin_;  // cos 2phi, sin 2phi at the right face of each cell
};

}  // namespace fibermps
