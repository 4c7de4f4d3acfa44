// One rigid fiber in simple shear (paper 4.1, Fig. 9-10): its angle against Jeffery's
// orbit, Eq. 16, written here again from the formula (tan phi = tan(theta) / r) so that the
// check does not lean on the tracker's own copy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analysis/JefferyOrbit.h"
#include "support/RunScene.h"

namespace fibermps {
namespace {

using testing::readCsv;
using testing::runSceneFile;
using testing::sceneFile;

constexpr double kShear = 500.0;

// Eq. 16 as the paper prints it, for 0 < phi <= 90 degrees (the first quarter period).
double jefferyDegrees(double r, double t) {
  const double theta = -kShear * r * t / (r * r + 1) + M_PI / 2;  // phi0 = 90 degrees
  return std::atan(std::tan(theta) / r) * 180 / M_PI;
}

struct Orbit {
  double rmsFirstQuarter = 0.0;  // degrees, against Eq. 16 with r = N
  double lowest = 90.0;          // degrees (continuous angle)
  double effectiveRatio = 0.0;   // from the period
  long steps = 0;
};

Orbit runOrbit(const std::string& scene, int n, const std::vector<std::string>& overrides = {}) {
  std::filesystem::path dir;
  const RunSummary s = runSceneFile(sceneFile(scene), overrides, dir);
  EXPECT_EQ(s.status, "ok") << s.message;
  Orbit o;
  o.steps = s.steps;
  const testing::Csv csv = readCsv(dir / "jeffery.csv");
  const auto t = csv.column("time"), phi = csv.column("angle_deg_0");
  double sum = 0.0;
  long count = 0;
  bool firstQuarter = true;
  for (std::size_t k = 0; k < t.size(); ++k) {
    o.lowest = std::min(o.lowest, phi[k]);
    if (phi[k] < 0) firstQuarter = false;
    // Eq. 16 reaches 0 at a quarter of the nominal period; stop there too.
    if (!firstQuarter || t[k] > 0.25 * 2 * M_PI * (n + 1.0 / n) / kShear) continue;
    sum += std::pow(phi[k] - jefferyDegrees(n, t[k]), 2);
    ++count;
  }
  o.rmsFirstQuarter = std::sqrt(sum / std::max(count, 1L));
  EXPECT_FALSE(s.jefferyAspectRatios.empty());
  if (!s.jefferyAspectRatios.empty()) o.effectiveRatio = s.jefferyAspectRatios[0];
  std::printf("jeffery r = %d: RMS %.2f deg over the first quarter, lowest angle %.1f deg, r_e %.2f, %ld steps, %.1f s\n",
              n, o.rmsFirstQuarter, o.lowest, o.effectiveRatio, s.steps, s.wallSeconds);
  std::filesystem::remove_all(dir);
  return o;
}

}  // namespace

TEST(Jeffery, EquationSixteenHelperMatchesTheTracker) {
  for (double t : {0.0, 0.003, 0.01, 0.013})
    EXPECT_NEAR(jefferyAngle(4, kShear, M_PI / 2, t) * 180 / M_PI, jefferyDegrees(4, t), 1e-9);
  // Period of 2 pi (r + 1/r) / gamma_dot back to r.
  EXPECT_NEAR(effectiveAspectRatio(kShear, 2 * M_PI * (10 + 0.1) / kShear), 10.0, 1e-9);
}

// Aspect ratios 4 and 10 (20 and 40 are in the benchmark: 1 h and 9 h).
class JefferyOrbit : public ::testing::TestWithParam<int> {};

TEST_P(JefferyOrbit, FollowsEquation16AndTumbles) {
  const int n = GetParam();
  const Orbit o = runOrbit("jeffery_ar" + std::to_string(n) + ".json", n);
  EXPECT_LT(o.rmsFirstQuarter, 5.0);
  EXPECT_LE(o.lowest, -45.0) << "the fiber must flip through 0 and go on to 135 degrees";
  EXPECT_GE(o.effectiveRatio, 0.5 * n);
  EXPECT_LE(o.effectiveRatio, 2.0 * n);
}

INSTANTIATE_TEST_SUITE_P(AspectRatios, JefferyOrbit, ::testing::Values(4, 10));

// A scene without fibers never builds the rigid stage; one with fibers lists it.
TEST(Jeffery, OnlyScenesWithFibersHaveTheRigidStage) {
  std::filesystem::path dir;
  const RunSummary plain = runSceneFile(sceneFile("couette.json"), {"time.end=1e-4"}, dir);
  EXPECT_EQ(std::count(plain.stages.begin(), plain.stages.end(), "rigid"), 0);
  EXPECT_EQ(plain.fibers, 0u);
  EXPECT_FALSE(std::filesystem::exists(dir / "fibers.pvd"));
  std::filesystem::remove_all(dir);
  const RunSummary fiber = runSceneFile(sceneFile("jeffery_ar4.json"), {"time.end=1e-3"}, dir);
  EXPECT_EQ(std::count(fiber.stages.begin(), fiber.stages.end(), "rigid"), 1);
  EXPECT_EQ(fiber.fibers, 1u);
  EXPECT_TRUE(std::filesystem::exists(dir / "fibers.pvd"));
  EXPECT_TRUE(std::filesystem::exists(dir / "jeffery.svg"));
  EXPECT_LT(fiber.maxOutOfPlane, 1e-12);
  std::filesystem::remove_all(dir);
}

}  // namespace fibermps
