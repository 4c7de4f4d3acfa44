// The 2D-constrained Bullet world: SI units in and out, motion stays in the plane.
#include <gtest/gtest.h>

#include <cmath>

#include "rigid/BulletWorld2D.h"

namespace fibermps {

TEST(BulletWorld2D, ImpulsesGiveSIVelocities) {
  const double l0 = 0.25e-3;
  BulletWorld2D world(l0);
  RigidPose start;
  start.position = Vec2(1e-3, 2e-3);
  start.angle = 0.3;
  const double mass = 1e-6, inertia = 2e-13;
  const int rod = world.addRod(start, 3 * l0, 0.5 * l0, mass, inertia);
  const double dt = 1e-4, force = 1e-6, torque = 1e-12;
  // The impulse of a force over dt: then v = F/m dt, x = x0 + v dt (semi-implicit Euler).
  world.applyImpulse(rod, dt * Vec2(force, -2 * force), dt * torque);
  world.step(dt);
  const RigidPose p = world.pose(rod);
  EXPECT_NEAR(p.velocity.x(), force / mass * dt, 1e-9 * force / mass * dt);
  EXPECT_NEAR(p.velocity.y(), -2 * force / mass * dt, 1e-9 * force / mass * dt);
  EXPECT_NEAR(p.position.x(), 1e-3 + force / mass * dt * dt, 1e-12);
  EXPECT_NEAR(p.angularVelocity, torque / inertia * dt, 1e-9 * torque / inertia * dt);
  EXPECT_NEAR(p.angle, 0.3 + torque / inertia * dt * dt, 1e-9);
}

TEST(BulletWorld2D, FreeRodStaysInThePlaneAndKeepsItsMotion) {
  const double l0 = 0.25e-3;
  BulletWorld2D world(l0);
  RigidPose start;
  start.velocity = Vec2(0.5, -0.2);
  start.angularVelocity = 300.0;
  const int rod = world.addRod(start, 3 * l0, 0.5 * l0, 1e-6, 2e-13);
  for (int s = 0; s < 5000; ++s) world.step(1e-5);
  const RigidPose p = world.pose(rod);
  EXPECT_NEAR(p.position.x(), 0.5 * 0.05, 1e-9);
  EXPECT_NEAR(p.position.y(), -0.2 * 0.05, 1e-9);
  EXPECT_NEAR(p.angularVelocity, 300.0, 1e-9);
  EXPECT_NEAR(std::remainder(p.angle - 300.0 * 0.05, 2 * M_PI), 0.0, 1e-6);
  EXPECT_LT(world.outOfPlaneDrift(), 1e-12);
}

}  // namespace fibermps
