#pragma once
// Jeffery's equation in the plane: a fiber of direction p = (cos phi, sin phi) and
// equivalent aspect ratio r_e in a linear flow u = L x turns at
//   dphi/dt = Omega + lambda p x (E p) = a + b cos 2phi + c sin 2phi,
//   lambda = (r_e^2 - 1) / (r_e^2 + 1),
// Omega = (L21 - L12) / 2 the fluid's rotation rate and E = (L + L^T) / 2 its strain rate.
// r_e = infinity (lambda = 1) is a line: what the rigid fit of Eq. 11-12 [YSS12] gives
// for particles on a line in a linear flow.
#include <cmath>

#include "core/Vec2.h"

namespace fibermps {

// lambda of Jeffery's equation; an infinite r_e gives 1.
inline double shapeFactor(double equivalentAspectRatio) {
  if (std::isinf(equivalentAspectRatio)) return 1.0;
  const double r2 = equivalentAspectRatio * equivalentAspectRatio;
  return (r2 - 1.0) / (r2 + 1.0);
}

struct JefferyRate {
  double a = 0.0, b = 0.0, c = 0.0;  // dphi/dt = a + b cos 2phi + c sin 2phi
  double at(double phi) const { return a + b * std::cos(2.0 * phi) + c * std::sin(2.0 * phi); }
  // The turn from phi over dt in this flow, by one classical Runge-Kutta step: the rate
  // changes by a factor of r_e^2 between alignment and a flip, and the rate at the step's start
  // (Euler) made the period depend on the time step (3 % from Courant 0.2 to 0.6).
  double turn(double phi, double dt) const {
    const double k1 = at(phi), k2 = at(phi + 0.5 * dt * k1), k3 = at(phi + 0.5 * dt * k2), k4 = at(phi + dt * k3);
    return dt * (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0;
  }
};

inline JefferyRate jefferyRate(const Mat2& L, double lambda) {
  const double e12 = 0.5 * (L(0, 1) + L(1, 0));
  return {0.5 * (L(1, 0) - L(0, 1)), lambda * e12, -0.5 * lambda * (L(0, 0) - L(1, 1))};
}

// The flow around one fiber, as the rigid stage needs it: the velocity gradient of the
// linear field fitted to the particles around it (mps/FiberAmbientFlow.h); fitted is false
// where too few particles surround the fiber to fit one.
struct AmbientFlow {
  Mat2 gradient = Mat2::Zero();
  bool fitted = false;
};

// The equivalent aspect ratio of a 3D cylinder of length / diameter r: the fit of Zhang,
// Smith, Jack & Montgomery-Smith [ZSJM11], 0.000035 r^3 - 0.00467 r^2 + 0.764 r + 0.404,
// up to r = 50, where it meets Cox's slender-body estimate 1.24 r / sqrt(ln r) [Cox71]
// (within 0.2 %), which serves beyond.
double cylinderEquivalentAspectRatio(double lengthOverDiameter);

}  // namespace fibermps
