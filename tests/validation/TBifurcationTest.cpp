// The T-bifurcation mold fill (scenes/t_bifurcation.json), its first 0.045 s: the resin
// with its fibers crosses the 15 mm inlet and the junction, and its front reaches the
// bottom wall near the paper's 0.04 s (section 4.2). The whole fill and the 12 areas'
// histograms are a benchmark (tests/bench/TBifurcationBench.cpp).
//
// The bound is the 15 %. The median of 25 runs arrives at 0.0376 s (-6.1 %,
// bench_t_bifurcation --areas), seed 1, the one run here, at 0.0380 s (-5.0 %); with the
// Laplacian viscous term in place of the scene's pair term, at Courant 0.4, at 0.0362 and
// 0.0359 s.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/FrontDensity.h"
#include "support/RunScene.h"

namespace fibermps {

TEST(TBifurcation, FrontReachesTheBottomWallNearThePapersTime) {
  std::filesystem::path dir;
  const RunSummary s = testing::runSceneFile(testing::sceneFile("t_bifurcation.json"), {"time.end=0.045"}, dir);
  ASSERT_EQ(s.status, "ok") << s.message;
  double frontAtBottom = -1.0;
  for (const auto& [name, t] : s.fillEvents)
    if (name == "front_at_bottom") frontAtBottom = t;
  std::printf("t-bifurcation: front at the bottom wall at %.4f s (paper 0.04 s), %zu fibers, %ld steps\n",
              frontAtBottom, s.fibers, s.steps);
  EXPECT_NEAR(frontAtBottom, 0.04, 0.15 * 0.04);
  EXPECT_LT(s.fullAt, 0.0);  // far from full yet
  EXPECT_GT(s.fibers, 20u);
}

// The resin 1-4 mm behind the front, counted as the front crosses x = 8, 10, 12 and 14 mm
// of the inlet (support/FrontDensity.h), against issue 28's bound: within 5 % of dense
// resin. Seed 1 with the scene's pair term at Courant 0.5: 100.0, 97.9, 97.5 and 97.1 %
// (seeds 2-6: worst marks 96.2-97.9 %); at Courant 0.4 the last mark read 94.2 %, and with
// the Laplacian 94.6 % (both fail it).
TEST(TBifurcation, ResinBehindTheFrontIsDense) {
  LoadedScene scene = loadSceneFile(testing::sceneFile("t_bifurcation.json"), {"time.end=0.04"});
  ASSERT_TRUE(scene.ok());
  const std::vector<double> marks = {8e-3, 10e-3, 12e-3, 14e-3};
  const testing::FrontRun run = testing::frontDensityAtMarks(scene, {-2.5e-3, 2.5e-3, 15e-3}, marks, 0.04);
  ASSERT_TRUE(run.problem.empty()) << run.problem;
  for (const testing::FrontSample& s : run.samples) {
    const testing::FrontDensity& d = s.density;
    std::printf("t-bifurcation: front at %.2f mm (t = %.4f s): %ld particles 1-4 mm behind it, dense %ld (%.1f %%)\n",
                1e3 * d.front, s.time, d.counted, d.dense, 100 * d.ratio());
    EXPECT_NEAR(d.ratio(), 1.0, 0.05) << "front at " << d.front;
  }
  EXPECT_EQ(run.samples.size(), marks.size()) << "the front did not reach x = 14 mm by 0.04 s";
}

}  // namespace fibermps
