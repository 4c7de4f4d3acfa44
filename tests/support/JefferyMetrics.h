#pragma once
// Jeffery-orbit figures of a run folder with jeffery.csv (scenes/jeffery_ar*.json), shared
// by the Jeffery tests, the fiber benchmark and the sweep. Eq. 16 is written here from the
// formula, so that the checks do not lean on the tracker's own copy.
#include <cmath>
#include <filesystem>
#include <vector>

#include "support/RunScene.h"

namespace fibermps::testing {

constexpr double kJefferyShear = 500.0;  // the shear rate of the Jeffery scenes, 1/s

// Jeffery's period for r at kJefferyShear.
inline double periodOf(double r) { return 2 * M_PI * (r + 1 / r) / kJefferyShear; }

struct Orbit {
  std::vector<double> time, angle;  // degrees, continuous
  std::vector<double> flips;        // times it passes 90 - 180 k degrees, k = 1, 2, ...
  double period() const {           // from the first to the last flip (two flips are T/2 apart)
    return flips.size() < 2 ? 0.0 : 2 * (flips.back() - flips.front()) / static_cast<double>(flips.size() - 1);
  }
};

// Fiber 0's angle from a run's jeffery.csv and the times it passes -90, -270, ... degrees
// (linear between samples).
inline Orbit readOrbit(const std::filesystem::path& csvPath) {
  const Csv csv = readCsv(csvPath);
  Orbit o;
  o.time = csv.column("time");
  o.angle = csv.column("angle_deg_0");
  for (std::size_t k = 1; k < o.time.size(); ++k) {
    const double target = 90.0 - 180.0 * static_cast<double>(o.flips.size() + 1);
    if (o.angle[k - 1] > target && o.angle[k] <= target)
      o.flips.push_back(o.time[k - 1] + (o.time[k] - o.time[k - 1]) * (o.angle[k - 1] - target) /
                                            (o.angle[k - 1] - o.angle[k]));
  }
  return o;
}

// Eq. 16 from 90 degrees at time t, in degrees, continued through its flips (90 at t = 0,
// then down through 0 to -90 at T / 2, and on).
inline double equationSixteenDegrees(double r, double t) {
  const double theta = -kJefferyShear * r * t / (r * r + 1) + M_PI / 2;
  return std::atan2(std::sin(theta), r * std::cos(theta)) * 180 / M_PI;
}

// RMS of the angle against Eq. 16 continued through its flips, over the samples from t = 0
// while keep(k) holds: each error taken modulo 180 degrees, as the fiber's direction is.
// NaN when no sample is kept.
template <class Keep>
inline double rmsOnEquationSixteen(const Orbit& o, double r, Keep keep) {
  double sum = 0.0;
  long count = 0;
  for (std::size_t k = 0; k < o.time.size() && keep(k); ++k, ++count)
    sum += std::pow(std::remainder(o.angle[k] - equationSixteenDegrees(r, o.time[k]), 180.0), 2);
  return count > 0 ? std::sqrt(sum / static_cast<double>(count)) : NAN;
}
// The first quarter period, from 90 degrees down to 0.
inline double quarterRms(const Orbit& o, double r) {
  return rmsOnEquationSixteen(o, r, [&](std::size_t k) { return o.time[k] <= 0.25 * periodOf(r) && o.angle[k] >= 0; });
}
// One whole period, from 90 degrees to the second flip.
inline double wholePeriodRms(const Orbit& o, double r) {
  const double end = o.flips.size() >= 2 ? o.flips[1] : 0.0;
  return rmsOnEquationSixteen(o, r, [&](std::size_t k) { return o.time[k] <= end; });
}

}  // namespace fibermps::testing
