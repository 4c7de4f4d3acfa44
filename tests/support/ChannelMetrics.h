#pragma once
// Poiseuille figures of a straight-path run folder (probe CSVs of scenes/straight_path.json),
// shared by the validation test and the benchmark.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <string>
#include <vector>

#include "support/RunScene.h"

namespace fibermps::testing {

struct ChannelFigures {
  double centreError = NAN;    // centre velocity against 1.5 U, relative
  double profileL2 = NAN;      // RMS deviation from 6 U y (W - y) / W^2, relative to 1.5 U
  double gradientError = NAN;  // fitted dP/dx against -12 mu U / W^2, relative
  double gradient = NAN;       // fitted dP/dx, Pa/m
  std::size_t bins = 0;        // velocity bins across the channel
};

// U: mean (injection) velocity, W: channel width, mu: viscosity. The profile probe spans
// the width from y = 0; the pressure probe runs along the centreline.
inline ChannelFigures channelFigures(const std::filesystem::path& dir, const std::string& profileCsv,
                                     const std::string& pressureCsv, double U, double W, double mu) {
  ChannelFigures f;
  const Csv profile = readCsv(dir / profileCsv);
  const auto y = profile.column("y"), u = profile.column("velocity_x");
  f.bins = u.size();
  if (u.size() >= 2) {
    const std::size_t n = u.size();
    const double centre = n % 2 ? u[n / 2] : 0.5 * (u[n / 2 - 1] + u[n / 2]);
    f.centreError = (centre - 1.5 * U) / (1.5 * U);
    double sum2 = 0.0;
    for (std::size_t k = 0; k < n; ++k) sum2 += std::pow(u[k] - 6 * U * y[k] * (W - y[k]) / (W * W), 2);
    f.profileL2 = std::sqrt(sum2 / n) / (1.5 * U);
  }
  const Csv pressure = readCsv(dir / pressureCsv);
  const auto x = pressure.column("x"), p = pressure.column("pressure");
  if (x.size() >= 2) {
    const double mx = std::accumulate(x.begin(), x.end(), 0.0) / x.size();
    const double mp = std::accumulate(p.begin(), p.end(), 0.0) / p.size();
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      sxy += (x[k] - mx) * (p[k] - mp);
      sxx += (x[k] - mx) * (x[k] - mx);
    }
    f.gradient = sxy / sxx;
    f.gradientError = f.gradient / (-12 * mu * U / (W * W)) - 1;
  }
  return f;
}

// Overrides that run scenes/straight_path.json at particle spacing l0: a 3-layer piston
// of that spacing below the initial fluid, inlet walls reaching past it.
inline std::vector<std::string> straightPathAtSpacing(double l0) {
  const std::string piston = std::to_string(-5e-3 - 3 * l0), bottom = std::to_string(std::min(-7.5e-3, -5e-3 - 8 * l0));
  return {"particles.spacing=" + std::to_string(l0), "inflow.piston.box=[[0," + piston + "],[5e-3,-5e-3]]",
          "geometry.walls.0.polyline=[[0," + bottom + "],[0,-1e-3]]",
          "geometry.walls.1.polyline=[[5e-3,-1e-3],[5e-3," + bottom + "]]"};
}

}  // namespace fibermps::testing
