// Reading C_I off the model's a11(C_I) against the fibers' a11 (issue 7, Fig. 11), and the
// model columns of the orientation CSV through a write, a read and a merge.
#include <gtest/gtest.h>

#include "analysis/InteractionFit.h"

namespace fibermps {
namespace {

RegionSample sample(const std::string& region, double fiberA11, long fibers, long particles,
                    const std::vector<std::pair<double, double>>& model) {
  RegionSample s;
  s.time = 0.1;
  s.region = region;
  s.stats.counts.assign(18, 0);
  s.stats.counts[0] = fibers;
  s.stats.total = fibers;
  s.stats.a11 = fiberA11;
  s.stats.a22 = 1 - fiberA11;
  s.modelParticles = particles;
  for (const auto& [ci, a11] : model) s.model.push_back({ci, a11, 0.01});
  return s;
}

TEST(InteractionFit, FindsWhereTheModelMeetsTheFibers) {
  const std::vector<std::pair<double, double>> curve = {{0.02, 0.80}, {0.0, 0.95}, {0.01, 0.90}};
  const std::vector<InteractionFit> fits = fitInteraction(
      {sample("core", 0.85, 40, 300, curve), sample("skin", 0.97, 20, 100, curve), sample("wall", 0.7, 5, 10, curve)});
  ASSERT_EQ(fits.size(), 3u);
  EXPECT_EQ(fits[0].bound, InteractionFit::Bound::Inside);
  EXPECT_NEAR(fits[0].fitted, 0.015, 1e-12);  // halfway between 0.90 at 0.01 and 0.80 at 0.02
  EXPECT_EQ(fits[0].interaction, (std::vector<double>{0.0, 0.01, 0.02}));
  EXPECT_EQ(fits[1].bound, InteractionFit::Bound::BelowRange);  // more aligned than even C_I = 0
  EXPECT_EQ(fits[2].bound, InteractionFit::Bound::AboveRange);
  EXPECT_EQ(fits[1].describe(), "C_I < 0");
  EXPECT_EQ(fits[2].describe(), "C_I > 0.02");
  EXPECT_NE(interactionFitSvg(fits, "test").find("<polyline"), std::string::npos);
}

TEST(InteractionFit, ModelColumnsSurviveTheCsvAndMergeByParticles) {
  const std::vector<RegionSample> a = {sample("core", 0.8, 10, 100, {{0.0, 0.9}, {0.01, 0.7}})};
  const std::vector<RegionSample> b = {sample("core", 0.6, 30, 300, {{0.0, 0.5}, {0.01, 0.5}})};
  std::vector<RegionSample> back;
  std::string problem;
  ASSERT_TRUE(parseRegionSamplesCsv(regionSamplesCsv(a), back, problem)) << problem;
  ASSERT_EQ(back.size(), 1u);
  ASSERT_EQ(back[0].model.size(), 2u);
  EXPECT_EQ(back[0].modelParticles, 100);
  EXPECT_DOUBLE_EQ(back[0].model[1].interaction, 0.01);
  EXPECT_DOUBLE_EQ(back[0].model[1].a11, 0.7);
  const std::vector<RegionSample> merged = mergeRuns({a, b});
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_EQ(merged[0].modelParticles, 400);
  EXPECT_NEAR(merged[0].model[0].a11, (100 * 0.9 + 300 * 0.5) / 400, 1e-12);
  EXPECT_NEAR(merged[0].stats.a11, (10 * 0.8 + 30 * 0.6) / 40, 1e-12);
  // A CSV without the model still reads (runs made before the model existed).
  RegionSample plain = a[0];
  plain.model.clear();
  ASSERT_TRUE(parseRegionSamplesCsv(regionSamplesCsv({plain}), back, problem)) << problem;
  EXPECT_TRUE(back[0].model.empty());
  EXPECT_TRUE(fitInteraction(back).empty());
}

}  // namespace
}  // namespace fibermps
