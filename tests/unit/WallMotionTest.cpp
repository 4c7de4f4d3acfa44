// Prescribed wall motion: constant-velocity walls, and a piston that moves and returns.
#include <gtest/gtest.h>

#include <cmath>

#include "mps/WallMotion.h"

namespace fibermps {

// Position along the stroke of a reciprocating wall at time t: a triangle wave.
static double triangle(double t, double speed, double stroke) {
  const double period = 2 * stroke / speed;
  const double phase = std::fmod(t, period) * speed;
  return phase <= stroke ? phase : 2 * stroke - phase;
}

TEST(WallMotion, PistonMovesItsStrokeAndReturnsLandingOnEachTurn) {
  ParticleSet p;
  p.add(Vec2(0, 0), ParticleKind::Wall, Vec2(0.5, 0));      // reciprocating
  p.add(Vec2(0, 1), ParticleKind::DummyWall, Vec2(0.5, 0));  // same wall
  p.add(Vec2(0, 2), ParticleKind::Wall, Vec2(0, -0.2));      // constant velocity
  p.add(Vec2(0, 3), ParticleKind::Fluid, Vec2(1, 1));        // not a wall: untouched
  WallMotion motion(p, {{{0, 1}, Vec2(0.5, 0), 0.02}});
  ASSERT_TRUE(motion.any());
  const double dt = 0.0017;  // not a divisor of the 0.04 s half period
  for (int s = 1; s <= 200; ++s) {
    motion.apply(p, dt);
    const double expected = triangle(s * dt, 0.5, 0.02);
    ASSERT_NEAR(p.position[0].x(), expected, 1e-12) << "step " << s;
    ASSERT_NEAR(p.position[1].x(), expected, 1e-12);
    ASSERT_NEAR(motion.offset(0), expected, 1e-12);
    // Moving out while the phase is in its first half, back in the second.
    const bool outward = std::fmod(s * dt, 0.08) < 0.04;
    if (std::abs(std::fmod(s * dt, 0.04)) > 1e-9) {
      ASSERT_EQ(p.velocity[0].x() > 0, outward) << "step " << s;
    }
  }
  EXPECT_NEAR(p.position[2].y(), 2 - 0.2 * 200 * dt, 1e-12);
  EXPECT_EQ(p.position[3], Vec2(0, 3));
}

TEST(WallMotion, NothingMovesWithoutMovingWalls) {
  ParticleSet p;
  p.add(Vec2(0, 0), ParticleKind::Wall);
  p.add(Vec2(1, 0), ParticleKind::Fluid, Vec2(1, 0));
  WallMotion motion(p, {});
  EXPECT_FALSE(motion.any());
}

}  // namespace fibermps
