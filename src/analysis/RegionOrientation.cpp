#include "analysis/RegionOrientation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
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

bool parseRegionSamplesCsv(const std::string& text, std::vector<RegionSample>& samples, std::string& problem) {
  samples.clear();
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line.rfind("time,region,fibers,a11,a12,a22", 0) != 0) {
    problem = "not an orientation CSV (expected the header time,region,fibers,a11,a12,a22,...)";
    return false;
  }
  const std::size_t bins = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) - 5;
  long row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::istringstream cellStream(line);
    for (std::string cell; std::getline(cellStream, cell, ',');) cells.push_back(cell);
    if (cells.size() != 6 + bins) {
      problem = "row " + std::to_string(row) + " has " + std::to_string(cells.size()) + " cells, expected " +
                std::to_string(6 + bins);
      return false;
    }
    RegionSample s;
    try {
      s.time = std::stod(cells[0]);
      s.region = cells[1];
      s.stats.total = std::stol(cells[2]);
      s.stats.a11 = std::stod(cells[3]);
      s.stats.a12 = std::stod(cells[4]);
      s.stats.a22 = std::stod(cells[5]);
      s.stats.binDegrees = 180.0 / bins;
      for (std::size_t b = 0; b < bins; ++b) s.stats.counts.push_back(std::lround(std::stod(cells[6 + b]) * s.stats.total));
    } catch (const std::exception&) {
      problem = "row " + std::to_string(row) + " has a cell that is not a number";
      return false;
    }
    samples.push_back(s);
  }
  return true;
}

std::vector<RegionSample> mergeRuns(const std::vector<std::vector<RegionSample>>& runs) {
  // (region, k-th sample of it) -> the parts, in the order the first run lists them.
  std::vector<std::pair<std::string, int>> order;
  std::map<std::pair<std::string, int>, std::vector<RegionSample>> parts;
  for (const std::vector<RegionSample>& run : runs) {
    std::map<std::string, int> seen;
    for (const RegionSample& s : run) {
      const std::pair<std::string, int> key{s.region, seen[s.region]++};
      if (!parts.count(key)) order.push_back(key);
      parts[key].push_back(s);
    }
  }
  std::vector<RegionSample> merged;
  for (const auto& key : order) {
    const std::vector<RegionSample>& p = parts[key];
    RegionSample m;
    m.region = key.first;
    std::vector<OrientationStats> stats;
    for (const RegionSample& s : p) {
      m.time += s.time / p.size();
      stats.push_back(s.stats);
    }
    m.stats = mergeOrientationStats(stats);
    merged.push_back(m);
  }
  return merged;
}


void saveSamples(StateWriter& out, const std::vector<RegionSample>& samples) {
  out.tag("orientation samples");
  out.put<std::uint64_t>(samples.size());
  for (const RegionSample& s : samples) {
    out.put(s.time);
    out.putText(s.region);
    out.putList(s.stats.counts);
    out.put(s.stats.binDegrees);
    out.put(s.stats.a11);
    out.put(s.stats.a12);
    out.put(s.stats.a22);
    out.put(s.stats.total);
  }
}

void loadSamples(StateReader& in, std::vector<RegionSample>& samples) {
  in.expectTag("orientation samples");
  samples.resize(in.get<std::uint64_t>());
  for (RegionSample& s : samples) {
    in.get(s.time);
    in.getText(s.region);
    in.getList(s.stats.counts);
    in.get(s.stats.binDegrees);
    in.get(s.stats.a11);
    in.get(s.stats.a12);
    in.get(s.stats.a22);
    in.get(s.stats.total);
  }
}

}  // namespace fibermps
