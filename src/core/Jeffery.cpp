#include "core/Jeffery.h"

namespace fibermps {

double cylinderEquivalentAspectRatio(double r) {
  constexpr double kCoxFrom = 50.0;
  if (r > kCoxFrom) return 1.24 * r / std::sqrt(std::log(r));
  return ((0.000035 * r - 0.00467) * r + 0.764) * r + 0.404;
}

}  // namespace fibermps
