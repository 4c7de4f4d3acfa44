#include "analysis/OrientationTensor.h"

#include <algorithm>
#include <cmath>

namespace fibermps {
namespace {

Mat2 asMatrix(const PlanarTensor& a) {
  Mat2 m;
  m << a.a11, a.a12, a.a12, a.a22();
  return m;
}

// A4:D of the closure.
Mat2 closedContraction(const Mat2& a, const Mat2& D, Closure closure) {
  const double aD = (a.array() * D.array()).sum();
  const Mat2 quadratic = aD * a;
  if (closure == Closure::Quadratic) return quadratic;
  const Mat2 I = Mat2::Identity();
  const double trD = D.trace();
  const Mat2 linear = -(1.0 / 24.0) * (trD * I + 2.0 * D) + (1.0 / 6.0) * (trD * a + 2.0 * a * D + aD * I + 2.0 * D * a);
  const double f = std::clamp(1.0 - 4.0 * a.determinant(), 0.0, 1.0);
  return f * quadratic + (1.0 - f) * linear;
}

Mat2 rate(const Mat2& a, const Mat2& W, const Mat2& D, double lambda, double diffusion, Closure closure) {
  return W * a - a * W + lambda * (D * a + a * D - 2.0 * closedContraction(a, D, closure)) +
         2.0 * diffusion * (Mat2::Identity() - 2.0 * a);
}

}  // namespace

void advanceTensor(PlanarTensor& tensor, const Mat2& L, double lambda, double diffusion, double dt, Closure closure) {
  const Mat2 D = strainRate(L), W = 0.5 * (L - L.transpose());
  const double size = L.norm() + 4.0 * diffusion;
  const int substeps = std::max(1, static_cast<int>(std::ceil(size * dt / 0.05)));
  const double h = dt / substeps;
  Mat2 a = asMatrix(tensor);
  for (int s = 0; s < substeps; ++s) {
    const Mat2 k1 = rate(a, W, D, lambda, diffusion, closure);
    const Mat2 mid = a + h * k1;
    a = 0.5 * (a + mid + h * rate(mid, W, D, lambda, diffusion, closure));
    // Keep the trace 1 and the tensor symmetric against rounding.
    const double a12 = 0.5 * (a(0, 1) + a(1, 0));
    const double a11 = 0.5 * (1.0 + a(0, 0) - a(1, 1));
    a << a11, a12, a12, 1.0 - a11;
  }
  tensor.a11 = a(0, 0);
  tensor.a12 = a(0, 1);
}

}  // namespace fibermps
