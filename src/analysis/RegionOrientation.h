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

// The continuum model's mean tensor over the fluid particles of a region, for one C_I.
struct ModelTensor {
  double interaction = 0.0;  // C_I
  double a11 = 0.5, a12 = 0.0;
};

struct RegionSample {
  double time = 0.0;
  std::string region;
  OrientationStats stats;
  // Only with an orientation model (analysis/OrientationModel.h): one per C_I.
  long modelParticles = 0;
  std::vector<ModelTensor> model;
};

// Samples taken so far, for checkpoints.
void saveSamples(StateWriter& out, const std::vector<RegionSample>& samples);
void loadSamples(StateReader& in, std::vector<RegionSample>& samples);

// One sample per region of the fibers now.
std::vector<RegionSample> sampleRegions(const FiberSet& fibers, const std::vector<OrientationRegion>& regions,
                                        double time);
// time, region, fibers, a11, a12, a22, then the fraction of fibers in each bin (bin_0_10, ...);
// with a model, then model_particles and model_a11_ci_<C_I>, model_a12_ci_<C_I> per C_I.
std::string regionSamplesCsv(const std::vector<RegionSample>& samples);
// Reads what regionSamplesCsv wrote (counts recovered from the fractions); false with a
// one-line reason when the text is not such a CSV.
bool parseRegionSamplesCsv(const std::string& text, std::vector<RegionSample>& samples, std::string& problem);
// Merges runs of one scene: the k-th sample of each region across runs becomes one
// (counts summed, tensor weighted by fibers, the model's by its particles, time the mean
// of the runs' times).
std::vector<RegionSample> mergeRuns(const std::vector<std::vector<RegionSample>>& runs);

}  // namespace fibermps
