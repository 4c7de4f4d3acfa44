#pragma once
// The second-order orientation tensor equation with a closure, the commercial tools'
// practice (Advani & Tucker 1987), in the plane:
//   da/dt = W a - a W + lambda (D a + a D - 2 A4:D) + 2 D_r (I - 2 a),
// where A4:D needs the unknown fourth-order tensor. Quadratic: A4:D = (a:D) a, exact for a
// single orientation. Hybrid: f quadratic + (1 - f) linear with f = 1 - 4 det a (0 when
// isotropic, 1 when aligned); the 2D linear closure is exact for the isotropic state.
#include "analysis/OrientationDistribution.h"

namespace fibermps {

enum class Closure { Quadratic, Hybrid };

// Advances (a11, a12) by dt (RK2 in substeps of at most 0.05 / |L|; a22 = 1 - a11).
void advanceTensor(PlanarTensor& a, const Mat2& velocityGradient, double lambda, double diffusion, double dt,
                   Closure closure);

}  // namespace fibermps
