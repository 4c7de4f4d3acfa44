#pragma once
// Jeffery-orbit figures of a run folder with jeffery.csv (scenes/jeffery_ar*.json), shared
// by the fiber benchmark and the sweep.
#include <cmath>
#include <filesystem>

#include "analysis/JefferyOrbit.h"
#include "support/RunScene.h"

namespace fibermps::testing {

// RMS of fiber 0's angle against Eq. 16 with r = n, from 90 degrees, over the first
// quarter period (90 degrees down to 0), in degrees.
inline double jefferyQuarterRms(const std::filesystem::path& dir, int n, double shearRate) {
  const Csv csv = readCsv(dir / "jeffery.csv");
  const auto t = csv.column("time"), phi = csv.column("angle_deg_0");
  const double quarter = 0.25 * 2 * M_PI * (n + 1.0 / n) / shearRate;
  double sum = 0.0;
  long count = 0;
  for (std::size_t k = 0; k < t.size() && phi[k] >= 0 && t[k] <= quarter; ++k, ++count)
    sum += std::pow(phi[k] - jefferyAngle(n, shearRate, M_PI / 2, t[k]) * 180 / M_PI, 2);
  return count ? std::sqrt(sum / count) : NAN;
}

}  // namespace fibermps::testing
