#include <gtest/gtest.h>

#include <cmath>

#include "analysis/OrientationPlot.h"
#include "analysis/OrientationStats.h"
#include "analysis/RegionOrientation.h"

namespace fibermps {

TEST(OrientationStats, AlignedAndRandomTensors) {
  const OrientationStats aligned = orientationStats({0.0, M_PI, -M_PI, 2 * M_PI});
  EXPECT_NEAR(aligned.a11, 1.0, 1e-12);
  EXPECT_NEAR(aligned.a22, 0.0, 1e-12);
  EXPECT_EQ(aligned.counts[0], 4);  // 180 and 360 degrees are 0 degrees for a fiber

  std::vector<double> uniform;
  for (int k = 0; k < 180; ++k) uniform.push_back((k + 0.5) * M_PI / 180);
  const OrientationStats random = orientationStats(uniform);
  EXPECT_NEAR(random.a11, 0.5, 1e-12);
  EXPECT_NEAR(random.a12, 0.0, 1e-12);
  ASSERT_EQ(random.counts.size(), 18u);
  for (long c : random.counts) EXPECT_EQ(c, 10);
  EXPECT_NEAR(random.fraction(5), 1.0 / 18, 1e-12);
}

TEST(OrientationStats, BinsAndTensorOfKnownAngles) {
  const double d = M_PI / 180;
  const OrientationStats s = orientationStats({45 * d, 95 * d, -30 * d});  // -30 is 150
  EXPECT_EQ(s.counts[4], 1);
  EXPECT_EQ(s.counts[9], 1);
  EXPECT_EQ(s.counts[15], 1);
  const double a11 = (std::pow(std::cos(45 * d), 2) + std::pow(std::cos(95 * d), 2) +
                      std::pow(std::cos(30 * d), 2)) / 3;
  EXPECT_NEAR(s.a11, a11, 1e-12);
  EXPECT_NEAR(s.a11 + s.a22, 1.0, 1e-12);
}

TEST(OrientationStats, AlignmentDirectionAndPeakOfASpreadAroundSixtyDegrees) {
  const double d = M_PI / 180;
  const OrientationStats s = orientationStats({51 * d, 63 * d, 64 * d, 76 * d});  // symmetric about 63.5
  // In axes along 63.5 degrees the tensor is diagonal, its larger entry <cos^2 (phi - 63.5)>.
  double c = 0;
  for (double phi : {51.0, 63.0, 64.0, 76.0}) c += std::pow(std::cos((phi - 63.5) * d), 2) / 4;
  EXPECT_NEAR(s.principalAngleDegrees(), 63.5, 1e-9);
  EXPECT_NEAR(s.alignment(), c, 1e-12);
  EXPECT_DOUBLE_EQ(s.peakDegrees(), 65.0);  // 63 and 64 share the bin 60-70
  const OrientationStats random = orientationStats({0, 45 * d, 90 * d, 135 * d});
  EXPECT_NEAR(random.alignment(), 0.5, 1e-12);
  EXPECT_NEAR(orientationStats({170 * d, 10 * d}).principalAngleDegrees(), 0.0, 1e-9);  // or 180: the same axis
}

TEST(OrientationStats, MergeWeightsByCount) {
  const OrientationStats x = orientationStats({0, 0, 0});
  const OrientationStats y = orientationStats({M_PI / 2});
  const OrientationStats m = mergeOrientationStats({x, y});
  EXPECT_EQ(m.total, 4);
  EXPECT_NEAR(m.a11, 0.75, 1e-12);
  EXPECT_EQ(m.counts[0], 3);
  EXPECT_EQ(m.counts[9], 1);
}

}  // namespace fibermps

namespace fibermps {

// A fiber counts in a region when its centre lies in one of the region's rectangles.
TEST(RegionOrientation, FibersCountWhereTheirCentresAreAndTheCsvHasOneRowPerRegion) {
  FiberSet set;
  set.spacing = 1.0;
  const auto fiber = [](double x, double y, double degrees) {
    Fiber f;
    f.count = 4;
    f.centre = Vec2(x, y);
    f.angle = degrees * M_PI / 180.0;
    return f;
  };
  set.fibers = {fiber(1, 0.5, 0), fiber(2, 0.5, 180), fiber(1, 4.5, 5), fiber(1, 2.5, 90), fiber(9, 2.5, 45)};
  const std::vector<OrientationRegion> regions = {
      {"skin", {{Vec2(0, 0), Vec2(5, 1)}, {Vec2(0, 4), Vec2(5, 5)}}},
      {"core", {{Vec2(0, 1), Vec2(5, 4)}}}};
  const std::vector<RegionSample> s = sampleRegions(set, regions, 0.25);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].stats.total, 3);  // the fiber at x = 9 is in neither
  EXPECT_EQ(s[0].stats.counts[0], 3);  // 0, 180 (= 0) and 5 degrees
  EXPECT_NEAR(s[0].stats.a11, (2 + std::pow(std::cos(5 * M_PI / 180), 2)) / 3, 1e-12);
  EXPECT_EQ(s[1].stats.total, 1);
  EXPECT_EQ(s[1].stats.counts[9], 1);
  EXPECT_NEAR(s[1].stats.a22, 1.0, 1e-12);
  const std::string csv = regionSamplesCsv(s);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "time,region,fibers,a11,a12,a22,bin_0_10,bin_10_20,bin_20_30,bin_30_40,bin_40_50,bin_50_60,"
            "bin_60_70,bin_70_80,bin_80_90,bin_90_100,bin_100_110,bin_110_120,bin_120_130,bin_130_140,"
            "bin_140_150,bin_150_160,bin_160_170,bin_170_180");
  EXPECT_NE(csv.find("\n0.25,core,1,0.000000,0.000000,1.000000,"), std::string::npos) << csv;
}

// One chart per region (its latest sample), one bar per bin, on one page.
TEST(OrientationPlot, OneChartPerRegionWithABarPerBin) {
  RegionSample early{0.1, "A", orientationStats({0.0}), 0, {}}, late{0.2, "A", orientationStats({0.0, 0.1, M_PI / 2}), 0, {}},
      other{0.2, "B", orientationStats({M_PI / 4}), 0, {}};
  const std::string svg = orientationHistogramsSvg({early, other, late}, "test");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find(">A</text>"), std::string::npos);
  EXPECT_NE(svg.find(">B</text>"), std::string::npos);
  EXPECT_NE(svg.find("t = 0.2 s, 3 fibers"), std::string::npos) << "A shows its latest sample";
  EXPECT_EQ(svg.find("t = 0.1 s"), std::string::npos);
  std::size_t bars = 0;
  for (std::size_t at = svg.find("fill=\"#4472c4\""); at != std::string::npos; at = svg.find("fill=\"#4472c4\"", at + 1)) ++bars;
  EXPECT_EQ(bars, 36u);
}

// A region without fibers says so instead of showing an a11 of 0.
TEST(OrientationPlot, AnEmptyRegionSaysNoFibers) {
  RegionSample empty{0.2, "K", orientationStats({}), 0, {}}, full{0.2, "A", orientationStats({0.0}), 0, {}};
  const std::string svg = orientationHistogramsSvg({empty, full}, "test");
  EXPECT_NE(svg.find("t = 0.2 s, no fibers"), std::string::npos) << svg;
  EXPECT_EQ(svg.find("0 fibers"), std::string::npos);
  EXPECT_NE(svg.find("t = 0.2 s, 1 fibers, a11 = 1.000"), std::string::npos);
}

}  // namespace fibermps
