// The orientation model riding on an MPS flow (issue 7): in the Couette scene's simple
// shear the model's mean a_ij over the middle of the gap follows the same distribution
// advanced with the exact gradient, the frames carry its fields, fit-ci reads the run,
// and a scene that does not ask for the model runs neither of its stages.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "analysis/OrientationDistribution.h"
#include "support/Cli.h"
#include "support/RunScene.h"

namespace fibermps {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kShearRate = 200.0;  // plates at +-0.5 m/s, 5 mm apart

std::vector<std::string> shearWithModel() {
  return {"geometry.walls.0.velocity=[-0.5,0]", "geometry.walls.1.velocity=[0.5,0]",
          "time.end=0.02", "output.every=0.01", "analysis.probes=[]",
          R"(analysis.regions=[{"name":"middle","box":[[0,1.5e-3],[5e-3,3.5e-3]]}])",
          "analysis.orientation_at=[0.005,0.01,0.015,0.02]",
          R"(analysis.orientation_model={"aspect_ratio":4,"interaction":[0,0.01],"initial":"aligned","angle_deg":90})",
          R"(output.fields=["velocity","shear_rate","vorticity","a11","a12","orientation_angle"])"};
}

bool has(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

TEST(OrientationModel, FollowsTheExactSolutionInTheCouetteShear) {
  std::filesystem::path dir;
  const RunSummary summary = testing::runSceneFile(testing::sceneFile("couette.json"), shearWithModel(), dir);
  ASSERT_EQ(summary.status, "ok") << summary.message;
  EXPECT_TRUE(has(summary.stages, "velocity gradient"));
  EXPECT_TRUE(has(summary.stages, "orientation model"));

  std::ifstream in(dir / "orientation.csv");
  std::stringstream text;
  text << in.rdbuf();
  std::vector<RegionSample> samples;
  std::string problem;
  ASSERT_TRUE(parseRegionSamplesCsv(text.str(), samples, problem)) << problem;
  ASSERT_EQ(samples.size(), 4u);  // the four requested times

  // The same distributions advanced with the exact gradient of the plates' shear.
  Mat2 L;
  L << 0.0, kShearRate, 0.0, 0.0;
  const double lambda = shapeFactor(4.0);
  OrientationGrid grid(60);
  std::vector<double> ideal[2] = {std::vector<double>(60), std::vector<double>(60)}, scratch(grid.scratchSize());
  for (auto& p : ideal) grid.aligned(kPi / 2, p.data());
  double t = 0.0;
  for (const RegionSample& s : samples) {
    ASSERT_EQ(s.model.size(), 2u);
    EXPECT_GT(s.modelParticles, 100);
    for (int c = 0; c < 2; ++c) {
      const double diffusion = (c == 0 ? 0.0 : 0.01) * kShearRate;
      for (double left = s.time - t; left > 1e-12;) {
        const double h = std::min(left, 1e-5);
        grid.advance(ideal[c].data(), jefferyRate(L, lambda), diffusion, h, scratch.data());
        left -= h;
      }
      const PlanarTensor exact = grid.tensor(ideal[c].data());
      // The MPS gradient of the Couette flow is within a few percent of the plates' rate,
      // and the flow starts from rest: 0.03 in a_ij. Turning the wrong way flips a12.
      EXPECT_NEAR(s.model[c].a11, exact.a11, 0.03) << "t " << s.time << " C_I " << s.model[c].interaction;
      EXPECT_NEAR(s.model[c].a12, exact.a12, 0.03) << "t " << s.time << " C_I " << s.model[c].interaction;
    }
    t = s.time;
  }
  // By the end (strain 4) the fibers have turned well away from the start, and rotary
  // diffusion has spread them.
  EXPECT_GT(samples.back().model[0].a11, 0.7);
  EXPECT_GT(std::abs(samples.back().model[0].a11 - samples.back().model[1].a11), 0.01);  // 0.015

  // The frames carry the fields asked for (the first frame too, before any step).
  for (const char* frame : {"frame_000000.vtp", "frame_000002.vtp"}) {
    const std::string text = testing::readFile(dir / "frames" / frame);
    for (const char* field : {"shear_rate", "vorticity", "a11", "a12", "orientation_angle"})
      EXPECT_NE(text.find(std::string("Name=\"") + field + "\""), std::string::npos) << frame << " lacks " << field;
  }

  // fit-ci reads the run: the region has no fibers, so it reports that.
  const std::filesystem::path log = dir / "fit.log";
  EXPECT_EQ(testing::runCli("fit-ci " + dir.string(), log), 0) << testing::readFile(log);
  EXPECT_NE(testing::readFile(log).find("no fibers"), std::string::npos) << testing::readFile(log);
  EXPECT_TRUE(std::filesystem::exists(dir / "fit_ci.svg"));
  std::filesystem::remove_all(dir);
}

TEST(OrientationModel, ASceneWithoutItPaysNothing) {
  std::filesystem::path dir;
  const RunSummary summary =
      testing::runSceneFile(testing::sceneFile("couette.json"), {"time.end=0.001", "output.every=0.001", "analysis.probes=[]"}, dir);
  ASSERT_EQ(summary.status, "ok") << summary.message;
  EXPECT_FALSE(has(summary.stages, "velocity gradient"));
  EXPECT_FALSE(has(summary.stages, "orientation model"));
  std::filesystem::remove_all(dir);
  // Asking for the shear rate alone costs the gradient but not the model.
  const RunSummary shear = testing::runSceneFile(
      testing::sceneFile("couette.json"),
      {"time.end=0.001", "output.every=0.001", "analysis.probes=[]", R"(output.fields=["velocity","shear_rate"])"}, dir);
  ASSERT_EQ(shear.status, "ok") << shear.message;
  EXPECT_TRUE(has(shear.stages, "velocity gradient"));
  EXPECT_FALSE(has(shear.stages, "orientation model"));
  std::filesystem::remove_all(dir);
}

TEST(OrientationModel, FieldsOfTheModelNeedTheModel) {
  const LoadedScene loaded =
      loadSceneFile(testing::sceneFile("couette.json"), {R"(output.fields=["a11"])"});
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.errors.front().line().find("output.fields"), std::string::npos) << loaded.errors.front().line();
  EXPECT_NE(loaded.errors.front().line().find("analysis.orientation_model"), std::string::npos);
  const LoadedScene noInflow =
      loadSceneFile(testing::sceneFile("couette.json"), {R"(output.fields=["relative_speed"])"});
  ASSERT_FALSE(noInflow.ok());
  EXPECT_NE(noInflow.errors.front().line().find("inflow"), std::string::npos);
  const LoadedScene noAspect =
      loadSceneFile(testing::sceneFile("couette.json"), {R"(analysis.orientation_model={"interaction":[0]})"});
  ASSERT_FALSE(noAspect.ok());
  EXPECT_NE(noAspect.errors.front().line().find("aspect_ratio"), std::string::npos) << noAspect.errors.front().line();
}

}  // namespace
}  // namespace fibermps
