// One rigid fiber in shear at 500 1/s (paper 4.1, Fig. 9-10) against Jeffery's equation for
// the r_e the scene sets: the orbit's period, its angle over the first quarter period, the
// line (r_e infinite) that never flips, and the period's independence of the time step.
// Eq. 16 is written again from the formula in support/JefferyMetrics.h, so that the check
// does not lean on the tracker's own copy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "analysis/JefferyOrbit.h"
#include "support/JefferyMetrics.h"
#include "support/RunScene.h"

namespace fibermps {
namespace {

using testing::Orbit;
using testing::periodOf;
using testing::quarterRms;
using testing::readOrbit;
using testing::runSceneFile;
using testing::sceneFile;
using testing::wholePeriodRms;

constexpr double kShear = testing::kJefferyShear;

Orbit runOrbit(const std::string& scene, const std::vector<std::string>& overrides) {
  std::filesystem::path dir;
  const RunSummary s = runSceneFile(sceneFile(scene), overrides, dir);
  EXPECT_EQ(s.status, "ok") << s.message;
  const Orbit o = readOrbit(dir / "jeffery.csv");
  std::filesystem::remove_all(dir);
  std::printf("%s %s: %zu flips, period %.5f s, %ld steps, %.1f s\n", scene.c_str(),
              overrides.empty() ? "" : overrides.back().c_str(), o.flips.size(), o.period(), s.steps, s.wallSeconds);
  return o;
}

}  // namespace

TEST(Jeffery, EquationSixteenHelperMatchesTheTracker) {
  for (double t : {0.0, 0.003, 0.01, 0.013})
    EXPECT_NEAR(jefferyAngle(4, kShear, M_PI / 2, t) * 180 / M_PI, testing::equationSixteenDegrees(4, t), 1e-9);
  // Period of 2 pi (r + 1/r) / gamma_dot back to r.
  EXPECT_NEAR(effectiveAspectRatio(kShear, periodOf(10)), 10.0, 1e-9);
}

// The paper's model (r_e infinite): a line from 90 degrees follows
// cot phi = cot phi0 + gamma_dot t towards 0 and never flips.
TEST(Jeffery, InfiniteAspectRatioTurnsLikeALineAndNeverFlips) {
  const Orbit o = runOrbit("jeffery_ar4.json", {"time.end=0.05", "fibers.equivalent_aspect_ratio=\"infinite\""});
  double worst = 0.0;
  for (std::size_t k = 0; k < o.time.size(); ++k)
    worst = std::max(worst, std::abs(o.angle[k] - std::atan2(1.0, kShear * o.time[k]) * 180 / M_PI));
  std::printf("line: largest error %.2f deg up to 0.05 s\n", worst);
  EXPECT_LT(worst, 1.0);  // measured 0.13 deg
  EXPECT_GT(*std::min_element(o.angle.begin(), o.angle.end()), 0.0);
  EXPECT_TRUE(o.flips.empty());
}

// The paper's Eq. 11-12 as printed (rotation "particle_fit"): the fiber turns with its own
// particles, which the predictor moves as one rigid body in the resin, so it follows the
// line only roughly: ahead of it in the first milliseconds, then behind, and never
// flipping. Measured at Courant 0.19 / 0.2 / 0.21: largest error before 10 ms 3.84 / 3.90
// / 3.85 deg, after it 1.32 / 1.63 / 1.65 deg, the angle at 0.05 s 3.60 / 3.77 / 3.94 deg
// (the line: 2.29). No fitted flow: the stage is not run.
TEST(Jeffery, ParticleFitTurnsDownNearTheLineAndNeverFlips) {
  std::filesystem::path dir;
  const RunSummary s = runSceneFile(sceneFile("jeffery_ar4.json"),
                                    {"time.end=0.05", "fibers.rotation=\"particle_fit\"",
                                     "fibers.equivalent_aspect_ratio=\"infinite\""},
                                    dir);
  ASSERT_EQ(s.status, "ok") << s.message;
  const Orbit o = readOrbit(dir / "jeffery.csv");
  std::filesystem::remove_all(dir);
  EXPECT_EQ(std::count(s.stages.begin(), s.stages.end(), "fiber flow"), 0);
  double worstEarly = 0.0, worstLate = 0.0;
  for (std::size_t k = 0; k < o.time.size(); ++k) {
    const double error = std::abs(o.angle[k] - std::atan2(1.0, kShear * o.time[k]) * 180 / M_PI);
    double& worst = o.time[k] < 0.01 ? worstEarly : worstLate;
    worst = std::max(worst, error);
  }
  std::printf("particle fit: largest error %.2f deg before 10 ms, %.2f after; %.2f deg at 0.05 s\n", worstEarly,
              worstLate, o.angle.back());
  EXPECT_LT(worstEarly, 5.0);
  EXPECT_LT(worstLate, 2.5);
  EXPECT_LT(o.angle.back(), 5.0);
  EXPECT_GT(*std::min_element(o.angle.begin(), o.angle.end()), 0.0);
  EXPECT_TRUE(o.flips.empty());
}

// One whole period (two flips) for r_e = 4 and 10 with 4 particles, and r_e = 10 with 10:
// the period within 3 % of 2 pi (r_e + 1/r_e) / gamma_dot and the angle on Eq. 16 within
// 2 deg RMS from 90 degrees through both flips. The RMS of one run moves with its period
// (near a flip a period 0.5 % off puts the angle several degrees off), and runs that differ
// by round-off scatter by +-0.5 % in period, so the 4-particle cases run at Courant 0.19,
// 0.2 and 0.21 and the median RMS is held to 2 deg. Measured: r_e 4 0.22-0.96 deg; r_e 10
// on 4 particles 0.67-2.13 deg (1.25, 0.86, 2.13, 0.67, 1.34 at Courant 0.19-0.21), periods
// -0.43 to +0.46 %; on 10 particles (Courant 0.2) +0.26 %, 0.48 deg.
struct OrbitCase {
  std::string scene;
  double re;
  double end;
  std::vector<double> courants;  // empty: the scene's
};
void PrintTo(const OrbitCase& c, std::ostream* out) { *out << c.scene << " with r_e " << c.re; }
class JefferyOrbit : public ::testing::TestWithParam<OrbitCase> {};

TEST_P(JefferyOrbit, WholePeriodFollowsEquationSixteen) {
  const OrbitCase c = GetParam();
  std::vector<std::vector<std::string>> runs;
  const std::vector<std::string> base = {"time.end=" + std::to_string(c.end),
                                         "fibers.equivalent_aspect_ratio=" + std::to_string(c.re)};
  if (c.courants.empty()) runs.push_back(base);
  for (double courant : c.courants) {
    runs.push_back(base);
    runs.back().insert(runs.back().begin(), "time.courant=" + std::to_string(courant));
  }
  std::vector<double> rms;
  for (const std::vector<std::string>& overrides : runs) {
    const Orbit o = runOrbit(c.scene, overrides);
    ASSERT_GE(o.flips.size(), 2u) << "a whole period needs two flips";
    const double fitted = effectiveAspectRatio(kShear, o.period());
    rms.push_back(wholePeriodRms(o, c.re));
    std::printf("r_e %.0f, %s: period %.5f s against %.5f (%+.2f %%), r_e from it %.2f, whole-period RMS %.2f deg\n",
                c.re, overrides.front().c_str(), o.period(), periodOf(c.re), 100 * (o.period() / periodOf(c.re) - 1),
                fitted, rms.back());
    EXPECT_NEAR(o.period() / periodOf(c.re), 1.0, 0.03);
  }
  std::nth_element(rms.begin(), rms.begin() + rms.size() / 2, rms.end());
  EXPECT_LT(rms[rms.size() / 2], 2.0) << "median of " << rms.size() << " runs";
}

INSTANTIATE_TEST_SUITE_P(AspectRatios, JefferyOrbit,
                         ::testing::Values(OrbitCase{"jeffery_ar4.json", 4, 0.06, {0.19, 0.2, 0.21}},
                                           OrbitCase{"jeffery_ar4.json", 10, 0.135, {0.19, 0.2, 0.21}},
                                           OrbitCase{"jeffery_ar10.json", 10, 0.135, {}}),
                         [](const ::testing::TestParamInfo<OrbitCase>& info) {
                           return info.param.scene.substr(0, info.param.scene.find('.')) + "_re" +
                                  std::to_string(static_cast<int>(info.param.re));
                         });

// r_e 40 on 4 particles: the first half-turn (from 90 to -90 degrees) within 3 % of
// Jeffery's T / 2 and the first quarter period on Eq. 16 within 2 deg RMS. Measured at
// Courant 0.19-0.21: the half-turn -0.11 to +1.72 %, the quarter 0.04-0.06 deg. A whole
// period is not asserted: near alignment the fiber turns at gamma_dot / 1601, and the fit's
// step-to-step noise (about 5e-4 of the shear) moves a flip by up to 1.7 % between runs that
// differ by round-off, which alone puts the angle 2-12 deg RMS off over a period
// (docs/benchmarks.md).
TEST(Jeffery, LongFiberTakesItsFirstHalfTurnOnTime) {
  const double re = 40;
  const Orbit o = runOrbit("jeffery_ar4.json", {"time.end=0.27", "fibers.equivalent_aspect_ratio=40"});
  ASSERT_GE(o.flips.size(), 1u) << "no half-turn by 0.27 s";
  const double rms = quarterRms(o, re);
  std::printf("r_e 40: first half-turn %.5f s against %.5f (%+.2f %%), first-quarter RMS %.2f deg\n", o.flips[0],
              0.5 * periodOf(re), 100 * (o.flips[0] / (0.5 * periodOf(re)) - 1), rms);
  EXPECT_NEAR(o.flips[0] / (0.5 * periodOf(re)), 1.0, 0.03);
  EXPECT_LT(rms, 2.0);
}

// Away from the walls (jeffery_ar4_wide: the channel 6 fiber lengths wide, twice the
// paper's) the whole orbit of r_e 4 follows Eq. 16: RMS below 1 deg from 90 degrees through
// both flips, the period within 1 %. Measured at Courant 0.19-0.21: 0.31-0.65 deg, +0.26 to
// +0.53 % (+0.53 % and 0.65 deg at 0.2).
TEST(Jeffery, WholeOrbitFollowsEquationSixteenAwayFromTheWalls) {
  const Orbit o = runOrbit("jeffery_ar4_wide.json", {});
  ASSERT_GE(o.flips.size(), 2u) << "a whole period needs two flips";
  const double rms = wholePeriodRms(o, 4);
  std::printf("r_e 4, wide box: period %+.2f %%, whole-period RMS %.2f deg\n", 100 * (o.period() / periodOf(4) - 1), rms);
  EXPECT_NEAR(o.period() / periodOf(4), 1.0, 0.01);
  EXPECT_LT(rms, 1.0);
}

// The period does not move with the time step: r_e at Courant 0.2 and 0.6 within 2 %
// (measured 4.02 and 4.02; 3 % apart when the step's turn took the rate at its start).
TEST(Jeffery, PeriodDoesNotDependOnTheTimeStep) {
  double fitted[2];
  const char* courant[2] = {"time.courant=0.2", "time.courant=0.6"};
  for (int k = 0; k < 2; ++k) {
    const Orbit o = runOrbit("jeffery_ar4.json", {"time.end=0.06", courant[k]});
    ASSERT_GE(o.flips.size(), 2u);
    fitted[k] = effectiveAspectRatio(kShear, o.period());
  }
  std::printf("r_e %.2f at Courant 0.2, %.2f at 0.6\n", fitted[0], fitted[1]);
  EXPECT_NEAR(fitted[1] / fitted[0], 1.0, 0.02);
}

// A scene without fibers never builds the rigid stage; one with fibers lists it.
TEST(Jeffery, OnlyScenesWithFibersHaveTheRigidStage) {
  std::filesystem::path dir;
  const RunSummary plain = runSceneFile(sceneFile("couette.json"), {"time.end=1e-4"}, dir);
  EXPECT_EQ(std::count(plain.stages.begin(), plain.stages.end(), "rigid"), 0);
  EXPECT_EQ(std::count(plain.stages.begin(), plain.stages.end(), "fiber flow"), 0);
  EXPECT_EQ(plain.fibers, 0u);
  EXPECT_FALSE(std::filesystem::exists(dir / "fibers.pvd"));
  std::filesystem::remove_all(dir);
  const RunSummary fiber = runSceneFile(sceneFile("jeffery_ar4.json"), {"time.end=1e-3"}, dir);
  EXPECT_EQ(std::count(fiber.stages.begin(), fiber.stages.end(), "rigid"), 1);
  EXPECT_EQ(std::count(fiber.stages.begin(), fiber.stages.end(), "fiber flow"), 1);
  EXPECT_EQ(fiber.fibers, 1u);
  EXPECT_TRUE(std::filesystem::exists(dir / "fibers.pvd"));
  EXPECT_TRUE(std::filesystem::exists(dir / "jeffery.svg"));
  EXPECT_LT(fiber.maxOutOfPlane, 1e-12);
  std::filesystem::remove_all(dir);
}

}  // namespace fibermps
