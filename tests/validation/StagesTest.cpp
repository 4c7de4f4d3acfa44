// A scene pays only for the stages it needs (issue 6): the stage list the summary
// reports, built from the scene, leaves out the Bullet world without fibers, the
// free-surface search in a closed periodic box, the emitter without inflow, the fiber
// clearance without fibers, the wall motion where every wall stands still and gravity
// where there is none.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "app/Simulation.h"
#include "support/RunScene.h"

namespace fibermps {
namespace {

std::vector<std::string> stagesOf(const std::string& scene) {
  LoadedScene loaded = loadSceneFile(testing::sceneFile(scene));
  EXPECT_TRUE(loaded.ok()) << scene;
  Simulation sim(loaded);
  return sim.stages();
}

bool has(const std::vector<std::string>& stages, const std::string& stage) {
  return std::find(stages.begin(), stages.end(), stage) != stages.end();
}

TEST(Stages, EachSceneRunsOnlyWhatItNeeds) {
  const auto dam = stagesOf("dam_break.json");        // free surface, gravity, no fibers, no inflow
  const auto couette = stagesOf("couette.json");      // closed periodic box, moving plates
  const auto fibers = stagesOf("two_fibers.json");    // fibers in a closed periodic box
  const auto mold = stagesOf("t_bifurcation.json");   // inflow with fibers, free surface
  for (const auto* s : {&dam, &couette, &fibers, &mold})
    for (const char* always : {"neighbour search", "predictor", "number density", "pressure assemble",
                               "pressure solve", "correction"})
      EXPECT_TRUE(has(*s, always)) << always;

  EXPECT_FALSE(has(dam, "rigid"));  // no Bullet world without fibers
  EXPECT_FALSE(has(dam, "fiber clearance"));
  EXPECT_FALSE(has(couette, "rigid"));
  EXPECT_TRUE(has(fibers, "rigid"));
  EXPECT_TRUE(has(fibers, "fiber clearance"));
  EXPECT_TRUE(has(mold, "rigid"));  // fibers to come from the inflow

  EXPECT_FALSE(has(couette, "free surface"));  // the fluid fills its closed periodic box
  EXPECT_FALSE(has(fibers, "free surface"));
  EXPECT_TRUE(has(dam, "free surface"));
  EXPECT_TRUE(has(mold, "free surface"));

  EXPECT_FALSE(has(dam, "inflow"));  // no emitter without inflow
  EXPECT_FALSE(has(couette, "inflow"));
  EXPECT_TRUE(has(mold, "inflow"));

  EXPECT_FALSE(has(dam, "moving walls"));
  EXPECT_TRUE(has(mold, "moving walls"));  // the inflow's piston

  EXPECT_TRUE(has(dam, "gravity"));  // gravity only where the scene has it
  EXPECT_FALSE(has(couette, "gravity"));
  EXPECT_FALSE(has(fibers, "gravity"));
  EXPECT_FALSE(has(mold, "gravity"));

  EXPECT_TRUE(has(mold, "shifting"));  // only where fluid.shifting asks for it
  EXPECT_FALSE(has(dam, "shifting"));
  EXPECT_FALSE(has(couette, "shifting"));
}

// The summary lists the stages that ran, with their times: gravity among them only when
// the scene has it.
TEST(Stages, TheSummaryTimesGravityOnlyWhenTheSceneHasIt) {
  std::filesystem::path withDir, withoutDir;
  const RunSummary with = testing::runSceneFile(testing::sceneFile("dam_break.json"), {"time.end=0.01"}, withDir);
  const RunSummary without = testing::runSceneFile(testing::sceneFile("dam_break.json"),
                                                   {"time.end=0.01", "gravity=[0,0]"}, withoutDir);
  std::filesystem::remove_all(withDir);
  std::filesystem::remove_all(withoutDir);
  ASSERT_EQ(with.status, "ok") << with.message;
  ASSERT_EQ(without.status, "ok") << without.message;
  const auto timed = [](const RunSummary& s, const std::string& stage) {
    for (const auto& [name, seconds] : s.stageSeconds)
      if (name == stage) return true;
    return false;
  };
  EXPECT_TRUE(has(with.stages, "gravity"));
  EXPECT_TRUE(timed(with, "gravity"));
  EXPECT_FALSE(has(without.stages, "gravity"));
  EXPECT_FALSE(timed(without, "gravity"));
}

}  // namespace
}  // namespace fibermps
