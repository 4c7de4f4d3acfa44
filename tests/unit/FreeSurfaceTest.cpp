// Free-surface detection, and whether the fluid fills its container (which decides if a
// run searches for a free surface at all).
#include <gtest/gtest.h>

#include "core/CellGrid.h"
#include "mps/FreeSurface.h"
#include "support/TankParticles.h"

namespace fibermps {
namespace {

using testing::l0;
using testing::tank;

// Runs the detection on p and returns the surface flags.
std::vector<std::uint8_t> surfaceOf(ParticleSet& p, const Domain& domain, const SurfaceCriteria& criteria) {
  const Kernel kernel = makeKernel(l0, 2.1);
  CellGrid grid;
  NeighbourList list;
  grid.build(p.position, domain, kernel.re);
  grid.findNeighbours(p.position, domain, kernel.re, list);
  const Neighbourhood nb{p.position, list, kernel, domain};
  std::vector<int> count;
  numberDensity(nb, p.pnd, count);
  detectFreeSurface(p, nb, count, criteria);
  return p.freeSurface;
}

SurfaceCriteria withAsymmetry() {
  SurfaceCriteria c;
  c.asymmetry = 0.2;
  return c;
}

}  // namespace

TEST(FreeSurface, TheTopRowOfAnOpenTankAndNothingElse) {
  Domain d;
  ParticleSet p = tank(20, 10, false, true, d);
  d.hi.y() += 10 * l0;  // room above the surface
  const std::vector<std::uint8_t> surface = surfaceOf(p, d, withAsymmetry());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::Fluid) continue;  // (the helper's outer wall rows are no dummies)
    const bool topRow = p.kind[i] == ParticleKind::Fluid && p.position[i].y() > 9 * l0;
    EXPECT_EQ(surface[i] != 0, topRow) << "at " << p.position[i].transpose();
  }
}

// Resin stretched evenly (a spacing of 1.08 l0, as in a depleted patch of a fast bend)
// has n = 0.81 n0 and 8 neighbours, so density and count both say "surface"; its
// neighbours are still all around it, which the asymmetry test sees.
TEST(FreeSurface, StretchedInteriorIsNotASurface) {
  const double a = 1.08 * l0;
  const int n = 20;
  ParticleSet p;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) p.add(Vec2((i + 0.5) * a, (j + 0.5) * a), ParticleKind::Fluid);
  Domain d;
  d.periodic[0] = d.periodic[1] = true;
  d.lo = Vec2(0, 0);
  d.hi = Vec2(n * a, n * a);
  const std::vector<std::uint8_t> old = surfaceOf(p, d, SurfaceCriteria{});
  EXPECT_EQ(std::count(old.begin(), old.end(), 1), n * n);  // without the test: all "surface"
  SurfaceCriteria depletedOnly = withAsymmetry();
  depletedOnly.betaDepleted = 0.85;  // n = 0.81 n0 is below it: surface however placed
  const std::vector<std::uint8_t> depleted = surfaceOf(p, d, depletedOnly);
  EXPECT_EQ(std::count(depleted.begin(), depleted.end(), 1), n * n);
  const std::vector<std::uint8_t> now = surfaceOf(p, d, withAsymmetry());  // 0.8: asymmetry decides
  EXPECT_EQ(std::count(now.begin(), now.end(), 1), 0);
}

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
