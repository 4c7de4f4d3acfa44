#include "analysis/OrientationDistribution.h"

#include <algorithm>
#include <cmath>

namespace fibermps {
namespace {

// The monotonized central slope of van Leer: the central difference, limited to twice
// either one-sided difference and to zero at an extremum.
// Without a branch, so the loops over the cells vectorise.
inline double limitedSlope(double left, double right) {
  const double central = 0.5 * (left + right);
  const double l = std::fabs(left), r = std::fabs(right), c = std::fabs(central);
  const double bound = 2.0 * (l < r ? l : r);
  const double size = c < bound ? c : bound;
  return left * right > 0.0 ? std::copysign(size, central) : 0.0;
}

}  // namespace

double PlanarTensor::principalAngleDegrees() const {
  // The eigenvector of the larger eigenvalue of [[a11, a12], [a12, a22]] lies at
  // atan2(2 a12, a11 - a22) / 2.
  double deg = 0.5 * std::atan2(2.0 * a12, a11 - a22()) * 180.0 / M_PI;
  if (deg < 0.0) deg += 180.0;
  return deg >= 180.0 ? deg - 180.0 : deg;
}

OrientationGrid::OrientationGrid(int cells) : cells_(cells), width_(M_PI / cells) {
  for (int k = 0; k < cells; ++k) {
    const double face = 2.0 * (k + 1) * width_;
    faceCos_.push_back(std::cos(face));
    faceSin_.push_back(std::sin(face));
  }
}

void OrientationGrid::aligned(double angle, double* p) const {
  double folded = std::fmod(angle, M_PI);
  if (folded < 0.0) folded += M_PI;
  const int cell = std::min(cells_ - 1, static_cast<int>(folded / width_));
  std::fill(p, p + cells_, 0.0);
  p[cell] = 1.0;
}

void OrientationGrid::isotropic(double* p) const { std::fill(p, p + cells_, 1.0 / cells_); }

PlanarTensor OrientationGrid::tensor(const double* p) const {
  // Over cell k, with constant density: <cos 2phi> = (sin 2phi_right - sin 2phi_left) / (2 width).
  double c2 = 0.0, s2 = 0.0;
  for (int k = 0; k < cells_; ++k) {
    const int left = k == 0 ? cells_ - 1 : k - 1;
    c2 += p[k] * (faceSin_[k] - faceSin_[left]);
    s2 -= p[k] * (faceCos_[k] - faceCos_[left]);
  }
  c2 /= 2.0 * width_;
  s2 /= 2.0 * width_;
  return {0.5 * (1.0 + c2), 0.5 * s2};
}

void OrientationGrid::rate(const double* p, const double* velocity, double diffusion, double* work,
                           double* out) const {
  const int n = cells_;
  const double inverseH = 1.0 / width_, diffusionOverH = diffusion * inverseH;
  // work: the cells with two ghosts on each side (q[k + 2] = p[k]), then the slopes of
  // cells -1 .. n, then the fluxes through the right faces of cells -1 .. n - 1.
  double* q = work;
  double* slope = work + n + 4;
  double* flux = slope + n + 2;
  q[0] = p[n - 2];
  q[1] = p[n - 1];
  for (int k = 0; k < n; ++k) q[k + 2] = p[k];
  q[n + 2] = p[0];
  q[n + 3] = p[1];
  for (int k = 0; k < n + 2; ++k) slope[k] = limitedSlope(q[k + 1] - q[k], q[k + 2] - q[k + 1]);  // of cell k - 1
  for (int f = 0; f < n + 1; ++f) {  // the right face of cell f - 1, between q[f + 1] and q[f + 2]
    const double v = velocity[f == 0 ? n - 1 : f - 1];
    const double left = q[f + 1] + 0.5 * slope[f], right = q[f + 2] - 0.5 * slope[f + 1];
    flux[f] = (v * (v >= 0.0 ? left : right) - diffusionOverH * (q[f + 2] - q[f + 1])) * inverseH;
  }
  for (int k = 0; k < n; ++k) out[k] = -(flux[k + 1] - flux[k]);
}

int OrientationGrid::advance(double* p, const JefferyRate& r, double diffusion, double dt, double* scratch) const {
  // A cell's face values are at most 2 p (the slope is at most twice the difference to a
  // neighbour, which is at most p), so it loses at most 2 p |v| dt/h through each face by
  // advection and 2 D dt/h^2 p by diffusion: 4 |v| dt/h + 2 D dt/h^2 <= 0.9 keeps every
  // stage, and so the step, non-negative.
  const double vmax = std::abs(r.a) + std::hypot(r.b, r.c);
  const double h = width_;
  const double load = 4.0 * vmax * dt / h + 2.0 * diffusion * dt / (h * h);
  const int substeps = std::max(1, static_cast<int>(std::ceil(load / 0.9)));
  const double step = dt / substeps;
  const int n = cells_;
  double* velocity = scratch;
  double* slopeOf = velocity + n;
  double* stage = slopeOf + n;
  double* work = stage + n;
  for (int k = 0; k < n; ++k) velocity[k] = r.a + r.b * faceCos_[k] + r.c * faceSin_[k];
  for (int s = 0; s < substeps; ++s) {
    rate(p, velocity, diffusion, work, slopeOf);
    for (int k = 0; k < n; ++k) stage[k] = p[k] + step * slopeOf[k];
    rate(stage, velocity, diffusion, work, slopeOf);
    for (int k = 0; k < n; ++k) p[k] = 0.5 * (p[k] + stage[k] + step * slopeOf[k]);
  }
  return substeps;
}

}  // namespace fibermps
