#pragma once
// Orientation statistics of fibers in the plane: a histogram of the angle from x over
// [0, 180) degrees and the 2D orientation tensor a_ij = <p_i p_j>, p = (cos phi, sin phi).
// Random orientation gives a11 = 0.5, alignment with x gives a11 = 1.
#include <vector>

namespace fibermps {

struct OrientationStats {
  std::vector<long> counts;  // one per bin of binDegrees, starting at 0 degrees
  double binDegrees = 10.0;
  double a11 = 0.0, a12 = 0.0, a22 = 0.0;
  long total = 0;

  double fraction(std::size_t bin) const { return total ? double(counts[bin]) / total : 0.0; }
  // The tensor's larger eigenvalue: 1 when all fibers are parallel, 0.5 when random (how
  // sharp the distribution is, whatever its direction).
  double alignment() const;
  // Its eigenvector's angle from x in [0, 180) degrees (the mean fiber direction).
  double principalAngleDegrees() const;
  // The centre of the fullest bin, degrees (the histogram's peak; the first on a tie).
  double peakDegrees() const;
};

// angles in radians, any range (a fiber has no head: phi and phi + pi are the same).
OrientationStats orientationStats(const std::vector<double>& angles, double binDegrees = 10.0);
// Sums counts and weights the tensors by count (merging runs or regions).
OrientationStats mergeOrientationStats(const std::vector<OrientationStats>& parts);

}  // namespace fibermps
