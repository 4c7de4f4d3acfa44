// Table 1 in small (scenes/straight_path_vf40.json with the path cut to 30 mm and the
// statistics taken in 10 < x < 25 mm): fibers enter across the inlet leg (aligned with x)
// and, once the path is full, the skin layers (within 1 mm of a wall, where the shear turns
// fibers along it) are more aligned with the flow than the core (the middle 60 %, where the
// shear is weak), by more than 0.05 in a11 as the issue asks. The full-length runs and the
// ensembles against the paper (skin 0.957, core 0.791 at 40 %) are in the issue notes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "analysis/RegionOrientation.h"
#include "support/RunScene.h"

namespace fibermps {

TEST(SkinCore, SkinIsMoreAlignedThanCoreOnceTheShortPathIsFull) {
  const std::vector<std::string> shorter = {
      "geometry.walls.2.polyline=[[0,-4.5e-3],[0,-1e-3],[0,5e-3],[30e-3,5e-3],[30e-3,0],[6e-3,0],[5e-3,-1e-3],[5e-3,-4.5e-3]]",
      "analysis.regions.0.box=[[10e-3,0],[25e-3,1e-3]]", "analysis.regions.1.box=[[10e-3,1e-3],[25e-3,4e-3]]",
      "analysis.regions.2.box=[[10e-3,4e-3],[25e-3,5e-3]]"};
  std::filesystem::path dir;
  const RunSummary s = testing::runSceneFile(testing::sceneFile("straight_path_vf40.json"), shorter, dir);
  ASSERT_EQ(s.status, "ok") << s.message;
  ASSERT_GT(s.fullAt, 0.0) << "the path did not fill";
  std::ifstream in(dir / "orientation.csv");
  const std::string text{std::istreambuf_iterator<char>(in), {}};
  std::vector<RegionSample> samples;
  std::string problem;
  ASSERT_TRUE(parseRegionSamplesCsv(text, samples, problem)) << problem;
  ASSERT_EQ(samples.size(), 2u);
  const RegionSample& skin = samples[0].region == "skin" ? samples[0] : samples[1];
  const RegionSample& core = samples[0].region == "core" ? samples[0] : samples[1];
  std::printf("skin/core, 30 mm path at 40 %%, full at %.4f s: skin a11 %.3f (%ld fibers), core %.3f (%ld)\n",
              s.fullAt, skin.stats.a11, skin.stats.total, core.stats.a11, core.stats.total);
  EXPECT_GE(skin.stats.total, 15);
  EXPECT_GE(core.stats.total, 30);
  EXPECT_GT(skin.stats.a11, core.stats.a11 + 0.05);
}

}  // namespace fibermps
