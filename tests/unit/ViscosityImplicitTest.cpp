// The implicit viscous solve with rigid fibers: CHOLMOD's split solve (one factor of K for
// both layers, conjugate gradients on the fibers' rotations) against the whole coupled
// matrix solved by conjugate gradients to round-off; and the pair term along each pair
// (fluid.viscous_term "stress"), one whole system for every solver.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <random>

#include "core/CellGrid.h"
#include "core/FiberSet.h"
#include "mps/ViscosityImplicit.h"

namespace fibermps {
namespace {

constexpr double kL0 = 1e-3;

// Resin in Couette shear (100 1/s, with noise) in a box of walls (3 layers) that move with
// it, and four fibers: at 27 deg, along y, at 45 deg, and one parallel to the first 4 l0
// above it. (A fiber along x would hardly turn: a rigid line in shear along it does not.)
struct ShearedFibers {
  ParticleSet particles;
  FiberSet fibers;
  Domain domain;
  Kernel kernel = makeKernel(kL0, 2.1);
  NeighbourList list;
  ShearedFibers() {
    fibers.density = 2540;
    fibers.spacing = kL0;
    const struct { Vec2 centre; double angle; } placed[] = {
        {{6.5e-3, 1.5e-3}, 0.15 * M_PI}, {{14.5e-3, 7e-3}, 0.5 * M_PI}, {{8e-3, 9e-3}, 0.25 * M_PI}, {{6.5e-3, 2.5e-3}, 0.15 * M_PI}};
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> noise(-0.02, 0.02);
    const auto flow = [&](const Vec2& p) { return Vec2(100.0 * p.y() + noise(rng), noise(rng)); };
    for (const auto& f : placed) {
      Fiber fiber;
      fiber.firstId = static_cast<int>(particles.size());
      fiber.count = 4;
      fiber.centre = f.centre;
      fiber.angle = f.angle;
      fiber.velocity = flow(f.centre);
      fiber.angularVelocity = -50.0;
      const int id = static_cast<int>(fibers.size());
      fibers.fibers.push_back(fiber);
      for (int k = 0; k < 4; ++k) {
        const Vec2 p = f.centre + fibers.offset(fiber, k);
        particles.add(p, ParticleKind::Fiber, fiber.velocity + fiber.angularVelocity * Vec2(-(p - f.centre).y(), (p - f.centre).x()), id);
      }
    }
    const std::size_t fiberParticles = particles.size();
    for (int j = -3; j < 17; ++j)
      for (int i = -3; i < 23; ++i) {
        const Vec2 p((i + 0.5) * kL0, (j + 0.5) * kL0);
        const int depth = std::max({-j, j - 13, -i, i - 19});  // > 0: in the wall, 3 layers
        if (depth > 0) {
          particles.add(p, depth == 1 ? ParticleKind::Wall : ParticleKind::DummyWall, Vec2(100.0 * std::clamp(p.y(), 0.0, 14 * kL0), 0));
          continue;
        }
        bool covered = false;
        for (std::size_t q = 0; q < fiberParticles; ++q) covered |= (particles.position[q] - p).norm() < 0.7 * kL0;
        if (!covered) particles.add(p, ParticleKind::Fluid, flow(p));
      }
    findNeighbours();
  }
  void findNeighbours() {
    CellGrid grid;
    grid.build(particles.position, domain, kernel.re);
    grid.findNeighbours(particles.position, domain, kernel.re, list);
  }
  Neighbourhood neighbourhood() const { return {particles.position, list, kernel, domain}; }
};

double fastest(const std::vector<Vec2>& v) {
  double m = 0.0;
  for (const Vec2& x : v) m = std::max(m, x.norm());
  return m;
}

double largestDifference(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).norm());
  return worst;
}

// Two solves of one assembly of the sheared fibers (nu dt / l0^2 = 100, as in the molds),
// the second with a pressure-like push that varies along the fibers, as Uzawa's are.
struct TwoSolves {
  ImplicitViscosityReport first, second;
  std::vector<Vec2> velocity;  // after the second
};

TwoSolves solveTwice(const ShearedFibers& scene, const LinearSolverOptions& options,
                     ViscousTerm term = ViscousTerm::Laplacian) {
  const double nu = 200.0 / 900.0, dt = 4.5e-4;
  std::vector<Vec2> extra(scene.particles.size());
  for (std::size_t i = 0; i < extra.size(); ++i)
    extra[i] = Vec2(200.0 * std::sin(900.0 * scene.particles.position[i].y()), -150.0);
  ParticleSet particles = scene.particles;
  ImplicitViscosity viscosity(options, term);
  viscosity.setFibers(&scene.fibers, 900.0);
  viscosity.assemble(particles, scene.neighbourhood(), nu, Vec2::Zero(), dt);
  TwoSolves out;
  out.first = viscosity.solve(particles);
  if (out.first.ok) out.second = viscosity.solve(particles, &extra);
  out.velocity = particles.velocity;
  return out;
}

}  // namespace

TEST(ImplicitViscosity, SplitSolveWithFibersMatchesTheCoupledMatrix) {
  ShearedFibers scene;
  std::vector<Vec2> velocity[2];
  const LinearSolverKind solvers[2] = {LinearSolverKind::Cholmod, LinearSolverKind::ConjugateGradient};
  for (int s = 0; s < 2; ++s) {
    const TwoSolves run = solveTwice(scene, {solvers[s], 1e-13, 100000});
    ASSERT_TRUE(run.first.ok) << nameOf(solvers[s]);
    ASSERT_TRUE(run.second.ok) << run.second.message;
    EXPECT_EQ(run.second.rigidFibers, 4u);
    velocity[s] = run.velocity;
  }
  const double scale = fastest(velocity[1]);
  // The fibers turn, and their turning is far above the tolerance asked for here.
  for (int f = 0; f < 4; ++f) {
    const Vec2 spread = velocity[1][4 * f + 3] - velocity[1][4 * f];
    EXPECT_GT(spread.norm(), 1e-2 * scale) << "fiber " << f;
  }
  // The rotations settle to 1e-4 of the fastest velocity at the fibers' ends (D^-1 r, which
  // can underestimate the error by up to 2x): 1e-3 holds with a margin.
  EXPECT_LT(largestDifference(velocity[0], velocity[1]), 1e-3 * scale);
}

// The whole rigid-fiber system (both components and the rotations' rows) through hypre's
// multigrid against CHOLMOD's split solve, as the last test compares CG.
TEST(ImplicitViscosity, MultigridWithFibersMatchesCholmod) {
  if (!multigridAvailable()) GTEST_SKIP() << "built without hypre";
  ShearedFibers scene;
  std::vector<Vec2> velocity[2];
  const LinearSolverKind solvers[2] = {LinearSolverKind::Cholmod, LinearSolverKind::Multigrid};
  long iterations = 0;
  for (int s = 0; s < 2; ++s) {
    const TwoSolves run = solveTwice(scene, {solvers[s], 1e-12, 500});
    ASSERT_TRUE(run.first.ok) << nameOf(solvers[s]);
    ASSERT_TRUE(run.second.ok) << run.second.message;
    if (s == 1) iterations = run.second.iterations;
    velocity[s] = run.velocity;
  }
  EXPECT_LT(iterations, 40);
  // CHOLMOD's split settles the rotations to 1e-4 (see above).
  EXPECT_LT(largestDifference(velocity[0], velocity[1]), 1e-3 * fastest(velocity[1]));
}

// "auto" chooses between the split solve (a factor) and the whole system (multigrid) once
// per assembly, and keeps to it through the solves of that matrix (a step's Stokes
// iterations): on either side of the crossover it matches CHOLMOD.
TEST(ImplicitViscosity, AutoKeepsItsChoiceThroughTheSolvesOfOneMatrix) {
  ShearedFibers scene;
  const TwoSolves reference = solveTwice(scene, {LinearSolverKind::Cholmod, 1e-12, 500});
  ASSERT_TRUE(reference.first.ok && reference.second.ok) << reference.first.message << reference.second.message;
  const double scale = fastest(reference.velocity);
  for (const double crossover : {1.0, 1e12}) {  // every factor too dear; none
    LinearSolverOptions options{LinearSolverKind::Auto, 1e-12, 500, crossover};
    options.smallestJudged = 0;  // judge this small system as a large one
    const TwoSolves run = solveTwice(scene, options);
    ASSERT_TRUE(run.first.ok) << run.first.message;
    ASSERT_TRUE(run.second.ok) << run.second.message;
    EXPECT_EQ(std::string(run.second.method), crossover < 2.0 ? (multigridAvailable() ? "amg" : "cg") : "cholmod");
    EXPECT_LT(largestDifference(run.velocity, reference.velocity), 1e-3 * scale) << "crossover " << crossover;
  }
}

TEST(ImplicitViscosity, UniformFlowCarriesFibersWithoutTurningThem) {
  // Everything, walls included, moves at one velocity: no pair dissipates, so the solve must
  // return that velocity everywhere and turn no fiber (a sign slip in the rotations'
  // coupling to either layer, or in a wall's share of the right-hand side, shows here).
  ShearedFibers scene;
  const Vec2 uniform(0.3, -0.2);
  for (Vec2& v : scene.particles.velocity) v = uniform;
  for (Fiber& f : scene.fibers.fibers) {
    f.velocity = uniform;
    f.angularVelocity = 0.0;
  }
  for (const ViscousTerm term : {ViscousTerm::Laplacian, ViscousTerm::Stress})
    for (const LinearSolverKind solver : {LinearSolverKind::Cholmod, LinearSolverKind::ConjugateGradient}) {
      ParticleSet particles = scene.particles;
      ImplicitViscosity viscosity({solver, 1e-13, 100000}, term);
      viscosity.setFibers(&scene.fibers, 900.0);
      viscosity.assemble(particles, scene.neighbourhood(), 200.0 / 900.0, Vec2::Zero(), 4.5e-4);
      ASSERT_TRUE(viscosity.solve(particles).ok) << nameOf(solver) << " " << nameOf(term);
      for (std::size_t i = 0; i < particles.size(); ++i)
        EXPECT_LT((particles.velocity[i] - uniform).norm(), 1e-9 * uniform.norm())
            << nameOf(solver) << " " << nameOf(term) << " particle " << i;
    }
}

TEST(ImplicitViscosity, StressTermWithFibersLeavesARigidRotationAlone) {
  // Everything, walls and fibers included, turns as one rigid body: every pair's velocity
  // difference is perpendicular to the pair, so the pair term dissipates nothing and the
  // solve must return the same motion, each fiber still turning at the body's rate. (The
  // Laplacian's w |u_i - u_j|^2 does dissipate a rotation, so it would fail this; so would a
  // wrong arm or sign in the rotations' rows.)
  ShearedFibers scene;
  const Vec2 centre(10e-3, 7e-3), drift(0.05, -0.02);
  const double spin = 40.0;  // 1/s
  const auto rigid = [&](const Vec2& p) -> Vec2 { return drift + spin * Vec2(-(p - centre).y(), (p - centre).x()); };
  for (std::size_t i = 0; i < scene.particles.size(); ++i) scene.particles.velocity[i] = rigid(scene.particles.position[i]);
  for (Fiber& f : scene.fibers.fibers) {
    f.velocity = rigid(f.centre);
    f.angularVelocity = spin;
  }
  const double scale = fastest(scene.particles.velocity);
  for (const LinearSolverKind solver : {LinearSolverKind::Cholmod, LinearSolverKind::ConjugateGradient}) {
    ParticleSet particles = scene.particles;
    ImplicitViscosity viscosity({solver, 1e-13, 100000}, ViscousTerm::Stress);
    viscosity.setFibers(&scene.fibers, 900.0);
    viscosity.assemble(particles, scene.neighbourhood(), 200.0 / 900.0, Vec2::Zero(), 4.5e-4);
    ASSERT_TRUE(viscosity.solve(particles).ok) << nameOf(solver);
    for (std::size_t i = 0; i < particles.size(); ++i)
      EXPECT_LT((particles.velocity[i] - scene.particles.velocity[i]).norm(), 1e-9 * scale)
          << nameOf(solver) << " particle " << i;
  }
  // The Laplacian on the same scene moves the resin by far more than that.
  ParticleSet particles = scene.particles;
  ImplicitViscosity laplacian({LinearSolverKind::Cholmod, 1e-13, 100000});
  laplacian.setFibers(&scene.fibers, 900.0);
  laplacian.assemble(particles, scene.neighbourhood(), 200.0 / 900.0, Vec2::Zero(), 4.5e-4);
  ASSERT_TRUE(laplacian.solve(particles).ok);
  EXPECT_GT(largestDifference(particles.velocity, scene.particles.velocity), 1e-3 * scale);
}

// The pair term with fibers is one whole system: CHOLMOD's factor of it and conjugate
// gradients (and hypre's multigrid) on it agree to their tolerance, and the fibers turn.
TEST(ImplicitViscosity, StressTermWithFibersAgreesAcrossSolvers) {
  ShearedFibers scene;
  std::vector<LinearSolverKind> solvers = {LinearSolverKind::Cholmod, LinearSolverKind::ConjugateGradient};
  if (multigridAvailable()) solvers.push_back(LinearSolverKind::Multigrid);
  std::vector<std::vector<Vec2>> velocity;
  for (const LinearSolverKind solver : solvers) {
    const TwoSolves run = solveTwice(scene, {solver, 1e-12, 100000}, ViscousTerm::Stress);
    ASSERT_TRUE(run.first.ok) << nameOf(solver) << ": " << run.first.message;
    ASSERT_TRUE(run.second.ok) << nameOf(solver) << ": " << run.second.message;
    EXPECT_EQ(run.second.rigidFibers, 4u);
    if (solver == LinearSolverKind::Multigrid) {
      std::printf("pair term with fibers: amg %ld iterations\n", run.second.iterations);
      EXPECT_LT(run.second.iterations, 20);
    }
    velocity.push_back(run.velocity);
  }
  const double scale = fastest(velocity[0]);
  for (int f = 0; f < 4; ++f) {
    const Vec2 spread = velocity[0][4 * f + 3] - velocity[0][4 * f];
    EXPECT_GT(spread.norm(), 1e-2 * scale) << "fiber " << f;
  }
  for (std::size_t s = 1; s < solvers.size(); ++s)
    EXPECT_LT(largestDifference(velocity[0], velocity[s]), 1e-8 * scale) << nameOf(solvers[s]);
}

TEST(ImplicitViscosity, SolveCommutesWithAQuarterTurnOfTheScene) {
  // The same scene turned by 90 deg (positions, velocities, fibers, walls): the solution must
  // be the first one turned. x and y reach the rotations through different blocks (Bx, By),
  // so a slip in either, or in a lever's arm, breaks the symmetry.
  const auto turn = [](const Vec2& v) { return Vec2(-v.y(), v.x()); };
  ShearedFibers scenes[2];
  ParticleSet& turned = scenes[1].particles;
  for (std::size_t i = 0; i < turned.size(); ++i) {
    turned.position[i] = turn(turned.position[i]);
    turned.velocity[i] = turn(turned.velocity[i]);
  }
  for (Fiber& f : scenes[1].fibers.fibers) {
    f.centre = turn(f.centre);
    f.velocity = turn(f.velocity);
    f.angle += 0.5 * M_PI;
  }
  scenes[1].findNeighbours();
  for (const ViscousTerm term : {ViscousTerm::Laplacian, ViscousTerm::Stress})
    for (const LinearSolverKind solver : {LinearSolverKind::Cholmod, LinearSolverKind::ConjugateGradient}) {
      std::vector<Vec2> velocity[2];
      for (int s = 0; s < 2; ++s) {
        ParticleSet particles = scenes[s].particles;
        ImplicitViscosity viscosity({solver, 1e-13, 100000}, term);
        viscosity.setFibers(&scenes[s].fibers, 900.0);
        viscosity.assemble(particles, scenes[s].neighbourhood(), 200.0 / 900.0, Vec2::Zero(), 4.5e-4);
        ASSERT_TRUE(viscosity.solve(particles).ok) << nameOf(solver);
        velocity[s] = particles.velocity;
      }
      const double scale = fastest(velocity[0]);
      // CG to 1e-13; the split's rotations to 1e-4; the stress term's factor of the whole system to round-off
      const bool split = solver == LinearSolverKind::Cholmod && term == ViscousTerm::Laplacian;
      const double tolerance = split ? 1e-3 : 1e-8;
      for (std::size_t i = 0; i < velocity[0].size(); ++i)
        EXPECT_LT((velocity[1][i] - turn(velocity[0][i])).norm(), tolerance * scale)
            << nameOf(solver) << " " << nameOf(term) << " particle " << i;
    }
}

}  // namespace fibermps
