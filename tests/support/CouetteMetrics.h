#pragma once
// Couette figures of a run of scenes/couette.json (plates at y = 0 and H moving at -V and
// +V, periodic in x), shared by the validation test and the sweep benchmark.
#include <cmath>
#include <filesystem>

#include "support/RunScene.h"

namespace fibermps::testing {

inline constexpr double kCouetteHeight = 5e-3, kCouettePlateSpeed = 0.05;

// From rest between plates at -V and +V: the steady line plus the decay of the initial
// deviation V (1 - 2y/H), whose sine series has only even terms, 4V/(n pi).
inline double couetteStartupExact(double y, double t, double nu) {
  const double H = kCouetteHeight, V = kCouettePlateSpeed;
  double u = -V + 2 * V * y / H;
  for (int n = 2; n < 400; n += 2)
    u += 4 * V / (n * M_PI) * std::sin(n * M_PI * y / H) * std::exp(-n * n * M_PI * M_PI * nu * t / (H * H));
  return u;
}

struct ProfileError {
  double rms = NAN;           // over the probe bins, of (u_x - exact) / V
  std::size_t bins = 0;
  std::size_t emptyBins = 0;  // bins no particle was sampled in
};

template <class Exact>
ProfileError couetteProfileError(const std::filesystem::path& csv, Exact exact) {
  const Csv c = readCsv(csv);
  const auto y = c.column("y"), u = c.column("velocity_x"), n = c.column("samples");
  ProfileError e;
  e.bins = y.size();
  double sum = 0.0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    e.emptyBins += n[k] > 0 ? 0 : 1;
    sum += std::pow((u[k] - exact(y[k])) / kCouettePlateSpeed, 2);
  }
  if (e.bins) e.rms = std::sqrt(sum / e.bins);
  return e;
}

}  // namespace fibermps::testing
