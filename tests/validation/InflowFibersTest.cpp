// Fibers entering with the resin (scene/InflowFibers.h) on the straight path's inlet: they
// come at the scene's fraction of the inserted particles, with the orientation asked for,
// never overlapping, and join the rigid stage and the rigid viscous solve.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "app/Simulation.h"
#include "core/Segment.h"
#include "mps/TimeStep.h"
#include "support/RunScene.h"

namespace fibermps {
namespace {

nlohmann::json straightPathWithFibers(double fraction, const std::string& orientation) {
  std::ifstream in(testing::sceneFile("straight_path.json"));
  nlohmann::json j = nlohmann::json::parse(in);
  j["fibers"] = {{"density", 2540},
                 {"particles_per_fiber", 4},
                 {"inflow", {{"volume_fraction", fraction}, {"orientation", orientation}}}};
  j["pressure"] = {{"pnd_relaxation", 0.01}};
  j["analysis"] = nlohmann::json::object();
  return j;
}

struct InflowRun {
  long emitted = 0;
  std::size_t fibers = 0;
  double closest = 1e300;          // fiber axes, in diameters, over all steps
  std::vector<double> entryAngles;  // each fiber's angle on the step it appeared, rad
  bool rigidStage = false;
  long stepsWithLooseFibers = 0;  // steps whose viscous solve did not hold every fiber rigid
  std::string problem;
};

InflowRun runInflow(const nlohmann::json& scene, double until) {
  LoadedScene loaded = loadSceneText(scene.dump());
  InflowRun r;
  if (!loaded.ok()) {
    r.problem = loaded.errors.front().line();
    return r;
  }
  Simulation sim(loaded);
  const std::vector<std::string> stages = sim.stages();
  r.rigidStage = std::find(stages.begin(), stages.end(), "rigid") != stages.end();
  const FiberSet& fibers = sim.fibers();
  const double l0 = loaded.scene.spacing;
  double time = 0.0;
  while (time < until) {
    const double dt = chooseTimeStep(loaded.geometry.particles, sim.fluid().kernel(), loaded.scene.solver).dt;
    const std::size_t before = fibers.size();
    const StepOutcome out = sim.step(dt);
    if (!out.ok) {
      r.problem = out.message;
      return r;
    }
    time += dt;
    if (sim.fluid().stats().rigidFibersLastStep != before) ++r.stepsWithLooseFibers;
    for (std::size_t f = before; f < fibers.size(); ++f) r.entryAngles.push_back(fibers.fibers[f].angle);
    for (std::size_t f = 0; f < fibers.size(); ++f)
      for (std::size_t g = f + 1; g < fibers.size(); ++g) {
        const Fiber &a = fibers.fibers[f], &b = fibers.fibers[g];
        const double d = segmentSegmentDistance(a.centre + fibers.offset(a, 0), a.centre + fibers.offset(a, a.count - 1),
                                                b.centre + fibers.offset(b, 0), b.centre + fibers.offset(b, b.count - 1));
        r.closest = std::min(r.closest, d / l0);
      }
  }
  r.emitted = sim.fluid().emitter()->emitted();
  r.fibers = fibers.size();
  return r;
}

}  // namespace

TEST(InflowFibers, EnterAtTheirFractionAlongTheFlowAndApart) {
  const InflowRun r = runInflow(straightPathWithFibers(0.1, "flow"), 0.03);
  ASSERT_TRUE(r.problem.empty()) << r.problem;
  EXPECT_TRUE(r.rigidStage);
  // Fibers that enter later are rigid in the implicit viscous solve too (they were not,
  // when the solver took its fibers only while the set was still empty).
  EXPECT_EQ(r.stepsWithLooseFibers, 0);
  std::printf("inflow fibers: %zu fibers of 4 in %ld inserted particles (%.2f %%), closest %.3f diameters\n",
              r.fibers, r.emitted, 400.0 * r.fibers / r.emitted, r.closest);
  // 10 % of the inserted particles, to within the one fiber the last column may owe.
  EXPECT_NEAR(4.0 * r.fibers, 0.1 * r.emitted, 4.0);
  EXPECT_GT(r.fibers, 20u);
  ASSERT_EQ(r.entryAngles.size(), r.fibers);
  for (double a : r.entryAngles) EXPECT_NEAR(a, M_PI / 2, 1e-12) << "along the inflow, +y";
  EXPECT_GE(r.closest, 0.98);
}

TEST(InflowFibers, RandomOrientationSpreadsTheEntryAngles) {
  const InflowRun r = runInflow(straightPathWithFibers(0.1, "random"), 0.02);
  ASSERT_TRUE(r.problem.empty()) << r.problem;
  ASSERT_GT(r.entryAngles.size(), 10u);
  double c = 0, s = 0;  // the mean of exp(2 i phi): 1 when aligned, ~0 when random
  for (double a : r.entryAngles) {
    c += std::cos(2 * a) / r.entryAngles.size();
    s += std::sin(2 * a) / r.entryAngles.size();
  }
  EXPECT_LT(std::hypot(c, s), 0.6);
  EXPECT_GE(r.closest, 0.98);
}

TEST(InflowFibers, NeedAnInflow) {
  nlohmann::json j = straightPathWithFibers(0.1, "flow");
  j.erase("inflow");
  const InflowRun r = runInflow(j, 0.0);
  EXPECT_NE(r.problem.find("fibers.inflow"), std::string::npos) << r.problem;
  EXPECT_NE(r.problem.find("no \"inflow\" section"), std::string::npos) << r.problem;
}

}  // namespace fibermps
