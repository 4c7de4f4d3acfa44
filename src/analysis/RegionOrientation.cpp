#include "analysis/RegionOrientation.h"

#include <cstdio>
#include <sstream>

namespace fibermps {

bool OrientationRegion::contains(const Vec2& p) const {
  for (const auto& [lo, hi] : boxes)
    if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all()) return true;
  return false;
}

std::vector<RegionSample> sampleRegions(const FiberSet& fibers, const std::vector<OrientationRegion>& regions,
                                        double time) {
  std::vector<RegionSample> out;
  for (const OrientationRegion& region : regions) {
    std::vector<double> angles;
    for (const Fiber& f : fibers.fibers)
      if (region.contains(f.centre)) angles.push_back(f.angle);
    out.push_back({time, region.name, orientationStats(angles)});
  }
  return out;
}

std::string regionSamplesCsv(const std::vector<RegionSample>& samples) {
  std::ostringstream out;
  out << "time,region,fibers,a11,a12,a22";
  const double width = samples.empty() ? 10.0 : samples.front().stats.binDegrees;
  const std::size_t bins = samples.empty() ? 18 : samples.front().stats.counts.size();
  for (std::size_t b = 0; b < bins; ++b) out << ",bin_" << b * width << "_" << (b + 1) * width;
  out << "\n";
  char buffer[64];
  for (const RegionSample& s : samples) {
    std::snprintf(buffer, sizeof buffer, "%.10g", s.time);
    out << buffer << "," << s.region << "," << s.stats.total;
    for (double v : {s.stats.a11, s.stats.a12, s.stats.a22}) {
      std::snprintf(buffer, sizeof buffer, ",%.6f", v);
      out << buffer;
    }
    for (std::size_t b = 0; b < s.stats.counts.size(); ++b) {
      std::snprintf(buffer, sizeof buffer, ",%.6f", s.stats.fraction(b));
      out << buffer;
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace fibermps
