// UnknownSet tells a solver when a system's rows stand for other particles than the last
// system's: particles re-sorted, one swapped for another, or one more; not when the same
// particles come in the same order.
#include <gtest/gtest.h>

#include "mps/UnknownSet.h"

namespace fibermps {
namespace {

struct CountingSolver final : LinearSolver {
  int changes = 0;
  const char* name() const override { return "counting"; }
  void unknownsChanged() override { ++changes; }
  SolveReport solve(const SparseMatrix&, const Eigen::VectorXd&, Eigen::VectorXd&) override { return {}; }
};

}  // namespace

TEST(UnknownSet, TellsTheSolverWhenTheRowsStandForOtherParticles) {
  ParticleSet particles;
  for (int i = 0; i < 6; ++i) particles.add(Vec2(i, 0.0), ParticleKind::Fluid);
  CountingSolver solver;
  UnknownSet unknowns;
  unknowns.update(particles, {0, 1, 2, 3}, solver);
  EXPECT_EQ(solver.changes, 1);  // the first system
  unknowns.update(particles, {0, 1, 2, 3}, solver);
  EXPECT_EQ(solver.changes, 1);
  unknowns.update(particles, {0, 1, 2, 4}, solver);  // as many rows, another particle
  EXPECT_EQ(solver.changes, 2);
  particles.reorder({5, 4, 3, 2, 1, 0});  // the same indices, other particles
  unknowns.update(particles, {0, 1, 2, 4}, solver);
  EXPECT_EQ(solver.changes, 3);
  unknowns.update(particles, {0, 1, 2, 4, 5}, solver);
  EXPECT_EQ(solver.changes, 4);
}

}  // namespace fibermps
