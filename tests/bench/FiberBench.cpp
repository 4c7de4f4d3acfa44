// Fibers, not a test: prints figures.
//  1. Jeffery orbits (paper Fig. 10) for the aspect ratios given (default 4 10; 20 and 40
//     take ~1 h and ~9 h on 2 cores): wall time, steps, RMS angle error over the first
//     quarter period against Eq. 16 with r = N, the measured period, r_e from it and the
//     period's error against the nominal T = 2 pi (N + 1/N) / gamma_dot.
//  2. Cost of the rigid stage against the fluid stages with 10, 100 and 1000 fibers
//     (4 particles each, 10 % of a periodic shear box), 20 steps each.
// Usage: bench_fibers [aspect ratios...]   (e.g. bench_fibers 4 10 20)
//        bench_fibers --scatter [r_e...]   (default 4 10 40; about 5 min)
//     instead: one 4-particle fiber in jeffery_ar4.json with each r_e, at Courant 0.19,
//     0.195, 0.2, 0.205 and 0.21 (runs that differ by round-off): the first half-turn and
//     the period against Jeffery's, and the RMS angle error against Eq. 16 over one whole
//     period, from 90 degrees through both flips.
//        bench_fibers --aligned [N...]   (default 10 20 40; about 25 min, 40 most of it)
//     instead: the fiber of jeffery_arN.json (r_e = N) started near alignment, at 40 / N
//     degrees, for 0.02 s (N = 40 at Courant 0.6): how much longer it takes from its angle
//     after 100 steps to its last than Jeffery's equation, where a fiber turns at only
//     about gamma_dot / (N^2 + 1) and a small error in the fitted flow shows most.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "analysis/JefferyOrbit.h"
#include "core/HeapPolicy.h"
#include "support/JefferyMetrics.h"
#include "support/RunScene.h"

namespace {

using namespace fibermps;
constexpr double kShear = 500.0;

void jeffery(int n) {
  std::filesystem::path dir;
  const RunSummary s =
      testing::runSceneFile(testing::sceneFile("jeffery_ar" + std::to_string(n) + ".json"), {}, dir);
  const double period = s.jefferyPeriods.empty() ? 0.0 : s.jefferyPeriods[0];
  const double nominal = 2 * M_PI * (n + 1.0 / n) / kShear;
  std::printf("%6d %8ld %10.1f %10.2f %10.4f %8.2f %12.1f%%  %s\n", n, s.steps, s.wallSeconds,
              testing::quarterRms(testing::readOrbit(dir / "jeffery.csv"), n), period, effectiveAspectRatio(kShear, period),
              100 * (period - nominal) / nominal, s.status.c_str());
  std::filesystem::remove_all(dir);
}

void scatter(double re) {
  const double end = 1.04 * testing::periodOf(re);  // past the second flip
  for (const char* courant : {"0.19", "0.195", "0.2", "0.205", "0.21"}) {
    std::filesystem::path dir;
    const RunSummary s = testing::runSceneFile(
        testing::sceneFile("jeffery_ar4.json"),
        {"fibers.equivalent_aspect_ratio=" + std::to_string(re), "time.end=" + std::to_string(end),
         "time.courant=" + std::string(courant)}, dir);
    const testing::Orbit o = testing::readOrbit(dir / "jeffery.csv");
    std::filesystem::remove_all(dir);
    const double half = 0.5 * testing::periodOf(re);
    std::printf("%6.0f %8s %8ld %10.1f %+13.2f%% %+10.2f%% %12.2f  %s\n", re, courant, s.steps, s.wallSeconds,
                o.flips.empty() ? NAN : 100 * (o.flips[0] / half - 1),
                o.flips.size() < 2 ? NAN : 100 * (o.period() / testing::periodOf(re) - 1),
                o.flips.size() < 2 ? NAN : testing::wholePeriodRms(o, re), s.status.c_str());
  }
}

void rigidCost(int fibers) {
  // Square-ish box holding fibers x 4 / 0.1 particles.
  const double l0 = 0.25e-3;
  const int side = static_cast<int>(std::ceil(std::sqrt(fibers * 4 / 0.1)));
  const double w = side * l0, h = 0.5 * side * l0;
  char json[2048];
  std::snprintf(json, sizeof json, R"({
    "name": "rigid_cost", "particles": { "spacing": 0.25e-3 },
    "fluid": { "density": 900, "viscosity": 200, "viscosity_scheme": "implicit" },
    "fibers": { "particles_per_fiber": 4,
                "generate": [ { "region": [[0, %g], [%g, %g]], "volume_fraction": 0.1 } ] },
    "geometry": {
      "walls": [ { "polyline": [[0, %g], [%g, %g]], "layers": 3, "side": "right", "velocity": [%g, 0] },
                 { "polyline": [[0, %g], [%g, %g]], "layers": 3, "side": "left", "velocity": [%g, 0] } ],
      "fluid_blocks": [ { "box": [[0, %g], [%g, %g]], "velocity_gradient": [[0, 100], [0, 0]] } ],
      "periodic": { "x": [0, %g] } },
    "pressure": { "pnd_relaxation": 0.01 },
    "time": { "end": 1.0 }, "output": { "every": 1.0 } })",
                -h, w, h, -h, w, -h, -100 * h, h, w, h, 100 * h, -h, w, h, w);
  const auto path = std::filesystem::temp_directory_path() / "fibermps_rigid_cost.json";
  std::ofstream(path) << json;
  std::filesystem::path dir;
  // 20 steps: the end time that the first steps reach (dt = Courant step at 100 h m/s).
  const double dt = 0.2 * l0 / (100 * h);
  const RunSummary s = testing::runSceneFile(path.string(), {"time.end=" + std::to_string(20 * dt),
                                                             "time.dt_max=" + std::to_string(dt),
                                                             "output.every=" + std::to_string(20 * dt)}, dir);
  double fluid = 0.0, rigid = 0.0;
  for (const auto& [name, seconds] : s.stageSeconds) {
    if (name == "rigid") rigid += seconds;
    else if (name != "output") fluid += seconds;
  }
  const double perStep = 1e3 / std::max(s.steps, 1L);
  std::printf("%7zu %10zu %8ld %14.2f %14.3f %9.2f%%  %s %s\n", s.fibers, s.particleCounts[0] + s.particleCounts[3],
              s.steps, fluid * perStep, rigid * perStep, 100 * rigid / (fluid + rigid), s.status.c_str(), s.message.c_str());
  std::filesystem::remove_all(dir);
  std::filesystem::remove(path);
}

// Jeffery's time from phi0 to phi1 (radians, turning towards and through alignment):
// tan phi = tan theta / r with theta turning at gamma_dot r / (r^2 + 1).
double jefferyTime(double r, double phi0, double phi1) {
  const double theta0 = std::atan(r * std::tan(phi0)), theta1 = std::atan(r * std::tan(phi1));
  return (theta0 - theta1) * (r * r + 1) / (kShear * r);
}

void aligned(int n) {
  const double start = 40.0 / n;
  std::vector<std::string> overrides = {"time.end=0.02", "fibers.explicit=[{\"center\": [0.125e-3, 0], \"angle_deg\": " +
                                                             std::to_string(start) + "}]"};
  if (n >= 40) overrides.push_back("time.courant=0.6");
  std::filesystem::path dir;
  const RunSummary s =
      testing::runSceneFile(testing::sceneFile("jeffery_ar" + std::to_string(n) + ".json"), overrides, dir);
  const testing::Orbit o = testing::readOrbit(dir / "jeffery.csv");
  std::filesystem::remove_all(dir);
  const std::size_t from = std::min<std::size_t>(100, o.time.size() - 1), to = o.time.size() - 1;
  const double taken = o.time[to] - o.time[from];
  const double due = jefferyTime(n, o.angle[from] * M_PI / 180, o.angle[to] * M_PI / 180);
  std::printf("%6d %8ld %10.1f %9.3f %9.3f %12.5f %12.5f %+10.2f%%  %s\n", n, s.steps, s.wallSeconds, o.angle[from],
              o.angle[to], taken, due, 100 * (taken / due - 1), s.status.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  fibermps::keepLargeBuffersInHeap();
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // each row as its run ends, also into a file
  if (argc > 1 && std::string(argv[1]) == "--scatter") {
    std::vector<double> ratios;
    for (int a = 2; a < argc; ++a) ratios.push_back(std::atof(argv[a]));
    if (ratios.empty()) ratios = {4, 10, 40};
    std::printf("Jeffery orbits of one 4-particle fiber, jeffery_ar4.json, shear 500 1/s\n%6s %8s %8s %10s %14s %11s %12s  %s\n",
                "r_e", "Courant", "steps", "wall s", "half-turn err", "period err", "RMS deg", "status");
    for (double re : ratios) scatter(re);
    return 0;
  }
  if (argc > 1 && std::string(argv[1]) == "--aligned") {
    std::vector<int> lengths;
    for (int a = 2; a < argc; ++a) lengths.push_back(std::atoi(argv[a]));
    if (lengths.empty()) lengths = {10, 20, 40};
    std::printf("One fiber of N particles, r_e = N, near alignment in shear 500 1/s (jeffery_arN.json)\n"
                "%6s %8s %10s %9s %9s %12s %12s %11s  %s\n", "N", "steps", "wall s", "from deg", "to deg", "taken s",
                "Jeffery s", "longer", "status");
    for (int n : lengths) aligned(n);
    return 0;
  }
  std::vector<int> ratios;
  for (int a = 1; a < argc; ++a) ratios.push_back(std::atoi(argv[a]));
  if (ratios.empty()) ratios = {4, 10};
  std::printf("Jeffery orbits, shear 500 1/s\n%6s %8s %10s %10s %10s %8s %13s  %s\n", "N", "steps", "wall s",
              "RMS deg", "period s", "r_e", "period err", "status");
  for (int n : ratios) jeffery(n);
  std::printf("\nRigid stage against the fluid stages (per step)\n%7s %10s %8s %14s %14s %10s  %s\n", "fibers",
              "movable", "steps", "fluid ms", "rigid ms", "rigid", "status");
  for (int f : {10, 100, 1000}) rigidCost(f);
  return 0;
}
