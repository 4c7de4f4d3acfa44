// Jeffery's equation (core/Jeffery.h): lambda, the rotation rate in simple shear, and the
// equivalent aspect ratio of a cylinder (the published fit and Cox's estimate).
#include <gtest/gtest.h>

#include <cmath>

#include "core/Jeffery.h"

namespace fibermps {
namespace {

double phi0Euler(const JefferyRate& rate, double phi0, double dt) { return phi0 + dt * rate.at(phi0); }

TEST(Jeffery, ShapeFactorOfEllipsesAndOfALine) {
  EXPECT_DOUBLE_EQ(shapeFactor(1.0), 0.0);
  EXPECT_DOUBLE_EQ(shapeFactor(4.0), 15.0 / 17.0);
  EXPECT_DOUBLE_EQ(shapeFactor(INFINITY), 1.0);
}

// u = (gdot y, 0): dphi/dt = -gdot / (r^2 + 1) (r^2 sin^2 phi + cos^2 phi).
TEST(Jeffery, RateInSimpleShearIsJefferys) {
  const double gdot = 500.0;
  Mat2 L;
  L << 0.0, gdot, 0.0, 0.0;
  for (double r : {1.0, 4.0, 10.0, 40.0})
    for (double phi : {0.0, 0.3, 1.2, M_PI / 2, 2.5}) {
      const double expected = -gdot / (r * r + 1) * (r * r * std::pow(std::sin(phi), 2) + std::pow(std::cos(phi), 2));
      EXPECT_NEAR(jefferyRate(L, shapeFactor(r)).at(phi), expected, 1e-9 * gdot) << "r " << r << ", phi " << phi;
    }
  // A line: -gdot sin^2 phi.
  EXPECT_NEAR(jefferyRate(L, shapeFactor(INFINITY)).at(0.7), -gdot * std::pow(std::sin(0.7), 2), 1e-9 * gdot);
  // Rigid rotation turns every fiber at the fluid's rate, whatever its shape.
  Mat2 W;
  W << 0.0, -30.0, 30.0, 0.0;
  EXPECT_NEAR(jefferyRate(W, shapeFactor(4.0)).at(0.9), 30.0, 1e-12);
}

// One step's turn against Eq. 16 in simple shear, tan phi = tan theta / r with
// theta' = -gdot r / (r^2 + 1): at r 4, a tenth of a strain a step, within 1e-6 rad
// (measured 6e-8; the rate at the step's start misses by 2e-3 rad at 1.9 rad); steps ten
// times shorter cut the error by at least 1e4 (a fourth-order method's local error).
TEST(Jeffery, TurnOverAStepFollowsEquationSixteen) {
  const double gdot = 500.0, r = 4.0;
  Mat2 L;
  L << 0.0, gdot, 0.0, 0.0;
  const JefferyRate rate = jefferyRate(L, shapeFactor(r));
  const auto exact = [&](double phi0, double dt) {
    const double theta0 = std::atan2(r * std::sin(phi0), std::cos(phi0));
    const double theta = theta0 - gdot * r / (r * r + 1) * dt;
    return std::atan2(std::sin(theta), r * std::cos(theta));
  };
  for (double phi0 : {1.9, M_PI / 2, 0.4}) {
    const double error = std::abs(phi0 + rate.turn(phi0, 2e-4) - exact(phi0, 2e-4));
    const double finer = std::abs(phi0 + rate.turn(phi0, 2e-5) - exact(phi0, 2e-5));
    EXPECT_LT(error, 1e-6) << "phi0 " << phi0;
    EXPECT_LT(finer, 1e-4 * error + 1e-14) << "phi0 " << phi0;
  }
  EXPECT_GT(std::abs(phi0Euler(rate, 1.9, 2e-4) - exact(1.9, 2e-4)), 1e-3);
}

// Zhang et al.'s fit at the paper's L/d 4 and beyond; Cox's estimate past 50, where the two
// meet within 0.2 %.
TEST(Jeffery, CylinderEquivalentAspectRatio) {
  EXPECT_NEAR(cylinderEquivalentAspectRatio(4.0), 3.38752, 1e-9);
  EXPECT_NEAR(cylinderEquivalentAspectRatio(10.0), 7.612, 1e-9);
  EXPECT_NEAR(cylinderEquivalentAspectRatio(100.0), 1.24 * 100 / std::sqrt(std::log(100.0)), 1e-9);
  const double below = cylinderEquivalentAspectRatio(50.0), above = cylinderEquivalentAspectRatio(50.0 + 1e-9);
  EXPECT_LT(std::abs(above / below - 1.0), 2e-3);
  for (double r = 1.0; r < 200.0; r += 0.5)  // grows with r
    EXPECT_LT(cylinderEquivalentAspectRatio(r), cylinderEquivalentAspectRatio(r + 0.5)) << r;
}

}  // namespace
}  // namespace fibermps
