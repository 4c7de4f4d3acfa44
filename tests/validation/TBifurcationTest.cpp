// The T-bifurcation mold fill (scenes/t_bifurcation.json), its first 0.045 s: the resin
// with its fibers crosses the 15 mm inlet and the junction, and its front reaches the
// bottom wall within 15 % of the paper's 0.04 s (section 4.2). The whole fill (full at
// about 0.19 s, 18 minutes) and the 12 areas' histograms are a benchmark, see the notes.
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
