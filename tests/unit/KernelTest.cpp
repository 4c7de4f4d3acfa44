#include <gtest/gtest.h>
#include <cmath>

#include "core/Kernel.h"

namespace fibermps {

TEST(Kernel, WeightIsEq1) {
  const Kernel k = makeKernel(1.0, 2.1);
  EXPECT_DOUBLE_EQ(k.weight(1.0), 1.1);
  EXPECT_NEAR(k.weight(2.0), 0.05, 1e-15);
  EXPECT_DOUBLE_EQ(k.weight(2.1), 0.0);
  EXPECT_DOUBLE_EQ(k.weight(3.0), 0.0);
  EXPECT_DOUBLE_EQ(k.weight(0.0), 0.0);
}

// By hand for re = 2.1 l0 on the square lattice: 4 neighbours at 1 (w 1.1), 4 at sqrt 2
// (w 2.1/sqrt2 - 1), 4 at 2 (w 0.05); none at sqrt 5 > 2.1.
TEST(Kernel, LatticeConstantsMatchHandValues) {
  const double wDiag = 2.1 / std::sqrt(2.0) - 1.0;
  const double n0 = 4 * 1.1 + 4 * wDiag + 4 * 0.05;
  const double lambda = (4 * 1.1 * 1 + 4 * wDiag * 2 + 4 * 0.05 * 4) / n0;
  for (double l0 : {1.0, 0.25e-3}) {
    const Kernel k = makeKernel(l0, 2.1);
    EXPECT_NEAR(k.n0, n0, 1e-12);
    EXPECT_NEAR(k.lambda / (l0 * l0), lambda, 1e-12);
    EXPECT_EQ(k.neighbours0, 12);
  }
}

}  // namespace fibermps

namespace fibermps {

TEST(Kernel, SmoothWeightAndItsSlope) {
  const Kernel k = makeKernel(1.0, 2.1);
  EXPECT_DOUBLE_EQ(k.smoothWeight(0.0), 1.0);
  EXPECT_DOUBLE_EQ(k.smoothWeight(2.1), 0.0);
  const double s = 1.0 - 1.0 / 2.1;
  EXPECT_NEAR(k.smoothWeight(1.0), s * s * s * s * (4.0 / 2.1 + 1.0), 1e-15);
  for (double r : {0.3, 1.0, 1.7, 2.05}) {
    const double h = 1e-6;
    EXPECT_NEAR(k.smoothSlope(r), (k.smoothWeight(r + h) - k.smoothWeight(r - h)) / (2 * h), 1e-8) << "r = " << r;
  }
  EXPECT_NEAR(k.smooth0, 4 * k.smoothWeight(1.0) + 4 * k.smoothWeight(std::sqrt(2.0)) + 4 * k.smoothWeight(2.0), 1e-14);
}

}  // namespace fibermps
