// The T-bifurcation mold fill (scenes/t_bifurcation.json), its first 0.045 s: the resin
// with its fibers crosses the 15 mm inlet and the junction, and its front reaches the
// bottom wall near the paper's 0.04 s (section 4.2). The whole fill and the 12 areas'
// histograms are a benchmark (tests/bench/TBifurcationBench.cpp).
//
// The bound is the 15 %. The issue sets it for the median of 25 runs (-12.2 %,
// bench_t_bifurcation --areas); seed 1, the one run here, arrives at 0.0351 s (-12.2 %).
// It was 20 % while seed 1 arrived at 0.0344 s (-14 %), too close to 15 % for a bound
// that rounding must not cross; since the pressure stopped turning fibers seeds 1-4
// arrive at 0.0351, 0.0358, 0.0360, 0.0355 s (before: 0.0344, 0.0351, 0.0363, 0.0354 s).
// The front runs ahead of the paper's because the resin behind it is short of particles
// over its last few millimetres (a known defect: those particles count as free surface,
// so no pressure pulls them together).
#include <gtest/gtest.h>

#include <filesystem>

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

}  // namespace fibermps
