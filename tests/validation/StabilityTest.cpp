// Stress tests of the time step: a step asked to take an absurd dt is refused before
// anything moves; a tank at rest with an absurd dt_max is held by the gravity limit
// (from rest the Courant limit sees no speed, so dt_max alone used to set the first step:
// at 1 s the tank blew up in its third step); and the scenes stay stable with a margin
// below the largest stable Courant number that bench_stability finds by bisection.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "app/Simulation.h"
#include "mps/FluidSolver.h"
#include "mps/TimeStep.h"
#include "scene/SceneLoader.h"
#include "support/RunScene.h"

namespace fibermps {
namespace {

LoadedScene hydrostatic(const std::vector<std::string>& overrides = {}) {
  return loadSceneFile(std::string(FIBERMPS_SCENES_DIR) + "/hydrostatic.json", overrides);
}

TEST(Stability, AnAbsurdTimeStepIsRefusedAndNothingMoves) {
  LoadedScene scene = hydrostatic();
  ASSERT_TRUE(scene.ok());
  const std::unique_ptr<FluidSolver> solver = makeFluidSolver(scene);
  ParticleSet& p = scene.geometry.particles;
  const std::vector<Vec2> before = p.position;
  for (const double dt : {10.0, 0.0, -1e-3, std::nan("")}) {
    const StepOutcome outcome = solver->step(dt);
    EXPECT_FALSE(outcome.ok) << "dt = " << dt;
    EXPECT_NE(outcome.message.find("refused, nothing moved"), std::string::npos) << outcome.message;
  }
  EXPECT_NE(solver->step(10.0).message.find("gravity"), std::string::npos) << "names the limit it broke";
  EXPECT_EQ(p.position, before);
  EXPECT_EQ(solver->stepCount(), 0);
  // The step the policy chooses is taken.
  EXPECT_TRUE(solver->step(chooseTimeStep(p, solver->kernel(), scene.scene.solver).dt).ok);
}

TEST(Stability, ATankAtRestWithAnAbsurdDtMaxIsHeldByTheGravityLimit) {
  LoadedScene scene = hydrostatic({"time.dt_max=1", "time.end=100"});
  ASSERT_TRUE(scene.ok());
  const SolverSettings& settings = scene.scene.solver;
  const std::unique_ptr<FluidSolver> solver = makeFluidSolver(scene);
  ParticleSet& p = scene.geometry.particles;
  const double l0 = scene.scene.spacing, g = settings.gravity.norm();
  ASSERT_EQ(settings.time.dtMax, 1.0);
  const TimeStepChoice first = chooseTimeStep(p, solver->kernel(), settings);
  EXPECT_STREQ(first.limitedBy, "gravity");
  EXPECT_NEAR(first.dt, 0.25 * settings.time.courant * std::sqrt(l0 / g), 1e-15);
  const std::size_t fluid = p.count(ParticleKind::Fluid);
  double maxDt = 0.0;
  for (int s = 0; s < 1000; ++s) {
    const TimeStepChoice choice = chooseTimeStep(p, solver->kernel(), settings);
    maxDt = std::max(maxDt, choice.dt);
    const StepOutcome outcome = solver->step(choice.dt);
    ASSERT_TRUE(outcome.ok) << outcome.message;
  }
  EXPECT_LE(maxDt, first.dt * (1 + 1e-12));
  EXPECT_EQ(p.count(ParticleKind::Fluid), fluid);
  EXPECT_LT(solver->stats().maxPndDeviation, 0.5);
  // Still a tank at rest: no particle moves faster than a fall of 10 l0 would give.
  EXPECT_LT(maxMovableSpeed(p), std::sqrt(2.0 * g * 10.0 * l0));
}

// The runner lands steps exactly on frame times without ever asking the fluid step for
// more than its stable dt (which the step refuses). Seed 5 of the T-bifurcation came within
// 0.1 % short of the frame at 0.015 s; stretching that step to the frame put it 0.04 %
// above the Courant limit and stopped the run with exit 3 (1 of 25 ensemble runs). The
// Courant number that run had is pinned, so the case stays the one that failed.
TEST(Stability, LandingOnAFrameNeverExceedsTheStableStep) {
  std::filesystem::path dir;
  const RunSummary s = testing::runSceneFile(testing::sceneFile("t_bifurcation.json"),
                                             {"seed=5", "time.end=0.016", "time.courant=0.2"}, dir);
  std::filesystem::remove_all(dir);
  ASSERT_EQ(s.status, "ok") << s.message;
  EXPECT_EQ(s.simulatedTime, 0.016);
  EXPECT_EQ(s.framesWritten, 5);  // 0, 0.005, 0.01, 0.015, 0.016
}

// bench_stability, dt_max lifted to the end time so that Courant sets the step: the dam
// break to 0.5 s is stable up to 0.594 (unstable at 0.6), the T-bifurcation's inflow to
// 0.02 s up to 0.988 (unstable at 0.994). Asserted here at Courant 0.3 (about half of the
// first) and 0.4 (about 40 % of the second, measured with the Laplacian viscous term: the
// whole fill is less stable than its inflow; it runs at 0.5 with the scene's pair term,
// scenes/README.md, `t_bifurcation.json`).
struct CourantCase {
  const char* scene;
  const char* end;
  double courant;
  double maxPndDeviation;  // bound; measured 0.50 and 0.54 at these Courant numbers
};

class CourantMargin : public ::testing::TestWithParam<CourantCase> {};

TEST_P(CourantMargin, StableAtAboutHalfTheBisectedLimit) {
  const CourantCase c = GetParam();
  std::filesystem::path dir;
  const RunSummary s = testing::runSceneFile(testing::sceneFile(c.scene),
                                             {std::string("time.end=") + c.end, std::string("time.dt_max=") + c.end,
                                              "time.courant=" + std::to_string(c.courant),
                                              std::string("output.every=") + c.end},
                                             dir);
  std::filesystem::remove_all(dir);
  ASSERT_EQ(s.status, "ok") << s.message;
  std::printf("%s at Courant %.2f: %ld steps, max |n - n0| / n0 %.3f\n", c.scene, c.courant, s.steps,
              s.maxPndDeviation);
  EXPECT_LT(s.maxPndDeviation, c.maxPndDeviation);
}

INSTANTIATE_TEST_SUITE_P(Scenes, CourantMargin,
                         ::testing::Values(CourantCase{"dam_break.json", "0.5", 0.3, 0.8},
                                           CourantCase{"t_bifurcation.json", "0.02", 0.4, 0.9}),
                         [](const ::testing::TestParamInfo<CourantCase>& info) {
                           const std::string scene = info.param.scene;
                           return scene.substr(0, scene.find('.'));
                         });

}  // namespace
}  // namespace fibermps
