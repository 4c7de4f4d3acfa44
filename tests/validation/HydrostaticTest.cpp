// Hydrostatic tank at rest (scenes/hydrostatic.json): after settling, the pressure is
// rho g depth, the surface stays where it is and no particle is lost.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "app/Simulation.h"
#include "mps/FluidSolver.h"
#include "mps/TimeStep.h"
#include "scene/SceneLoader.h"

namespace fibermps {
namespace {

// Mean height of the free-surface fluid particles in the upper half of the fluid.
double surfaceHeight(const ParticleSet& p, double midHeight) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == ParticleKind::Fluid && p.freeSurface[i] && p.position[i].y() > midHeight) {
      sum += p.position[i].y();
      ++count;
    }
  return count ? sum / count : 0.0;
}

TEST(Hydrostatic, PressureIsRhoGDepthAndSurfaceStays) {
  LoadedScene scene = loadSceneFile(std::string(FIBERMPS_SCENES_DIR) + "/hydrostatic.json");
  ASSERT_TRUE(scene.ok());
  ParticleSet& p = scene.geometry.particles;
  const SolverSettings& settings = scene.scene.solver;
  const double l0 = scene.scene.spacing, rho = settings.fluid.density, g = -settings.gravity.y();
  const double H = 0.15;  // fluid block height in the scene; the bottom wall surface is y = 0
  const std::size_t fluidCount = p.count(ParticleKind::Fluid);
  const std::unique_ptr<FluidSolver> fluid = makeFluidSolver(scene);
  FluidSolver& solver = *fluid;

  // 500 steps to settle (the initial square lattice rearranges), then 5000 measured.
  const int settle = 500, steps = settle + 5000, averaged = 200;
  std::vector<double> meanPressure(p.size(), 0.0);  // indexed by particle id
  double surfaceAtSettle = 0.0;
  for (int s = 1; s <= steps; ++s) {
    const StepOutcome outcome = solver.step(chooseTimeStep(p, solver.kernel(), settings).dt);
    ASSERT_TRUE(outcome.ok) << outcome.message;
    if (s == settle) surfaceAtSettle = surfaceHeight(p, H / 2);
    if (s > steps - averaged)
      for (std::size_t i = 0; i < p.size(); ++i) meanPressure[p.id[i]] += p.pressure[i] / averaged;
  }
  const double surface = surfaceHeight(p, H / 2);
  // The free surface lies half a spacing above the centres of the top particles.
  const double level = surface + 0.5 * l0;
  EXPECT_EQ(p.count(ParticleKind::Fluid), fluidCount);
  EXPECT_LT(std::abs(surface - surfaceAtSettle), 0.01 * H) << "surface drift over 5000 steps";
  // The settled packing is looser than the square lattice it starts from: the level
  // rises by about 1 % of H while settling. 2 % bounds that; drift after it is 1 %.
  EXPECT_LT(std::abs(level - H), 0.02 * H) << "surface level " << level;

  // Bottom row: the lowest fluid particles, against rho g (their depth).
  double bottomY = 1e9;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == ParticleKind::Fluid) bottomY = std::min(bottomY, p.position[i].y());
  double bottomSum = 0.0, bottomExact = 0.0, worstInterior = 0.0;
  int bottomCount = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::Fluid) continue;
    const double depth = level - p.position[i].y();
    const double exact = rho * g * depth;
    if (p.position[i].y() < bottomY + 0.5 * l0) {
      bottomSum += meanPressure[p.id[i]];
      bottomExact += exact;
      ++bottomCount;
    }
    if (!p.freeSurface[i]) worstInterior = std::max(worstInterior, std::abs(meanPressure[p.id[i]] - exact));
  }
  ASSERT_GT(bottomCount, 0);
  const double bottomError = std::abs(bottomSum - bottomExact) / bottomCount / (rho * g * H);
  std::printf("hydrostatic: bottom-row pressure error %.2f %% of rho g H, worst interior %.2f %%, "
              "surface drift %.3f %% of H, level error %.3f %% of H\n",
              100 * bottomError, 100 * worstInterior / (rho * g * H),
              100 * std::abs(surface - surfaceAtSettle) / H, 100 * std::abs(level - H) / H);
  EXPECT_LT(bottomError, 0.03);
  EXPECT_LT(worstInterior, 0.20 * rho * g * H);
}

// Step by step, not a window: the bottom row's mean pressure after every step from 1 s to
// 5 s against rho g depth (the depth from the level of that moment). Every step, because
// the error alternates from one step to the next: samples every 0.02 s (20 steps) see one
// phase only. With the minimum-pressure gradient the tank's pressure swings between
// nothing and two to three times rho g depth; the shipped scene uses the corrected one.
TEST(Hydrostatic, BottomPressureHoldsStepByStep) {
  LoadedScene scene = loadSceneFile(std::string(FIBERMPS_SCENES_DIR) + "/hydrostatic.json");
  ASSERT_TRUE(scene.ok());
  ASSERT_EQ(scene.scene.solver.pressure.gradient, PressureGradient::Corrected);
  ParticleSet& p = scene.geometry.particles;
  const SolverSettings& settings = scene.scene.solver;
  const double l0 = scene.scene.spacing, rho = settings.fluid.density, g = -settings.gravity.y();
  const double H = 0.15;
  const std::unique_ptr<FluidSolver> fluid = makeFluidSolver(scene);
  std::vector<double> ratios;
  double time = 0.0;
  while (time < 5.0 - 1e-9) {
    const double dt = std::min(chooseTimeStep(p, fluid->kernel(), settings).dt, 5.0 - time);
    const StepOutcome outcome = fluid->step(dt);
    ASSERT_TRUE(outcome.ok) << outcome.message;
    time += dt;
    if (time < 1.0 - 1e-9) continue;
    const double level = surfaceHeight(p, H / 2) + 0.5 * l0;
    double bottomY = 1e9;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == ParticleKind::Fluid) bottomY = std::min(bottomY, p.position[i].y());
    double sum = 0.0, exact = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == ParticleKind::Fluid && p.position[i].y() < bottomY + 0.5 * l0) {
        sum += p.pressure[i];
        exact += rho * g * (level - p.position[i].y());
      }
    ratios.push_back(sum / exact);
  }
  ASSERT_GT(ratios.size(), 3000u);
  const double mean = std::accumulate(ratios.begin(), ratios.end(), 0.0) / ratios.size();
  const auto share = [&](double tolerance) {
    return double(std::count_if(ratios.begin(), ratios.end(), [&](double r) { return std::abs(r - 1.0) < tolerance; })) /
           ratios.size();
  };
  double worst = 0.0;
  for (double r : ratios) worst = std::max(worst, std::abs(r - 1.0));
  std::printf("hydrostatic, step by step (%zu steps): bottom-row pressure within 5 %% of rho g depth in %.1f %%, "
              "within 3 %% in %.1f %%, mean %.3f, worst %.1f %%\n",
              ratios.size(), 100 * share(0.05), 100 * share(0.03), mean, 100 * worst);
  // The scene (corrected gradient, extrapolated surface, the surface test's asymmetry
  // guard): 100 % within 3 %, mean 1.003, worst 1.4-1.7 % with any of the four solvers.
  // Without the guard the worst is 4.3-6.6 %, by solver: over the 5000 steps a particle
  // below the top row is flagged surface (P = 0) about once a step, and 41 times deeper,
  // 8 of them in the bottom row. With P = 0 at the surface particles the mean is 0.988 (it
  // misses the head of half a spacing). Minimum gradient: 14 %, mean 1.021, worst 144 %.
  EXPECT_GT(share(0.03), 0.95);
  EXPECT_LT(std::abs(mean - 1.0), 0.01);
  EXPECT_LT(worst, 0.03);
}

// The long stress run (issue 6): 1e5 steps (100 s at dt 1e-3) of the same tank at
// l0 = 10 mm (300 fluid particles, so that it fits in the test budget, 90 s): no particle
// lost, no particle thrown out, the surface where it settled, the number density bounded.
// Not asserted, printed: the tank does not come to rest. Over the last 1000 steps the RMS
// particle speed is 0.027 m/s (2 % of sqrt(g H)) and the largest 0.15 m/s: particle-scale
// sloshing that the water's viscosity does not damp (scenes/README.md, "Known problems").
TEST(Hydrostatic, StaysPutFor100000Steps) {
  LoadedScene scene = loadSceneFile(std::string(FIBERMPS_SCENES_DIR) + "/hydrostatic.json",
                                    {"particles.spacing=0.01", "time.end=1000"});
  ASSERT_TRUE(scene.ok());
  ParticleSet& p = scene.geometry.particles;
  const SolverSettings& settings = scene.scene.solver;
  const double H = 0.15;
  const std::size_t fluidCount = p.count(ParticleKind::Fluid);
  const std::unique_ptr<FluidSolver> solver = makeFluidSolver(scene);
  // The surface sloshes by a quarter of a spacing from step to step, so the drift compares
  // means over 1000 steps: just after settling and at the end (the instant values at the
  // two ends differed by 0.7 % of H in one run and 1.6 % in another that differed from it
  // only by round-off).
  const int settle = 500, window = 1000, steps = 100000;
  double surfaceAtSettle = 0.0, surfaceAtEnd = 0.0, lateSpeed = 0.0, lateRms = 0.0, highest = 0.0;
  for (int s = 1; s <= steps; ++s) {
    const StepOutcome outcome = solver->step(chooseTimeStep(p, solver->kernel(), settings).dt);
    ASSERT_TRUE(outcome.ok) << outcome.message;
    if (s > settle && s <= settle + window) surfaceAtSettle += surfaceHeight(p, H / 2) / window;
    if (s > steps - window) surfaceAtEnd += surfaceHeight(p, H / 2) / window;
    if (s > steps - 1000) {
      lateSpeed = std::max(lateSpeed, maxMovableSpeed(p));
      double sum2 = 0.0;
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == ParticleKind::Fluid) sum2 += p.velocity[i].squaredNorm();
      lateRms = std::max(lateRms, std::sqrt(sum2 / fluidCount));
    }
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == ParticleKind::Fluid) highest = std::max(highest, p.position[i].y());
  const double drift = std::abs(surfaceAtEnd - surfaceAtSettle);
  std::printf("hydrostatic, 1e5 steps at l0 = 10 mm: surface drift %.3f %% of H (means over 1000 steps), "
              "highest particle %.4f m, "
              "max |n - n0|/n0 %.3f; over the last 1000 steps: max speed %.4f m/s, RMS speed %.4f m/s\n",
              100 * drift / H, highest, solver->stats().maxPndDeviation, lateSpeed, lateRms);
  EXPECT_EQ(p.count(ParticleKind::Fluid), fluidCount);
  EXPECT_LT(drift, 0.01 * H);
  EXPECT_LT(highest, H + 0.05) << "a particle thrown out of the surface";
  EXPECT_LT(solver->stats().maxPndDeviation, 0.5);
}

}  // namespace
}  // namespace fibermps
