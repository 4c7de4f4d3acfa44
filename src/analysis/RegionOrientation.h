#pragma once
// Orientation statistics by region (paper 4.1 Table 1, 4.3 Fig. 12-13): a region is one
// or more named rectangles; a fiber counts in it when its centre lies in one of them.
// For each region and sample time: the histogram of the angle from x in 10 degree bins
// over [0, 180), the tensor a_ij and the count, written as one CSV (orientation.csv).
#include <string>
#include <vector>

#include "analysis/OrientationStats.h"
#include "core/FiberSet.h"
#include "core/StateStream.h"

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

// Samples taken so far, for checkpoints.
void saveSamples(StateWriter& out, const std::vector<RegionSample>& samples);
void loadSamples(StateReader& in, std::vector<RegionSample>& samples);

// One sample per region of the fibers now.
std::vector<RegionSample> sampleRegions(const FiberSet& fibers, const std::vector<OrientationRegion>& regions,
                                        double time);
// time, region, fibers, a11, a12, a22, then the fraction of fibers in each bin (bin_0_10, ...).
std::string regionSamplesCsv(const std::vector<RegionSample>& samples);
// Reads what regionSamplesCsv wrote (counts recovered from the fractions); false with a
// one-line reason when the text is not such a CSV.
bool parseRegionSamplesCsv(const std::string& text, std::vector<RegionSample>& samples, std::string& problem);
// Merges runs of one scene: the k-th sample of each region across runs becomes one
// (counts summed, tensor weighted by fibers, time the mean of the runs' times).
std::vector<RegionSample> mergeRuns(const std::vector<std::vector<RegionSample>>& runs);

}  // namespace fibermps
