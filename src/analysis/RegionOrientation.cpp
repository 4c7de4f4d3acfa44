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
    out.push_back({time, region.name, orientationStats(angles), 0, {}});
  }
  return out;
}

std::string regionSamplesCsv(const std::vector<RegionSample>& samples) {
  std::ostringstream out;
  out << "time,region,fibers,a11,a12,a22";
  const double width = samples.empty() ? 10.0 : samples.front().stats.binDegrees;
  const std::size_t bins = samples.empty() ? 18 : samples.front().stats.counts.size();
  for (std::size_t b = 0; b < bins; ++b) out << ",bin_" << b * width << "_" << (b + 1) * width;
  char buffer[64];
  const std::vector<ModelTensor> model = samples.empty() ? std::vector<ModelTensor>{} : samples.front().model;
  if (!model.empty()) out << ",model_particles";
  for (const ModelTensor& m : model) {
    std::snprintf(buffer, sizeof buffer, "%g", m.interaction);
    out << ",model_a11_ci_" << buffer << ",model_a12_ci_" << buffer;
  }
  out << "\n";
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
    if (!s.model.empty()) out << "," << s.modelParticles;
    for (const ModelTensor& m : s.model) {
      std::snprintf(buffer, sizeof buffer, ",%.6f,%.6f", m.a11, m.a12);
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
  const auto split = [](const std::string& row) {
    std::vector<std::string> cells;
    std::istringstream cellStream(row);
    for (std::string cell; std::getline(cellStream, cell, ',');) cells.push_back(cell);
    return cells;
  };
  const std::vector<std::string> header = split(line);
  std::size_t bins = 0;
  while (6 + bins < header.size() && header[6 + bins].rfind("bin_", 0) == 0) ++bins;
  // The model's columns: model_particles, then a11 and a12 for each C_I.
  std::vector<double> interaction;
  std::size_t column = 6 + bins;
  if (column < header.size()) {
    if (header[column] != "model_particles") {
      problem = "column " + std::to_string(column + 1) + " is \"" + header[column] + "\", expected model_particles";
      return false;
    }
    const std::string a11 = "model_a11_ci_", a12 = "model_a12_ci_";
    for (++column; column < header.size(); column += 2) {
      if (column + 1 >= header.size() || header[column].rfind(a11, 0) != 0 ||
          header[column + 1] != a12 + header[column].substr(a11.size())) {
        problem = "column " + std::to_string(column + 1) + " is \"" + header[column] +
                  "\", expected a pair model_a11_ci_<C_I>, model_a12_ci_<C_I>";
        return false;
      }
      try {
        interaction.push_back(std::stod(header[column].substr(a11.size())));
      } catch (const std::exception&) {
        problem = "column " + std::to_string(column + 1) + " (\"" + header[column] + "\") names no C_I";
        return false;
      }
    }
  }
  const std::size_t expected = header.size();
  long row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != expected) {
      problem = "row " + std::to_string(row) + " has " + std::to_string(cells.size()) + " cells, expected " +
                std::to_string(expected);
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
      if (!interaction.empty()) s.modelParticles = std::stol(cells[6 + bins]);
      for (std::size_t c = 0; c < interaction.size(); ++c)
        s.model.push_back({interaction[c], std::stod(cells[7 + bins + 2 * c]), std::stod(cells[8 + bins + 2 * c])});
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
    // The model's tensors, weighted by particles (runs agree on the C_I values: one scene).
    m.model = p.front().model;
    for (ModelTensor& t : m.model) t.a11 = t.a12 = 0.0;
    for (const RegionSample& s : p) {
      if (s.model.size() != m.model.size()) continue;
      m.modelParticles += s.modelParticles;
      for (std::size_t c = 0; c < m.model.size(); ++c) {
        m.model[c].a11 += s.modelParticles * s.model[c].a11;
        m.model[c].a12 += s.modelParticles * s.model[c].a12;
      }
    }
    for (ModelTensor& t : m.model) {
      t.a11 = m.modelParticles ? t.a11 / m.modelParticles : 0.5;
      t.a12 = m.modelParticles ? t.a12 / m.modelParticles : 0.0;
    }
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
    out.put(s.modelParticles);
    out.put<std::uint64_t>(s.model.size());
    for (const ModelTensor& m : s.model) {
      out.put(m.interaction);
      out.put(m.a11);
      out.put(m.a12);
    }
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
    in.get(s.modelParticles);
    s.model.resize(in.get<std::uint64_t>());
    for (ModelTensor& m : s.model) {
      in.get(m.interaction);
      in.get(m.a11);
      in.get(m.a12);
    }
  }
}

}  // namespace fibermps
