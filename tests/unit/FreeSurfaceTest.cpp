// Whether the fluid fills its container decides if a run searches for a free surface.
#include <gtest/gtest.h>

#include "mps/FreeSurface.h"

namespace fibermps {
namespace {

constexpr double l0 = 1.0;

// Fluid on an nx x ny lattice with three wall layers below and (if lid) above; x periodic
// over nx spacings when periodic, else walled at both ends too.
ParticleSet tank(int nx, int ny, bool lid, bool periodic, Domain& domain) {
  ParticleSet p;
  const int wx = periodic ? 0 : 3;
  for (int j = -3; j < ny + 3; ++j)
    for (int i = -wx; i < nx + wx; ++i) {
      const bool fluid = i >= 0 && i < nx && j >= 0 && j < ny;
      if (!fluid && j >= ny && !lid) continue;
      p.add(Vec2((i + 0.5) * l0, (j + 0.5) * l0), fluid ? ParticleKind::Fluid : ParticleKind::Wall);
    }
  domain.periodic[0] = periodic;
  domain.lo = Vec2(0, -3 * l0);
  domain.hi = Vec2(nx * l0, (ny + 3) * l0);
  return p;
}

}  // namespace

TEST(FluidFillsContainer, PeriodicShearBoxIsFilled) {
  Domain d;
  const ParticleSet p = tank(20, 10, true, true, d);
  EXPECT_TRUE(fluidFillsContainer(p, d, 2 * l0));
}

TEST(FluidFillsContainer, ClosedTankIsFilledOpenTankIsNot) {
  Domain d;
  EXPECT_TRUE(fluidFillsContainer(tank(12, 8, true, false, d), d, 2 * l0));
  EXPECT_FALSE(fluidFillsContainer(tank(12, 8, false, false, d), d, 2 * l0));
}

TEST(FluidFillsContainer, ABubbleOrAGapUnderTheLidIsNotFilled) {
  Domain d;
  ParticleSet bubble = tank(20, 10, true, true, d);
  std::vector<bool> remove(bubble.size(), false);
  for (std::size_t i = 0; i < bubble.size(); ++i)
    remove[i] = (bubble.position[i] - Vec2(10, 5)).norm() < 3.0 * l0;  // a hole 6 l0 across
  bubble.removeIf(remove);
  EXPECT_FALSE(fluidFillsContainer(bubble, d, 2 * l0));

  ParticleSet gap = tank(20, 10, true, true, d);
  std::fill(remove.begin(), remove.end(), false);
  remove.resize(gap.size(), false);
  for (std::size_t i = 0; i < gap.size(); ++i)
    remove[i] = gap.kind[i] == ParticleKind::Fluid && gap.position[i].y() > 7 * l0;  // three rows short
  gap.removeIf(remove);
  EXPECT_FALSE(fluidFillsContainer(gap, d, 2 * l0));
}

}  // namespace fibermps
