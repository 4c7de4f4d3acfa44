// The continuum orientation model's 1D Fokker-Planck solver (issue 7): without rotary
// diffusion a single orientation follows Jeffery's Eq. 16; with it, simple shear settles
// on the steady solution of the Fokker-Planck equation computed here independently (by
// quadrature of its integrating factor); isotropic stays isotropic without flow; the
// distribution stays normalised and non-negative; doubling the cells moves a11 by < 1e-3.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "analysis/JefferyOrbit.h"
#include "analysis/OrientationDistribution.h"

namespace fibermps {
namespace {

constexpr double kPi = 3.14159265358979323846;

Mat2 simpleShear(double rate) {
  Mat2 L;
  L << 0.0, rate, 0.0, 0.0;  // u = rate * y
  return L;
}

struct Distribution {
  OrientationGrid grid;
  std::vector<double> p, scratch;
  explicit Distribution(int cells) : grid(cells), p(cells), scratch(grid.scratchSize()) { grid.isotropic(p.data()); }
  void run(const Mat2& L, double lambda, double diffusion, double dt, int steps) {
    const JefferyRate rate = jefferyRate(L, lambda);
    for (int s = 0; s < steps; ++s) grid.advance(p.data(), rate, diffusion, dt, scratch.data());
  }
  double a11() const { return grid.tensor(p.data()).a11; }
};

// An angle in [0, pi): jefferyAngle is continuous through -90, -180, ...
double folded(double phi) {
  phi = std::fmod(phi, kPi);
  return phi < 0 ? phi + kPi : phi;
}

double circularDistance(double a, double b) {
  const double d = std::fmod(std::abs(a - b), kPi);
  return std::min(d, kPi - d);
}

TEST(OrientationDistribution, JefferyRateOfSimpleShear) {
  const double r = 4.0, lambda = shapeFactor(r), rate = 500.0;
  const JefferyRate j = jefferyRate(simpleShear(rate), lambda);
  // phidot = -rate (r^2 sin^2 + cos^2) / (r^2 + 1): slow along the flow, fast across it.
  for (double phi : {0.0, 0.3, kPi / 2, 2.0}) {
    const double expected = -rate * (r * r * std::sin(phi) * std::sin(phi) + std::cos(phi) * std::cos(phi)) / (r * r + 1);
    EXPECT_NEAR(j.a + j.b * std::cos(2 * phi) + j.c * std::sin(2 * phi), expected, 1e-9 * rate);
  }
}

TEST(OrientationDistribution, WithoutDiffusionThePeakFollowsJeffery) {
  // A fiber's turn squeezes the distribution by r^2 along the flow and stretches it by r^2
  // across: a start one cell wide is a few cells wide after the slow part and some tens of
  // degrees at the flip, so the peak is followed through the flip only on fine cells,
  // and its tail drags the peak behind by up to 3 degrees (720 cells, 2 periods).
  const double r = 4.0, rate = 1.0, dt = 0.01;
  Distribution d(720);
  const double phi0 = kPi / 2;
  d.grid.aligned(phi0, d.p.data());
  const double period = 2 * kPi * (r + 1 / r) / rate;
  double worstSlow = 0.0, worstFlip = 0.0, t = 0.0;
  const int steps = static_cast<int>(std::lround(0.05 * period / dt));
  for (int sample = 1; sample <= 20; ++sample) {  // a whole period in twentieths: two flips
    d.run(simpleShear(rate), shapeFactor(r), 0.0, dt, steps);
    t += steps * dt;
    const int peak = static_cast<int>(std::max_element(d.p.begin(), d.p.end()) - d.p.begin());
    const double peakAngle = (peak + 0.5) * d.grid.width(), exact = folded(jefferyAngle(r, rate, phi0, t));  // Eq. 16
    double& worst = std::abs(exact - kPi / 2) < kPi / 6 ? worstFlip : worstSlow;
    worst = std::max(worst, circularDistance(peakAngle, exact));
  }
  EXPECT_LT(worstSlow, 3.0 * kPi / 180) << "worst " << worstSlow * 180 / kPi << " deg more than 30 deg from the flip";
  EXPECT_LT(worstFlip, 5.0 * kPi / 180) << "worst " << worstFlip * 180 / kPi << " deg within 30 deg of the flip";
}

// The steady distribution of dpsi/dt = -(psi phidot)' + D psi'' on [0, pi): the flux
// J = psi phidot - D psi' is constant, so psi(phi) is proportional to
// integral_phi^{phi+pi} exp(-(G(s) - G(phi))) ds with G' = phidot / D.
double steadyA11(const JefferyRate& j, double D) {
  const auto G = [&](double phi) { return (j.a * phi + 0.5 * j.b * std::sin(2 * phi) - 0.5 * j.c * std::cos(2 * phi)) / D; };
  const int outer = 720, inner = 4000;
  double norm = 0.0, c2 = 0.0;
  for (int k = 0; k < outer; ++k) {
    const double phi = (k + 0.5) * kPi / outer;
    double psi = 0.0;  // Simpson over s in [phi, phi + pi]
    for (int m = 0; m <= inner; ++m) {
      const double s = phi + kPi * m / inner;
      const double weight = (m == 0 || m == inner) ? 1.0 : (m % 2 ? 4.0 : 2.0);
      psi += weight * std::exp(G(phi) - G(s));
    }
    norm += psi;
    c2 += psi * std::cos(2 * phi);
  }
  return 0.5 * (1.0 + c2 / norm);
}

TEST(OrientationDistribution, SimpleShearSettlesOnTheSteadyFokkerPlanckSolution) {
  const double r = 4.0, rate = 1.0;
  for (double ci : {0.01, 0.05}) {
    const double D = ci * rate;
    const double expected = steadyA11(jefferyRate(simpleShear(rate), shapeFactor(r)), D);
    Distribution d(60);
    d.run(simpleShear(rate), shapeFactor(r), D, 0.01, static_cast<int>(30.0 / D / 0.01));  // 30 / D: settled
    EXPECT_NEAR(d.a11(), expected, 1e-3) << "C_I " << ci;
    // And the steady a11 is not that of no diffusion (0.5 + ...): diffusion matters here.
    EXPECT_GT(std::abs(expected - 0.5), 0.05);
  }
}

TEST(OrientationDistribution, DoublingTheCellsMovesA11ByLessThan1e3) {
  // Simple shear from a 3-degree bundle across the flow, through a flip, at the paper's
  // C_I bound for Vf 10 % (0.002) and at 0.01: the default 120 cells against 240. (At
  // C_I = 0.001 it takes 240 against 480; without diffusion nothing converges, the bundle
  // is squeezed below any cell.)
  const double r = 4.0, rate = 1.0;
  const double flip = kPi * (r + 1 / r) / rate;
  for (double ci : {0.002, 0.01}) {
    double previous = 0.0;
    for (int cells : {120, 240}) {
      Distribution d(cells);
      std::fill(d.p.begin(), d.p.end(), 0.0);
      for (int k = 0; k < cells; ++k)
        if (std::abs((k + 0.5) * d.grid.width() - kPi / 2) < 1.5 * kPi / 180) d.p[k] = 1.0;
      const double sum = std::accumulate(d.p.begin(), d.p.end(), 0.0);
      for (double& v : d.p) v /= sum;
      for (double t : {0.5 * flip, 0.5 * flip}) d.run(simpleShear(rate), shapeFactor(r), ci * rate, 0.005, std::lround(t / 0.005));
      if (cells == 240) {
        EXPECT_LT(std::abs(d.a11() - previous), 1e-3) << "C_I " << ci << ": " << d.a11() << " against " << previous;
      }
      previous = d.a11();
    }
  }
}

TEST(OrientationDistribution, IsotropicStaysIsotropicWithoutFlow) {
  Distribution d(60);
  d.run(Mat2::Zero(), shapeFactor(4.0), 0.0, 0.01, 1000);
  for (double v : d.p) EXPECT_EQ(v, 1.0 / 60);
  EXPECT_NEAR(d.a11(), 0.5, 1e-15);
  d.run(Mat2::Zero(), shapeFactor(4.0), 0.3, 0.01, 1000);  // diffusion of a flat profile
  for (double v : d.p) EXPECT_NEAR(v, 1.0 / 60, 1e-15);
}

TEST(OrientationDistribution, StaysNormalisedAndNonNegativeInAnyFlow) {
  std::mt19937 random(7);
  std::normal_distribution<double> gauss(0.0, 300.0);
  std::uniform_real_distribution<double> ci(0.0, 0.02);
  Distribution d(60);
  d.grid.aligned(0.2, d.p.data());
  for (int step = 0; step < 2000; ++step) {
    Mat2 L;
    L << gauss(random), gauss(random), gauss(random), gauss(random);
    d.run(L, shapeFactor(10.0), ci(random) * shearRate(L), 2e-4, 1);
    ASSERT_GE(*std::min_element(d.p.begin(), d.p.end()), 0.0) << "step " << step;
    ASSERT_NEAR(std::accumulate(d.p.begin(), d.p.end(), 0.0), 1.0, 1e-12) << "step " << step;
  }
}

TEST(OrientationDistribution, TensorOfAlignedAndIsotropic) {
  OrientationGrid grid(180);
  std::vector<double> p(180);
  grid.aligned(0.0, p.data());
  EXPECT_GT(grid.tensor(p.data()).a11, 0.9998);
  grid.aligned(kPi / 4 + 1e-6, p.data());
  const PlanarTensor diagonal = grid.tensor(p.data());
  EXPECT_NEAR(diagonal.a12, 0.5, 1e-3);
  EXPECT_NEAR(diagonal.principalAngleDegrees(), 45.5, 0.01);  // the cell's centre
  grid.isotropic(p.data());
  EXPECT_NEAR(grid.tensor(p.data()).a11, 0.5, 1e-15);
  EXPECT_NEAR(grid.tensor(p.data()).a12, 0.0, 1e-15);
}

}  // namespace
}  // namespace fibermps
