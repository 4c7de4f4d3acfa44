// The Jeffery tracker on a synthetic orbit: it finds the period of Eq. 16 and r_e back.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/JefferyOrbit.h"

namespace fibermps {

TEST(JefferyTracker, RecoversTheAspectRatioOfASyntheticOrbit) {
  FiberSet fibers;
  fibers.spacing = 0.25e-3;
  Fiber f;
  f.count = 6;
  f.angle = M_PI / 2;
  fibers.fibers.push_back(f);
  const double shear = 500.0, r = 6.0, dt = 2e-5;
  JefferyTracker tracker(shear, fibers);
  for (int s = 1; s <= 6000; ++s) {  // 0.12 s: more than one period (0.0775 s)
    fibers.fibers[0].angle = jefferyAngle(r, shear, M_PI / 2, s * dt);
    tracker.sample(s * dt, fibers);
  }
  const double nominal = 2 * M_PI * (r + 1 / r) / shear;
  EXPECT_NEAR(tracker.period(0), nominal, 1e-6);
  EXPECT_NEAR(effectiveAspectRatio(shear, tracker.period(0)), r, 1e-3);
  EXPECT_NE(tracker.svg().find("r_e = 6"), std::string::npos);
  EXPECT_EQ(tracker.csv().substr(0, 17), "time,angle_deg_0\n");
}

TEST(JefferyTracker, NoPeriodBeforeHalfATurn) {
  FiberSet fibers;
  Fiber f;
  f.count = 4;
  f.angle = M_PI / 2;
  fibers.fibers.push_back(f);
  JefferyTracker tracker(500.0, fibers);
  fibers.fibers[0].angle = 0.3;
  tracker.sample(0.01, fibers);
  EXPECT_EQ(tracker.period(0), 0.0);
  EXPECT_EQ(effectiveAspectRatio(500.0, 0.0), 0.0);
}

}  // namespace fibermps

namespace fibermps {

// r = infinity: cot phi = cot phi0 + gamma_dot t, the limit of Eq. 16 for large r, and it
// never passes the aligned state below phi0.
TEST(JefferyAngle, InfiniteAspectRatioIsALine) {
  const double shear = 500.0;
  for (double phi0 : {M_PI / 2, 0.3, 2.5, -1.0})
    for (double t : {0.0, 0.004, 0.05, 1.0}) {
      const double line = jefferyAngle(INFINITY, shear, phi0, t);
      const double base = phi0 - M_PI * std::floor(phi0 / M_PI);
      EXPECT_NEAR(1.0 / std::tan(line), 1.0 / std::tan(base) + shear * t, 1e-9 * (1 + shear * t)) << phi0 << " " << t;
      EXPECT_LE(line, phi0 + 1e-15);
      EXPECT_GT(line, phi0 - base);
      EXPECT_NEAR(line, jefferyAngle(1e5, shear, phi0, t), 1e-4) << phi0 << " " << t;
    }
  EXPECT_DOUBLE_EQ(jefferyAngle(INFINITY, shear, 0.0, 0.3), 0.0);  // aligned stays aligned
}

}  // namespace fibermps
