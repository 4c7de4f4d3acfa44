// Couette flow in a periodic channel, plates at y = 0 and H moving at -V and +V.
// Steady at 200 Pa s: linear profile. Start-up at a lower viscosity: the series solution
// (from rest, see support/CouetteMetrics.h), with implicit and
// with explicit viscosity, and the two schemes agree.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "support/CouetteMetrics.h"
#include "support/RunScene.h"

namespace fibermps {
namespace {

using testing::readCsv;
using testing::runSceneFile;
using testing::sceneFile;

constexpr double H = testing::kCouetteHeight, V = testing::kCouettePlateSpeed;
using testing::couetteStartupExact;

// RMS over the 20 probe bins of (u_x - exact) / V; every bin must hold samples.
template <class Exact>
double profileError(const std::filesystem::path& csv, Exact exact) {
  const testing::ProfileError e = testing::couetteProfileError(csv, exact);
  EXPECT_EQ(e.bins, 20u);
  EXPECT_EQ(e.emptyBins, 0u);
  return e.rms;
}

}  // namespace

TEST(Couette, SteadyProfileIsLinearAt200PaS) {
  std::filesystem::path dir;
  const RunSummary s = runSceneFile(sceneFile("couette.json"), {}, dir);
  ASSERT_EQ(s.status, "ok") << s.message;
  EXPECT_GT(s.implicitViscositySteps, 0);  // 200 Pa s at dt 1e-4 s is far beyond explicit
  const double error = profileError(dir / "probe_profile.csv", [](double y) { return -V + 2 * V * y / H; });
  std::printf("couette steady, 200 Pa s: L2 error %.3f %% of V (%ld steps)\n", 100 * error, s.steps);
  EXPECT_LT(error, 0.01);
  std::filesystem::remove_all(dir);
}

// A free-slip top plate exerts no shear: the fluid ends up moving with the bottom plate.
// Run with the plain implicit step, and with the Stokes pressure (straight_path.json's 12
// Uzawa iterations): a moving free-slip wall leaves the fluid a cheap way to compress
// beside it, so the Uzawa update must be gentler there: omega 0.3 runs (and is asserted
// here), 0.5 and the default 0.8 blow up within four steps.
class CouetteFreeSlip : public ::testing::TestWithParam<std::vector<std::string>> {};

TEST_P(CouetteFreeSlip, PlateExertsNoShear) {
  std::vector<std::string> overrides = GetParam();
  overrides.push_back("geometry.walls.1.slip=true");
  std::filesystem::path dir;
  const RunSummary s = runSceneFile(sceneFile("couette.json"), overrides, dir);
  ASSERT_EQ(s.status, "ok") << s.message;
  const double error = profileError(dir / "probe_profile.csv", [](double) { return -V; });
  std::printf("couette, free-slip top plate (%zu more overrides): L2 deviation from -V %.4f %% of V\n",
              GetParam().size(), 100 * error);
  EXPECT_LT(error, 0.01);
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Schemes, CouetteFreeSlip,
                         ::testing::Values(std::vector<std::string>{},
                                           std::vector<std::string>{"fluid.stokes_iterations=12",
                                                                    "fluid.stokes_relaxation=0.3"}));

class CouetteStartup : public ::testing::TestWithParam<const char*> {};

// nu = 1e-4 m^2/s: the transient lasts ~H^2/(pi^2 nu) = 0.025 s = 250 steps of 1e-4 s.
TEST_P(CouetteStartup, FollowsSeriesSolution) {
  const double mu = 0.09, rho = 900, nu = mu / rho;
  std::vector<double> errors;
  for (double t : {0.005, 0.02}) {
    std::filesystem::path dir;
    const std::string w = "[" + std::to_string(t) + "," + std::to_string(t) + "]";
    const RunSummary s = runSceneFile(
        sceneFile("couette.json"),
        {"fluid.viscosity=0.09", std::string("fluid.viscosity_scheme=") + GetParam(),
         "time.end=" + std::to_string(t), "analysis.probes.0.window=" + w},
        dir);
    ASSERT_EQ(s.status, "ok") << s.message;
    const double error = profileError(dir / "probe_profile.csv", [&](double y) { return couetteStartupExact(y, t, nu); });
    std::printf("couette start-up, %s, t = %.3f s: L2 error %.3f %% of V (%ld steps)\n", GetParam(), t,
                100 * error, s.steps);
    EXPECT_GE(s.steps, 50);
    EXPECT_LT(error, 0.03);
    std::filesystem::remove_all(dir);
  }
}

INSTANTIATE_TEST_SUITE_P(Schemes, CouetteStartup, ::testing::Values("implicit", "explicit"));

TEST(Couette, ImplicitAndExplicitAgree) {
  std::vector<std::vector<double>> profiles;
  for (const char* scheme : {"implicit", "explicit"}) {
    std::filesystem::path dir;
    const RunSummary s = runSceneFile(sceneFile("couette.json"),
                                      {"fluid.viscosity=0.09", std::string("fluid.viscosity_scheme=") + scheme,
                                       "time.end=0.01", "analysis.probes.0.window=[0.01,0.01]"},
                                      dir);
    ASSERT_EQ(s.status, "ok") << s.message;
    profiles.push_back(readCsv(dir / "probe_profile.csv").column("velocity_x"));
    std::filesystem::remove_all(dir);
  }
  double sum = 0.0;
  for (std::size_t k = 0; k < profiles[0].size(); ++k) sum += std::pow((profiles[0][k] - profiles[1][k]) / V, 2);
  const double difference = std::sqrt(sum / profiles[0].size());
  std::printf("couette, implicit vs explicit at t = 0.01 s: L2 difference %.3f %% of V\n", 100 * difference);
  EXPECT_LT(difference, 0.01);
}

// The implicit step's two solvers (fluid.viscosity_solver) solve the same system: CG to its
// 1e-8 relative residual, CHOLMOD exactly with one factor reused for both components and
// all 12 Uzawa iterations of a step. Their profiles agree to 1e-6 of V.
TEST(Couette, CholmodAndConjugateGradientsGiveTheSameImplicitStep) {
  std::vector<std::vector<double>> profiles;
  for (const char* solver : {"cg", "cholmod"}) {
    std::filesystem::path dir;
    const RunSummary s = runSceneFile(sceneFile("couette.json"),
                                      {"fluid.viscosity=0.09", "fluid.viscosity_scheme=implicit",
                                       std::string("fluid.viscosity_solver=") + solver, "fluid.stokes_iterations=12",
                                       "fluid.stokes_relaxation=0.3", "time.end=0.01",
                                       "analysis.probes.0.window=[0.01,0.01]"},
                                      dir);
    ASSERT_EQ(s.status, "ok") << s.message;
    profiles.push_back(readCsv(dir / "probe_profile.csv").column("velocity_x"));
    std::filesystem::remove_all(dir);
  }
  ASSERT_EQ(profiles[0].size(), profiles[1].size());
  double worst = 0.0;
  for (std::size_t k = 0; k < profiles[0].size(); ++k) worst = std::max(worst, std::abs(profiles[0][k] - profiles[1][k]) / V);
  std::printf("couette, cholmod vs cg (12 Uzawa iterations) at t = 0.01 s: largest difference %.2e of V\n", worst);
  EXPECT_LT(worst, 1e-6);
}

// A box the resin fills, whose plates only slide along the periodic axis, has no free
// surface to search for; a dam break does.
TEST(Stages, FreeSurfaceSearchOnlyWhereTheFluidHasRoom) {
  std::filesystem::path dir;
  const RunSummary closed = runSceneFile(sceneFile("jeffery_ar4.json"), {"time.end=1e-3"}, dir);
  ASSERT_EQ(closed.status, "ok") << closed.message;
  EXPECT_EQ(std::count(closed.stages.begin(), closed.stages.end(), "free surface"), 0);
  EXPECT_EQ(std::count(closed.stages.begin(), closed.stages.end(), "number density"), 1);
  std::filesystem::remove_all(dir);
  const RunSummary open = runSceneFile(sceneFile("dam_break.json"), {"time.end=1e-3"}, dir);
  ASSERT_EQ(open.status, "ok") << open.message;
  EXPECT_EQ(std::count(open.stages.begin(), open.stages.end(), "free surface"), 1);
  std::filesystem::remove_all(dir);
}

}  // namespace fibermps
