// Particle shifting (mps/ParticleShifting.h): it evens out a disordered packing, leaves a
// lattice, walls, fibers and the free surface's height alone, carries the velocity to
// the new position, and over a stretch of flow shifts as far at half the time step.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/CellGrid.h"
#include "mps/FreeSurface.h"
#include "mps/ParticleShifting.h"
#include "support/TankParticles.h"

namespace fibermps {
namespace {

using testing::l0;

const Kernel kKernel = makeKernel(l0, 2.1);

// The step's neighbour list and surface flags, then one shift.
ShiftingReport shiftOnce(ParticleSet& p, const Domain& d, double coefficient, double dt, bool surface = false) {
  CellGrid grid;
  NeighbourList list;
  grid.build(p.position, d, kKernel.re);
  grid.findNeighbours(p.position, d, kKernel.re, list);
  const Neighbourhood nb{p.position, list, kKernel, d};
  if (surface) {
    std::vector<int> count;
    numberDensity(nb, p.pnd, count);
    detectFreeSurface(p, nb, count, SurfaceCriteria{});
  }
  ShiftingBuffers buffers;
  return shiftParticles(p, nb, coefficient, 0.1, dt, buffers);
}

// Spread of the smooth concentration over the fluid (core/Kernel.h's smoothWeight).
double concentrationSpread(const ParticleSet& p, const Domain& d) {
  CellGrid grid;
  NeighbourList list;
  grid.build(p.position, d, kKernel.re);
  grid.findNeighbours(p.position, d, kKernel.re, list);
  const Neighbourhood nb{p.position, list, kKernel, d};
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::Fluid) continue;
    double c = 0.0;
    forEachNeighbour(nb, static_cast<int>(i), AllNeighbours{},
                     [&](int, const Vec2&, double r2, double) { c += kKernel.smoothWeight(std::sqrt(r2)); });
    c /= kKernel.smooth0;
    sum += c;
    sum2 += c * c;
    ++n;
  }
  return std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)));
}

// A periodic box of nx x nx fluid particles jittered by up to `jitter` l0, moving at u.
ParticleSet jitteredBox(int nx, double jitter, const Vec2& u, Domain& d, unsigned seed = 7) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> offset(-jitter * l0, jitter * l0);
  ParticleSet p;
  for (int j = 0; j < nx; ++j)
    for (int i = 0; i < nx; ++i) {
      p.add(Vec2((i + 0.5) * l0 + offset(random), (j + 0.5) * l0 + offset(random)), ParticleKind::Fluid);
      p.velocity.back() = u;
    }
  d.periodic[0] = d.periodic[1] = true;
  d.lo = Vec2(0, 0);
  d.hi = Vec2(nx * l0, nx * l0);
  return p;
}

}  // namespace

TEST(ParticleShifting, LeavesALatticeWhereItIs) {
  Domain d;
  ParticleSet p = jitteredBox(16, 0.0, Vec2(1, 0), d);
  const std::vector<Vec2> before = p.position;
  shiftOnce(p, d, 2.0, 0.2);
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_LT((p.position[i] - before[i]).norm(), 1e-12 * l0);
}

// The particles travel 0.2 l0 a step (|u| dt) for 40 steps: the concentration's spread
// falls to less than half, and the closest pair opens up. Shifting up the gradient (a
// wrong sign) makes both worse.
TEST(ParticleShifting, EvensOutADisorderedPacking) {
  Domain d;
  ParticleSet p = jitteredBox(20, 0.25, Vec2(1, 0), d);
  const double spreadBefore = concentrationSpread(p, d);
  const auto closest = [&] {
    double m = 1e300;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j)
        m = std::min(m, d.minimumImage(p.position[j] - p.position[i]).norm());
    return m;
  };
  const double closestBefore = closest();
  for (int s = 0; s < 40; ++s) shiftOnce(p, d, 2.0, 0.2);
  const double spreadAfter = concentrationSpread(p, d), closestAfter = closest();
  std::printf("shifting: concentration spread %.4f -> %.4f, closest pair %.3f -> %.3f l0\n", spreadBefore,
              spreadAfter, closestBefore, closestAfter);
  EXPECT_LT(spreadAfter, 0.5 * spreadBefore);
  EXPECT_GT(closestAfter, closestBefore + 0.1 * l0);
}

// Walls and fibers count in the concentration (resin is pushed off them) but never move.
TEST(ParticleShifting, NeverMovesWallsOrFibers) {
  Domain d;
  ParticleSet p = jitteredBox(16, 0.25, Vec2(1, 0), d);
  for (std::size_t i = 0; i < p.size(); i += 5) p.kind[i] = i % 2 ? ParticleKind::Fiber : ParticleKind::Wall;
  const ParticleSet before = p;
  const ShiftingReport report = shiftOnce(p, d, 2.0, 0.2);
  EXPECT_GT(report.shifted, 100);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] != ParticleKind::Fluid) {
      EXPECT_EQ(p.position[i], before.position[i]);
      EXPECT_EQ(p.velocity[i], before.velocity[i]);
    }
}

// In the linear field u = (500 y, 100 x) the shifted particle takes the field's value at
// its new position (the corrected gradient is exact for a linear field).
TEST(ParticleShifting, CarriesTheVelocityToTheNewPosition) {
  Domain d;
  ParticleSet p = jitteredBox(16, 0.25, Vec2(0, 0), d);
  d.periodic[0] = d.periodic[1] = false;  // a linear field is not periodic: keep to the inside
  d.hi += Vec2(10 * l0, 10 * l0);
  d.lo -= Vec2(10 * l0, 10 * l0);
  const auto field = [](const Vec2& x) { return Vec2(500.0 * x.y(), 100.0 * x.x()); };
  for (std::size_t i = 0; i < p.size(); ++i) p.velocity[i] = field(p.position[i]);
  const ShiftingReport report = shiftOnce(p, d, 2.0, 1e-4);
  EXPECT_GT(report.largest, 0.05);
  int checked = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 x = p.position[i];
    if (x.x() < 3 * l0 || x.y() < 3 * l0 || x.x() > 13 * l0 || x.y() > 13 * l0) continue;  // full support
    EXPECT_LT((p.velocity[i] - field(x)).norm(), 1e-9 * 500.0 * 16 * l0) << "at " << x.transpose();
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

// An open tank, jittered: 30 steps of shifting even out its inside but do not lift its
// surface (the outward part of the shift is removed there).
TEST(ParticleShifting, DoesNotPushTheFreeSurfaceOut) {
  Domain d;
  ParticleSet p = testing::tank(20, 10, false, true, d);
  d.hi.y() += 10 * l0;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> offset(-0.15 * l0, 0.15 * l0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == ParticleKind::Fluid) {
      p.position[i] += Vec2(offset(random), offset(random));
      p.velocity[i] = Vec2(1, 0);
    }
  const auto topHeight = [&] {  // mean height of the particles in the top row's band
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == ParticleKind::Fluid && p.position[i].y() > 9 * l0) {
        sum += p.position[i].y();
        ++n;
      }
    return sum / n;
  };
  const auto inside = [&] {  // mean distance to the nearest neighbour below the top 3 rows
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != ParticleKind::Fluid || p.position[i].y() > 7 * l0) continue;
      double m = 1e300;
      for (std::size_t j = 0; j < p.size(); ++j)
        if (j != i) m = std::min(m, d.minimumImage(p.position[j] - p.position[i]).norm());
      sum += m;
      ++n;
    }
    return sum / n;
  };
  const double before = topHeight(), nearestBefore = inside();
  long shifted = 0;
  for (int s = 0; s < 30; ++s) shifted += shiftOnce(p, d, 2.0, 0.2, true).shifted;
  const double after = topHeight(), nearestAfter = inside();
  std::printf("shifting: the top row's mean height %.4f -> %.4f l0; nearest neighbour inside %.3f -> %.3f l0\n",
              before, after, nearestBefore, nearestAfter);
  EXPECT_LT(std::abs(after - before), 0.03 * l0);
  EXPECT_GT(nearestAfter, nearestBefore + 0.03 * l0);
}

// Over the same travel, two steps of dt / 2 shift as far as one step of dt (D ~ |u| dt):
// shifting is a diffusion in the distance flowed, not a fixed amount a step.
TEST(ParticleShifting, ShiftsAsFarAtHalfTheTimeStep) {
  Domain d;
  ParticleSet once = jitteredBox(20, 0.25, Vec2(1, 0), d);
  ParticleSet twice = once;
  const std::vector<Vec2> start = once.position;
  shiftOnce(once, d, 2.0, 0.05);
  shiftOnce(twice, d, 2.0, 0.025);
  shiftOnce(twice, d, 2.0, 0.025);
  double a = 0.0, b = 0.0;
  for (std::size_t i = 0; i < start.size(); ++i) {
    a += d.minimumImage(once.position[i] - start[i]).norm();
    b += d.minimumImage(twice.position[i] - start[i]).norm();
  }
  std::printf("shifting: mean shift %.5f l0 in one step, %.5f in two half steps\n", a / start.size(),
              b / start.size());
  EXPECT_GT(a, 0.0);
  EXPECT_NEAR(b / a, 1.0, 0.05);
}

}  // namespace fibermps
