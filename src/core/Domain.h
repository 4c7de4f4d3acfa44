#pragma once
// Where particles may be: bounds, and which axes are periodic (minimum image).
#include <cmath>

#include "core/Vec2.h"

namespace fibermps {

struct Domain {
  Vec2 lo = Vec2::Zero();  // lower corner; on a periodic axis the start of the period
  Vec2 hi = Vec2::Zero();  // upper corner; on a periodic axis the end of the period
  bool periodic[2] = {false, false};

  double length(int axis) const { return hi[axis] - lo[axis]; }

  // The shortest vector from a point to another point displaced by d.
  Vec2 minimumImage(Vec2 d) const {
    for (int a = 0; a < 2; ++a) {
      if (!periodic[a]) continue;
      // round() only where it is not 0: the same result, without a libm call for the
      // pairs that do not cross the seam (nearly all).
      const double periods = d[a] / length(a);
      if (std::abs(periods) >= 0.5) d[a] -= length(a) * std::round(periods);
    }
    return d;
  }
  // Brings a position back into [lo, hi) along periodic axes.
  void wrap(Vec2& p) const {
    for (int a = 0; a < 2; ++a)
      if (periodic[a]) p[a] -= length(a) * std::floor((p[a] - lo[a]) / length(a));
  }
  bool contains(const Vec2& p) const {
    for (int a = 0; a < 2; ++a)
      if (!periodic[a] && (p[a] < lo[a] || p[a] > hi[a])) return false;
    return true;
  }
};

}  // namespace fibermps
