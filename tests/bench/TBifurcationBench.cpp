// The T-bifurcation mold fill (scenes/t_bifurcation.json, paper 4.2-4.3). Not a test:
// prints figures.
//   bench_t_bifurcation [--runs N]     N fills of seed 1 (default 3), one after the other:
//                                      wall time, steps, fill times and peak memory of
//                                      each, the median wall time and the median per stage.
//   bench_t_bifurcation --areas DIR    the paper's statements of section 4.3 checked on an
//                                      ensemble's (or a run's) DIR/orientation.csv and the
//                                      fill times of DIR/seed_*/summary.json (or DIR's).
// Peak memory is the process's: the largest of the runs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/RegionOrientation.h"
#include "core/HeapPolicy.h"
#include "support/RunScene.h"

namespace {

using namespace fibermps;

// Paper 4.2: front at the bottom wall, +y branch full, all full.
const std::vector<std::pair<std::string, double>> kPaperTimes = {
    {"front_at_bottom", 0.04}, {"plus_y_full", 0.13}, {"full_at", 0.20}};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double eventTime(const RunSummary& s, const std::string& name) {
  if (name == "full_at") return s.fullAt;
  for (const auto& [event, t] : s.fillEvents)
    if (event == name) return t;
  return -1.0;
}

int timeFills(int runs) {
  std::printf("%4s %8s %9s %9s %9s %9s %9s  %s\n", "run", "steps", "wall s", "front s", "+y s", "-y s", "full s",
              "status");
  std::vector<double> walls;
  std::map<std::string, std::vector<double>> stages;
  double peak = 0.0;
  for (int k = 0; k < runs; ++k) {
    std::filesystem::path dir;
    const RunSummary s = testing::runSceneFile(testing::sceneFile("t_bifurcation.json"), {}, dir);
    std::printf("%4d %8ld %9.1f %9.4f %9.4f %9.4f %9.4f  %s\n", k + 1, s.steps, s.wallSeconds,
                eventTime(s, "front_at_bottom"), eventTime(s, "plus_y_full"), eventTime(s, "minus_y_full"),
                s.fullAt, s.status.c_str());
    std::fflush(stdout);
    walls.push_back(s.wallSeconds);
    for (const auto& [stage, seconds] : s.stageSeconds) stages[stage].push_back(seconds);
    peak = std::max(peak, s.peakMemoryMiB);
    std::filesystem::remove_all(dir);
  }
  std::printf("median wall %.1f s over %d fills, peak memory %.0f MiB (paper: 68 h, 613 MB)\n", median(walls), runs,
              peak);
  for (const auto& [stage, seconds] : stages) std::printf("  %-18s %8.1f s\n", stage.c_str(), median(seconds));
  return 0;
}

// The fill times of one run directory's summary.json.
std::map<std::string, double> fillTimes(const std::filesystem::path& summary) {
  std::map<std::string, double> times;
  std::ifstream in(summary);
  if (!in) return times;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("fill")) return times;
  const auto& fill = j["fill"];
  if (fill["full_at"].is_number()) times["full_at"] = fill["full_at"].get<double>();
  for (const auto& [name, t] : fill["events"].items())
    if (t.is_number()) times[name] = t.get<double>();
  return times;
}

void reportFills(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> summaries;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.is_directory() && std::filesystem::exists(entry.path() / "summary.json"))
      summaries.push_back(entry.path() / "summary.json");
  if (summaries.empty() && std::filesystem::exists(dir / "summary.json")) summaries.push_back(dir / "summary.json");
  std::map<std::string, std::vector<double>> times;
  int plusFirst = 0, bothFull = 0;
  for (const auto& path : summaries) {
    const auto t = fillTimes(path);
    for (const auto& [name, value] : t) times[name].push_back(value);
    if (t.count("plus_y_full") && t.count("minus_y_full")) {
      ++bothFull;
      plusFirst += t.at("plus_y_full") < t.at("minus_y_full");
    }
  }
  std::printf("fill times over %zu runs (median, min-max; paper; median within 15 %%?)\n", summaries.size());
  for (const auto& [name, paper] : kPaperTimes) {
    const auto& v = times[name];
    if (v.empty()) {
      std::printf("  %-16s never\n", name.c_str());
      continue;
    }
    const double m = median(v);
    std::printf("  %-16s %.4f s (%.4f-%.4f, %zu runs); paper %.2f s: %+.1f %%  %s\n", name.c_str(), m,
                *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end()), v.size(), paper,
                100 * (m - paper) / paper, std::abs(m - paper) <= 0.15 * paper ? "yes" : "NO");
  }
  std::printf("  +y branch full before -y: %d of %d runs  %s\n", plusFirst, bothFull,
              bothFull && plusFirst == bothFull ? "yes" : "NO");
}

// Angle between two fiber directions, in [0, 90] degrees.
double axisDistance(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 180.0);
  return std::min(d, 180.0 - d);
}

int checkAreas(const std::filesystem::path& dir) {
  std::ifstream in(dir / "orientation.csv");
  if (!in) {
    std::fprintf(stderr, "bench_t_bifurcation: cannot read %s\n", (dir / "orientation.csv").c_str());
    return 2;
  }
  std::stringstream text;
  text << in.rdbuf();
  std::vector<RegionSample> samples;
  std::string problem;
  if (!parseRegionSamplesCsv(text.str(), samples, problem)) {
    std::fprintf(stderr, "bench_t_bifurcation: %s: %s\n", (dir / "orientation.csv").c_str(), problem.c_str());
    return 2;
  }
  std::map<std::string, OrientationStats> area;  // the last sample of each region
  for (const RegionSample& s : samples) area[s.region] = s.stats;
  for (const char* name : {"A", "B", "C", "D", "E", "F", "G", "H", "I", "J", "K", "L"})
    if (!area.count(name)) {
      std::fprintf(stderr, "bench_t_bifurcation: region %s missing from the CSV\n", name);
      return 2;
    }
  reportFills(dir);
  std::printf("\narea  fibers  peak deg  mean dir deg  alignment  a11   (alignment: 1 parallel, 0.5 random)\n");
  for (const auto& [name, s] : area)
    std::printf("%-4s %7ld %9.0f %13.0f %10.3f %6.3f\n", name.c_str(), s.total, s.peakDegrees(),
                s.principalAngleDegrees(), s.alignment(), s.a11);
  const auto al = [&](const char* n) { return area.at(n).alignment(); };
  const auto peak = [&](const char* n) { return area.at(n).peakDegrees(); };
  const auto say = [&](const char* what, std::initializer_list<const char*> areas, bool ok) {
    bool empty = false;  // an area without fibers confirms nothing
    for (const char* n : areas) empty = empty || area.at(n).total == 0;
    std::printf("  %-40s %s\n", what, empty ? "n/a (an area without fibers)" : ok ? "yes" : "NO");
  };
  std::printf("\npaper 4.3, as the issue states it:\n");
  say("A: peak within 20 deg of 0/180", {"A"}, axisDistance(peak("A"), 0.0) <= 20.0);
  say("C: peak within 20 deg of 0/180", {"C"}, axisDistance(peak("C"), 0.0) <= 20.0);
  say("K: peak within 15 deg of 90", {"K"}, axisDistance(peak("K"), 90.0) <= 15.0);
  say("K sharper than H", {"K", "H"}, al("K") > al("H"));
  say("H sharper than E", {"H", "E"}, al("H") > al("E"));
  say("B flatter than A and C", {"A", "B", "C"}, al("B") < al("A") && al("B") < al("C"));
  say("D spread wider than F", {"D", "F"}, al("D") < al("F"));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  fibermps::keepLargeBuffersInHeap();
  int runs = 3;
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--runs") == 0 && k + 1 < argc) {
      runs = std::max(1, std::atoi(argv[++k]));
    } else if (std::strcmp(argv[k], "--areas") == 0 && k + 1 < argc) {
      return checkAreas(argv[++k]);
    } else {
      std::fprintf(stderr, "usage: bench_t_bifurcation [--runs N] | --areas DIR\n");
      return 2;
    }
  }
  return timeFills(runs);
}
