#pragma once
// Orientation statistics by region (paper 4.1 Table 1, 4.3 Fig. 12-13): a region is one
// or more named rectangles; a fiber counts in it when its centre lies in one of them.
// For each region and sample time: the histogram of the angle from x in 10 degree bins
// over [0, 180), the tensor a_ij and the count, written as one CSV (orientation.csv).
#include <string>
#include <vector>

#include "analysis/OrientationStats.h"
#include "core/FiberSet.h"

namespace fibermps {

struct OrientationRegion {
  std::string name;
  std::vector<std::pair<Vec2, Vec2>> boxes;  // [lo, hi] each
  bool contains(const Vec2& p) const;
};

struct RegionSample {
  double time = 0.0;
  std::string region;
  OrientationStats stats;
};

// One sample per region of the fibers now.
std::vector<RegionSample> sampleRegions(const FiberSet& fibers, const std::vector<OrientationRegion>& regions,
                                        double time);
// time, region, fibers, a11, a12, a22, then the fraction of fibers in each bin (bin_0_10, ...).
std::string regionSamplesCsv(const std::vector<RegionSample>& samples);

}  // namespace fibermps
