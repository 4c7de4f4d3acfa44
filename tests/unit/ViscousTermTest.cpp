// The implicit predictor's two viscous terms on a square lattice, away from its edges:
// the Laplacian (Eq. 4) gives lap u; the pair term along each pair's direction gives
// lap u + 2 grad div u, to the lattice's anisotropy (its fourth moments are not
// isotropic: about 15 % on the mixed terms at re = 2.1 l0).
#include <gtest/gtest.h>

#include "core/CellGrid.h"
#include "mps/ViscosityImplicit.h"

namespace fibermps {
namespace {

constexpr double kL0 = 1e-3;

// (u* - u) / (nu dt) at the lattice's centre particle for the field u(x), x from the centre.
Vec2 viscousTermAtTheCentre(ViscousTerm term, Vec2 (*field)(const Vec2&)) {
  ParticleSet particles;
  const int half = 10;
  int centre = -1;
  for (int j = -half; j <= half; ++j)
    for (int i = -half; i <= half; ++i) {
      const Vec2 x(i * kL0, j * kL0);
      if (i == 0 && j == 0) centre = static_cast<int>(particles.size());
      particles.add(x, ParticleKind::Fluid, field(x / kL0) * kL0);
    }
  const Kernel kernel = makeKernel(kL0, 2.1);
  const Domain domain;
  CellGrid grid;
  NeighbourList list;
  grid.build(particles.position, domain, kernel.re);
  grid.findNeighbours(particles.position, domain, kernel.re, list);
  LinearSolverOptions options;
  options.kind = LinearSolverKind::Cholmod;
  ImplicitViscosity viscosity(options, term);
  const double nu = 1e-3, dt = 1e-6;  // nu dt / l0^2 = 1e-3: u* - u is dt nu times the term
  const Vec2 before = particles.velocity[centre];
  viscosity.assemble(particles, {particles.position, list, kernel, domain}, nu, Vec2::Zero(), dt);
  const ImplicitViscosityReport report = viscosity.solve(particles);
  EXPECT_TRUE(report.ok) << report.message;
  // The field is in units of l0: its second derivatives are 1 / l0 in m/s per m^2.
  return (particles.velocity[centre] - before) * kL0 / (nu * dt);
}

Vec2 xSquared(const Vec2& x) { return Vec2(x.x() * x.x(), 0.0); }
Vec2 ySquared(const Vec2& x) { return Vec2(x.y() * x.y(), 0.0); }
Vec2 xTimesY(const Vec2& x) { return Vec2(0.0, x.x() * x.y()); }
Vec2 shear(const Vec2& x) { return Vec2(x.y(), 0.3 * x.x()); }

TEST(ViscousTerm, LaplacianIsExactForQuadraticsOnALattice) {
  const Vec2 a = viscousTermAtTheCentre(ViscousTerm::Laplacian, xSquared);
  const Vec2 b = viscousTermAtTheCentre(ViscousTerm::Laplacian, xTimesY);
  EXPECT_NEAR(a.x(), 2.0, 1e-3);
  EXPECT_NEAR(a.y(), 0.0, 1e-3);
  EXPECT_NEAR(b.norm(), 0.0, 1e-3);  // lap (0, xy) = 0
}

TEST(ViscousTerm, StressTermAddsTwiceTheGradientOfTheDivergence) {
  // lap u + 2 grad div u: (x^2, 0) -> (2 + 4, 0); (y^2, 0) -> (2, 0); (0, xy) -> (2, 0),
  // where the Laplacian gives (2, 0), (2, 0) and (0, 0).
  const Vec2 a = viscousTermAtTheCentre(ViscousTerm::Stress, xSquared);
  const Vec2 b = viscousTermAtTheCentre(ViscousTerm::Stress, ySquared);
  const Vec2 c = viscousTermAtTheCentre(ViscousTerm::Stress, xTimesY);
  std::printf("stress term on the lattice: (x^2, 0) -> (%.3f, %.3f), (y^2, 0) -> (%.3f, %.3f), (0, xy) -> (%.3f, %.3f)\n",
              a.x(), a.y(), b.x(), b.y(), c.x(), c.y());
  EXPECT_NEAR(a.x(), 6.0, 0.1 * 6.0);
  EXPECT_NEAR(b.x(), 2.0, 0.2 * 2.0);
  EXPECT_NEAR(c.x(), 2.0, 0.2 * 2.0);
  EXPECT_NEAR(a.y(), 0.0, 1e-3);
  EXPECT_NEAR(b.y(), 0.0, 1e-3);
  EXPECT_NEAR(c.y(), 0.0, 1e-3);
}

TEST(ViscousTerm, StressTermLeavesALinearFlowAlone) {
  const Vec2 a = viscousTermAtTheCentre(ViscousTerm::Stress, shear);
  EXPECT_NEAR(a.norm(), 0.0, 1e-3);
}

}  // namespace
}  // namespace fibermps
