// The tensor equation with a closure (issue 7, optional: the commercial tools' practice).
// The quadratic closure is exact for a single orientation, so without diffusion a11 and
// a12 follow Eq. 16; the hybrid is exact at the isotropic state, so its first rate there
// is the distribution's; isotropic stays isotropic without flow; and in steady simple
// shear both differ from the closure-free solution by what the closure costs.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/JefferyOrbit.h"
#include "analysis/OrientationTensor.h"

namespace fibermps {
namespace {

constexpr double kPi = 3.14159265358979323846;

Mat2 simpleShear(double rate) {
  Mat2 L;
  L << 0.0, rate, 0.0, 0.0;
  return L;
}

TEST(OrientationTensor, QuadraticClosureFollowsJefferyFromASingleOrientation) {
  const double r = 4.0, rate = 1.0, dt = 0.01;
  PlanarTensor a{0.0, 0.0};  // along y
  double worst = 0.0, t = 0.0;
  const double period = 2 * kPi * (r + 1 / r) / rate;
  while (t < period) {
    advanceTensor(a, simpleShear(rate), shapeFactor(r), 0.0, dt, Closure::Quadratic);
    t += dt;
    const double phi = jefferyAngle(r, rate, kPi / 2, t);  // Eq. 16
    worst = std::max({worst, std::abs(a.a11 - std::cos(phi) * std::cos(phi)),
                      std::abs(a.a12 - std::sin(phi) * std::cos(phi))});
  }
  EXPECT_LT(worst, 1e-3);
}

TEST(OrientationTensor, HybridIsExactAtTheIsotropicState) {
  // One short step from isotropic: the distribution's change, on fine cells, is exact.
  const double r = 4.0, dt = 1e-3;
  Mat2 L;
  L << 0.3, 1.0, -0.4, -0.3;
  OrientationGrid grid(720);
  std::vector<double> p(720), scratch(grid.scratchSize());
  grid.isotropic(p.data());
  grid.advance(p.data(), jefferyRate(L, shapeFactor(r)), 0.0, dt, scratch.data());
  const PlanarTensor exact = grid.tensor(p.data());
  PlanarTensor hybrid, quadratic;
  advanceTensor(hybrid, L, shapeFactor(r), 0.0, dt, Closure::Hybrid);
  advanceTensor(quadratic, L, shapeFactor(r), 0.0, dt, Closure::Quadratic);
  EXPECT_NEAR(hybrid.a11 - 0.5, exact.a11 - 0.5, 0.01 * std::abs(exact.a11 - 0.5));
  EXPECT_NEAR(hybrid.a12, exact.a12, 0.01 * std::abs(exact.a12));
  // The quadratic closure is not exact there: it turns the isotropic state faster.
  EXPECT_GT(std::abs(quadratic.a11 - exact.a11), 0.1 * std::abs(exact.a11 - 0.5));
}

TEST(OrientationTensor, IsotropicStaysIsotropicWithoutFlow) {
  for (Closure c : {Closure::Quadratic, Closure::Hybrid}) {
    PlanarTensor a;
    for (int s = 0; s < 1000; ++s) advanceTensor(a, Mat2::Zero(), shapeFactor(4.0), 0.5, 0.01, c);
    EXPECT_NEAR(a.a11, 0.5, 1e-14);
    EXPECT_NEAR(a.a12, 0.0, 1e-14);
  }
}

TEST(OrientationTensor, SteadyShearAgainstTheClosureFreeSolution) {
  const double r = 4.0, rate = 1.0, D = 0.01;
  OrientationGrid grid(120);
  std::vector<double> p(120), scratch(grid.scratchSize());
  grid.isotropic(p.data());
  PlanarTensor hybrid, quadratic;
  for (int s = 0; s < 40000; ++s) {  // t = 400 = 4 / D: settled
    grid.advance(p.data(), jefferyRate(simpleShear(rate), shapeFactor(r)), D, 0.01, scratch.data());
    advanceTensor(hybrid, simpleShear(rate), shapeFactor(r), D, 0.01, Closure::Hybrid);
    advanceTensor(quadratic, simpleShear(rate), shapeFactor(r), D, 0.01, Closure::Quadratic);
  }
  const double exact = grid.tensor(p.data()).a11;
  // What the closures cost here (printed for the docs), and that they stay physical.
  std::printf("steady a11 at C_I %.2f, r %.0f: distribution %.4f, hybrid %.4f, quadratic %.4f\n", D, r, exact,
              hybrid.a11, quadratic.a11);
  // The hybrid is close (0.799 against 0.789); the quadratic closure over-aligns, its known
  // bias (0.93), but stays a tensor of fibers.
  EXPECT_NEAR(hybrid.a11, exact, 0.02);
  EXPECT_GT(quadratic.a11, exact + 0.05);
  EXPECT_LE(quadratic.a11, 1.0);
}

}  // namespace
}  // namespace fibermps
