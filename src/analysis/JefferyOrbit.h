#pragma once
// Jeffery orbits of fibers in simple shear u = gamma_dot y (paper Eq. 16): the analytic
// angle, the effective aspect ratio from a measured period, and a tracker that records
// every fiber's angle at every step and draws it against Eq. 16 as an SVG.
#include <string>
#include <vector>

#include "core/FiberSet.h"
#include "core/StateStream.h"

namespace fibermps {

// Eq. 16, continuous in time (the angle keeps decreasing through -90, -180, ...): radians.
// r = infinity is a line: cot phi = cot phi0 + gamma_dot t.
double jefferyAngle(double aspectRatio, double shearRate, double initialAngle, double time);
// r_e = (g + sqrt(g^2 - 4)) / 2 with g = gamma_dot T / (2 pi); 0 when g < 2 (no such ellipse).
double effectiveAspectRatio(double shearRate, double period);

class JefferyTracker {
 public:
  JefferyTracker(double shearRate, const FiberSet& fibers);
  void sample(double time, const FiberSet& fibers);

  // Period of fiber f from its successive passes through its initial angle minus k x 180
  // degrees (two passes are T/2 apart); 0 until it has made half a turn.
  double period(std::size_t f) const;
  // time, then per fiber the angle in degrees (continuous, not folded).
  std::string csv() const;
  // Angle against time for each fiber, Eq. 16 with the scene's r_e and with the r_e
  // fitted to the period.
  std::string svg() const;
  std::size_t samples() const { return times_.size(); }
  // The angle history, for checkpoints.
  void saveState(StateWriter& out) const;
  void loadState(StateReader& in);

 private:
  double shearRate_;
  double aspectRatio_;       // the fibers' equivalent aspect ratio in the scene
  std::size_t fiberCount_;
  std::vector<double> times_;
  std::vector<std::vector<double>> angles_;  // [sample][fiber], rad
};

}  // namespace fibermps
