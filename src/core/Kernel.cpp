#include "core/Kernel.h"

#include <cmath>

namespace fibermps {

Kernel makeKernel(double l0, double reOverL0) {
  Kernel k;
  k.l0 = l0;
  k.re = reOverL0 * l0;
  const int reach = static_cast<int>(std::ceil(reOverL0)) + 1;
  double sumW = 0.0, sumR2W = 0.0;
  for (int i = -reach; i <= reach; ++i) {
    for (int j = -reach; j <= reach; ++j) {
      if (i == 0 && j == 0) continue;
      const double r = l0 * std::sqrt(double(i * i + j * j));
      const double w = k.weight(r);
      if (w <= 0.0) continue;
      sumW += w;
      sumR2W += r * r * w;
      k.smooth0 += k.smoothWeight(r);
      ++k.neighbours0;
    }
  }
  k.n0 = sumW;
  k.lambda = sumR2W / sumW;
  return k;
}

}  // namespace fibermps
