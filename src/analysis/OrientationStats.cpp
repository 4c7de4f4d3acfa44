#include "analysis/OrientationStats.h"

#include <cmath>
#include <stdexcept>

namespace fibermps {

OrientationStats orientationStats(const std::vector<double>& angles, double binDegrees) {
  OrientationStats s;
  s.binDegrees = binDegrees;
  const int bins = static_cast<int>(std::lround(180.0 / binDegrees));
  if (bins < 1 || std::abs(bins * binDegrees - 180.0) > 1e-9)
    throw std::invalid_argument("bin width must divide 180 degrees");
  s.counts.assign(bins, 0);
  for (double phi : angles) {
    double degrees = std::fmod(phi * 180.0 / M_PI, 180.0);
    if (degrees < 0) degrees += 180.0;
    const int bin = std::min(bins - 1, static_cast<int>(degrees / binDegrees));
    ++s.counts[bin];
    const double c = std::cos(phi), sn = std::sin(phi);
    s.a11 += c * c;
    s.a12 += c * sn;
    s.a22 += sn * sn;
  }
  s.total = static_cast<long>(angles.size());
  if (s.total) {
    s.a11 /= s.total;
    s.a12 /= s.total;
    s.a22 /= s.total;
  }
  return s;
}

double OrientationStats::alignment() const {
  return 0.5 * (a11 + a22) + std::sqrt(0.25 * (a11 - a22) * (a11 - a22) + a12 * a12);
}

double OrientationStats::principalAngleDegrees() const {
  double degrees = 0.5 * std::atan2(2.0 * a12, a11 - a22) * 180.0 / M_PI;
  return degrees < 0.0 ? degrees + 180.0 : degrees;
}

double OrientationStats::peakDegrees() const {
  std::size_t best = 0;
  for (std::size_t b = 1; b < counts.size(); ++b)
    if (counts[b] > counts[best]) best = b;
  return (best + 0.5) * binDegrees;
}

OrientationStats mergeOrientationStats(const std::vector<OrientationStats>& parts) {
  OrientationStats m;
  if (parts.empty()) return m;
  m.binDegrees = parts.front().binDegrees;
  m.counts.assign(parts.front().counts.size(), 0);
  for (const OrientationStats& p : parts) {
    if (p.counts.size() != m.counts.size()) throw std::invalid_argument("bin widths differ");
    for (std::size_t b = 0; b < p.counts.size(); ++b) m.counts[b] += p.counts[b];
    m.a11 += p.a11 * p.total;
    m.a12 += p.a12 * p.total;
    m.a22 += p.a22 * p.total;
    m.total += p.total;
  }
  if (m.total) {
    m.a11 /= m.total;
    m.a12 /= m.total;
    m.a22 /= m.total;
  }
  return m;
}

}  // namespace fibermps
