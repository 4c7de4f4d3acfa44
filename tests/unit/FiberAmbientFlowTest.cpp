// The flow around a fiber that sets its Jeffery rotation (mps/FiberAmbientFlow.h): the fit
// recovers a linear velocity field exactly on a shaken lattice, whatever the fiber's own
// particles and the walls do, and a fiber in a void gets no fit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/CellGrid.h"
#include "mps/FiberAmbientFlow.h"

namespace fibermps {
namespace {

constexpr double kL0 = 0.25e-3;

// A 24 x 24 shaken lattice in the linear flow u0 + G x, with a 4-particle fiber at the
// centre (its particles move at some other, arbitrary velocity) and a row of walls.
struct FiberInFlow {
  ParticleSet particles;
  FiberSet fibers;
  Domain domain;
  Kernel kernel = makeKernel(kL0, 2.1);
  NeighbourList list;

  // disturbance(x): a velocity added to the linear flow, x from the fiber's centre.
  template <class Disturbance>
  FiberInFlow(const Mat2& G, const Vec2& u0, Disturbance disturbance, bool fluid = true) {
    fibers.spacing = kL0;
    Fiber f;
    f.count = 4;
    f.centre = Vec2(12 * kL0, 12 * kL0);
    f.angle = 0.4;
    f.firstId = 0;
    for (int k = 0; k < 4; ++k) particles.add(f.centre + fibers.offset(f, k), ParticleKind::Fiber, Vec2(3.0, -2.0), 0);
    fibers.fibers.push_back(f);
    const int n = 24;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double shake = 0.25 * kL0 * std::sin(7.0 * i + 3.0 * j);
        const Vec2 p((i + 0.5) * kL0 + shake, (j + 0.5) * kL0 - 0.6 * shake);
        if ((p - f.centre).norm() < 2.5 * kL0) continue;  // the fiber's room
        const bool wall = j == 0;
        if (!fluid && !wall) continue;
        particles.add(p, wall ? ParticleKind::Wall : ParticleKind::Fluid,
                      wall ? Vec2(9.0, 9.0) : Vec2(u0 + G * p + disturbance(Vec2(p - f.centre))));
      }
    CellGrid grid;
    const double radius = 0.6 * kFitRadius * kL0;
    grid.build(particles.position, domain, radius);
    grid.findNeighbours(particles.position, domain, radius, list);
  }
  FiberInFlow(const Mat2& G, const Vec2& u0, bool fluid = true)
      : FiberInFlow(G, u0, [](const Vec2&) { return Vec2::Zero(); }, fluid) {}
  std::vector<AmbientFlow> fit() const {
    std::vector<AmbientFlow> out;
    fiberAmbientFlow({particles.position, list, kernel, domain}, particles, fibers, out);
    return out;
  }
};

TEST(FiberAmbientFlow, LinearFlowIsFittedExactlyAroundAFiber) {
  Mat2 G;
  G << 120.0, -340.0, 75.0, -120.0;
  const FiberInFlow rig(G, Vec2(0.3, -0.1));
  const std::vector<AmbientFlow> flow = rig.fit();
  ASSERT_EQ(flow.size(), 1u);
  ASSERT_TRUE(flow[0].fitted);
  EXPECT_LT((flow[0].gradient - G).cwiseAbs().maxCoeff(), 1e-10 * G.cwiseAbs().maxCoeff());
}

// A body in a linear flow disturbs it; far off, the disturbance of a force-free body falls
// off as 1 / rho in 2D (its stresslet, and a rotlet while it turns at another rate than the
// fluid would turn it). Here a stresslet and a rotlet about as fast as the shear moves the
// fluid 3 l0 from the centre: one least-squares fit over all the points reads them as a gradient off by
// 0.28 of the shear, the two-shell extrapolation by 0.06 (the shells cut from a shaken
// lattice around the fiber's room are not quite round).
TEST(FiberAmbientFlow, ADisturbanceFallingOffAsOneOverRhoIsLeftOut) {
  const double shear = 500.0, reach = 3.0 * kL0;
  Mat2 G;
  G << 0.0, shear, 0.0, 0.0;
  Mat2 S;
  S << 0.0, 1.0, 1.0, 0.0;  // strain along the diagonals, as simple shear's
  const double strength = shear * reach * reach;
  auto disturbance = [&](const Vec2& x) {
    const double r2 = x.squaredNorm();
    const Vec2 stresslet = strength * x.dot(S * x) / (r2 * r2) * x;
    const Vec2 rotlet = 0.5 * strength / r2 * Vec2(-x.y(), x.x());
    return Vec2(stresslet + rotlet);
  };
  const FiberInFlow rig(G, Vec2(0.3, -0.1), disturbance);
  const std::vector<AmbientFlow> flow = rig.fit();
  ASSERT_TRUE(flow[0].fitted);
  const double error = (flow[0].gradient - G).cwiseAbs().maxCoeff() / shear;
  std::printf("two-shell fit off by %.4f of the shear\n", error);
  EXPECT_LT(error, 0.1);
}

TEST(FiberAmbientFlow, AFiberWithNoMovableNeighboursHasNoFit) {
  const FiberInFlow rig(Mat2::Identity(), Vec2::Zero(), /*fluid=*/false);
  const std::vector<AmbientFlow> flow = rig.fit();
  ASSERT_EQ(flow.size(), 1u);
  EXPECT_FALSE(flow[0].fitted);
}

}  // namespace
}  // namespace fibermps
