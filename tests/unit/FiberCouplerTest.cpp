// The rigid stage on its own (no fluid): fibers whose particles are moved by a prescribed
// provisional displacement, then made rigid and collided by Bullet.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "core/Segment.h"
#include "rigid/FiberCoupler.h"

namespace fibermps {
namespace {

constexpr double kL0 = 0.25e-3;

struct Rig {
  FiberSet fibers;
  ParticleSet particles;
  Domain domain;
  Rig() {
    fibers.density = 2540;
    fibers.spacing = kL0;
    domain.lo = Vec2(-1, -1);
    domain.hi = Vec2(1, 1);
  }
  void add(int count, const Vec2& centre, double angleDeg, const Vec2& velocity = Vec2::Zero(),
           double angularVelocity = 0.0) {
    Fiber f;
    f.count = count;
    f.centre = centre;
    f.angle = angleDeg * M_PI / 180;
    f.velocity = velocity;
    f.angularVelocity = angularVelocity;
    f.firstId = particles.nextId;
    for (int k = 0; k < count; ++k) {
      const Vec2 r = fibers.offset(f, k);
      particles.add(centre + r, ParticleKind::Fiber, velocity + angularVelocity * Vec2(-r.y(), r.x()),
                    static_cast<int>(fibers.size()));
    }
    fibers.fibers.push_back(f);
  }
  // Free flight: each particle moves on with its velocity (what the fluid step would do
  // without any fluid).
  void drift(double dt) {
    for (std::size_t i = 0; i < particles.size(); ++i) particles.position[i] += dt * particles.velocity[i];
  }
  Vec2 end(const Fiber& f, int k) const { return f.centre + fibers.offset(f, k); }
};

double fiberDistance(const Rig& rig, const Fiber& f, const Fiber& g) {
  const Vec2 a = rig.end(f, 0), b = rig.end(f, f.count - 1), c = rig.end(g, 0), d = rig.end(g, g.count - 1);
  return segmentSegmentDistance(a, b, c, d);
}

Vec2 momentum(const FiberSet& s) {
  Vec2 p = Vec2::Zero();
  for (const Fiber& f : s.fibers) p += s.mass(f) * f.velocity;
  return p;
}
double angularMomentum(const FiberSet& s) {
  double l = 0.0;
  for (const Fiber& f : s.fibers)
    l += s.mass(f) * (f.centre.x() * f.velocity.y() - f.centre.y() * f.velocity.x()) +
         s.inertia(f) * f.angularVelocity;
  return l;
}

TEST(FiberCoupler, UniformFlowTranslatesWithoutRotatingOrDeforming) {
  Rig rig;
  rig.add(10, Vec2(0.3e-3, -0.2e-3), 35.0, Vec2(0.4, -0.25));
  FiberCoupler coupler(rig.fibers, {}, rig.domain);
  std::vector<double> distance0;
  for (int k = 1; k < 10; ++k) distance0.push_back((rig.particles.position[k] - rig.particles.position[0]).norm());
  const double dt = 1e-5;
  for (int s = 0; s < 1000; ++s) {
    for (std::size_t i = 0; i < rig.particles.size(); ++i) rig.particles.position[i] += dt * Vec2(0.4, -0.25);
    coupler.apply(rig.particles, dt);
  }
  for (int k = 1; k < 10; ++k)
    EXPECT_NEAR((rig.particles.position[k] - rig.particles.position[0]).norm(), distance0[k - 1], 1e-12 * distance0[k - 1]);
  EXPECT_NEAR(rig.fibers.fibers[0].angle, 35.0 * M_PI / 180, 1e-12);
  EXPECT_NEAR(rig.fibers.fibers[0].centre.x(), 0.3e-3 + 0.4 * 1e-2, 1e-12);
  EXPECT_NEAR(rig.fibers.fibers[0].centre.y(), -0.2e-3 - 0.25 * 1e-2, 1e-12);
  EXPECT_LT(coupler.stats().maxOutOfPlane, 1e-15);
}

TEST(FiberCoupler, PureRotationTurnsTheFiberAtTheFluidsAngularVelocity) {
  Rig rig;
  const Vec2 c(0.1e-3, 0.2e-3);
  rig.add(6, c, 20.0);
  FiberCoupler coupler(rig.fibers, {}, rig.domain);
  const double omega = -250.0, dt = 1e-5;
  for (int s = 0; s < 200; ++s) {
    // The fluid rotates rigidly about the fiber's centre: u = omega x (r - c).
    for (std::size_t i = 0; i < rig.particles.size(); ++i) {
      const Vec2 r = rig.particles.position[i] - c;
      rig.particles.position[i] += dt * omega * Vec2(-r.y(), r.x());
    }
    coupler.apply(rig.particles, dt);
    ASSERT_NEAR(rig.fibers.fibers[0].angularVelocity, omega, 1e-9 * std::abs(omega));
  }
  EXPECT_NEAR(rig.fibers.fibers[0].angle, (20.0 * M_PI / 180) + omega * 200 * dt, 1e-9);
  EXPECT_NEAR((rig.fibers.fibers[0].centre - c).norm(), 0.0, 1e-15);
}

// With the flow around it given, a fiber turns by Jeffery's equation for its r_e, whatever
// its own particles did; the translation still comes from them (Eq. 11).
TEST(FiberCoupler, TurnsByJefferysEquationInTheFlowAroundIt) {
  Mat2 shear;
  shear << 0.0, 500.0, 0.0, 0.0;
  for (double re : {4.0, 10.0, double(INFINITY)}) {
    Rig rig;
    rig.fibers.equivalentAspectRatio = re;
    rig.add(4, Vec2::Zero(), 30.0);
    FiberCoupler coupler(rig.fibers, {}, rig.domain);
    const double dt = 1e-6;
    const Vec2 shift(0.2, -0.1);
    for (std::size_t i = 0; i < rig.particles.size(); ++i) rig.particles.position[i] += dt * shift;
    const double angle = rig.fibers.fibers[0].angle;
    coupler.apply(rig.particles, dt, {AmbientFlow{shear, true}});
    const double expected = jefferyRate(shear, shapeFactor(re)).turn(angle, dt) / dt;
    EXPECT_NEAR(rig.fibers.fibers[0].angularVelocity, expected, 1e-9 * 500) << "r_e " << re;
    EXPECT_NEAR((rig.fibers.fibers[0].velocity - shift).norm(), 0.0, 1e-9) << "r_e " << re;
  }
  // r_e 4 turns slower than a line at 30 degrees: -500/17 (16 sin^2 + cos^2) against -500 sin^2.
  EXPECT_NEAR(jefferyRate(shear, shapeFactor(4.0)).at(M_PI / 6), -500.0 / 17 * (16 * 0.25 + 0.75), 1e-9);
}

// The paper's Eq. 11-12 as printed: the fiber turns with the rigid fit to its own
// particles, whatever the flow fitted around it says.
TEST(FiberCoupler, ParticleFitTurnsWithItsOwnParticlesNotTheFlowAroundIt) {
  Mat2 shear;
  shear << 0.0, 500.0, 0.0, 0.0;
  Rig rig;
  rig.fibers.rotation = FiberRotation::ParticleFit;
  const Vec2 c(0.1e-3, 0.2e-3);
  rig.add(4, c, 30.0);
  FiberCoupler coupler(rig.fibers, {}, rig.domain);
  const double omega = 120.0, dt = 1e-6;
  for (std::size_t i = 0; i < rig.particles.size(); ++i) {
    const Vec2 r = rig.particles.position[i] - c;
    rig.particles.position[i] += dt * omega * Vec2(-r.y(), r.x());
  }
  coupler.apply(rig.particles, dt, {AmbientFlow{shear, true}});
  EXPECT_NEAR(rig.fibers.fibers[0].angularVelocity, omega, 1e-9 * omega);  // Jeffery: -125 rad/s
}

// A rigidly rotating flow turns a fiber of any r_e at the fluid's rate.
TEST(FiberCoupler, RigidRotationOfTheFlowAroundItTurnsItRigidly) {
  Mat2 rotation;
  rotation << 0.0, 250.0, -250.0, 0.0;
  Rig rig;
  rig.fibers.equivalentAspectRatio = 4.0;
  rig.add(4, Vec2::Zero(), 70.0);
  FiberCoupler coupler(rig.fibers, {}, rig.domain);
  coupler.apply(rig.particles, 1e-6, {AmbientFlow{rotation, true}});
  EXPECT_NEAR(rig.fibers.fibers[0].angularVelocity, -250.0, 1e-9 * 250);
}

void collide(Rig& rig, int steps, double dt, double& closest) {
  FiberCoupler coupler(rig.fibers, {}, rig.domain);
  const Vec2 p0 = momentum(rig.fibers);
  const double l0 = angularMomentum(rig.fibers);
  closest = 1e300;
  double worstL = 0.0, worstP = 0.0;
  for (int s = 0; s < steps; ++s) {
    rig.drift(dt);
    coupler.apply(rig.particles, dt);
    closest = std::min(closest, fiberDistance(rig, rig.fibers.fibers[0], rig.fibers.fibers[1]));
    worstP = std::max(worstP, (momentum(rig.fibers) - p0).norm() / p0.norm());
    worstL = std::max(worstL, std::abs(angularMomentum(rig.fibers) / l0 - 1.0));
    ASSERT_NEAR((momentum(rig.fibers) - p0).norm(), 0.0, 1e-9 * p0.norm() + 1e-20) << "step " << s;
    ASSERT_NEAR(angularMomentum(rig.fibers), l0, 1e-4 * std::abs(l0)) << "step " << s;
  }
  EXPECT_GT(coupler.stats().maxContacts, 0) << "the fibers never touched";
  std::cout << "closest approach " << closest / kL0 << " diameters, momentum error " << worstP
            << ", angular momentum error " << worstL << " (relative)\n";
}

TEST(FiberCoupler, HeadOnCollisionNeitherOverlapsNorLosesMomentum) {
  Rig rig;
  rig.add(4, Vec2(-3 * kL0, 1e-3), 90.0, Vec2(0.5, 0.0));
  rig.add(4, Vec2(3 * kL0, 1e-3), 90.0, Vec2(-0.3, 0.0));
  double closest = 0.0;
  collide(rig, 400, 1e-5, closest);
  EXPECT_GE(closest, 0.98 * kL0);  // diameter l0: overlap below 2 % of it
  // Restitution 0: afterwards they move together in x.
  EXPECT_NEAR(rig.fibers.fibers[0].velocity.x(), rig.fibers.fibers[1].velocity.x(), 1e-3);
}

TEST(FiberCoupler, GlancingCollisionNeitherOverlapsNorLosesMomentum) {
  Rig rig;
  rig.add(10, Vec2(-6 * kL0, 0.8 * kL0), 0.0, Vec2(0.6, 0.0));
  rig.add(10, Vec2(6 * kL0, -0.6 * kL0), 25.0, Vec2(-0.4, 0.05), 30.0);
  double closest = 0.0;
  collide(rig, 600, 1e-5, closest);
  EXPECT_GE(closest, 0.98 * kL0);
  EXPECT_GT(std::abs(rig.fibers.fibers[0].angularVelocity), 1.0) << "a glancing hit must turn the fiber";
}

TEST(FiberCoupler, FiberDrivenAtAWallDoesNotPassThroughIt) {
  // Pushed on at 0.3 l0 per step (more than the Courant step allows a particle) for 100
  // steps, as a flow towards the wall would; the fiber's end meets the wall first.
  Rig rig;
  const Vec2 push(0.0, -0.75);
  rig.add(4, Vec2(0, 3 * kL0), 30.0, push);
  WallSlab floor;
  floor.a = Vec2(-5e-3, 0);
  floor.b = Vec2(5e-3, 0);
  floor.normal = Vec2(0, 1);
  floor.thickness = floor.reachA = floor.reachB = 3 * kL0;
  FiberCoupler coupler(rig.fibers, {floor}, rig.domain);
  const double dt = 1e-4;
  for (int s = 0; s < 100; ++s) {
    for (std::size_t i = 0; i < rig.particles.size(); ++i) rig.particles.position[i] += dt * push;
    coupler.apply(rig.particles, dt);
    for (std::size_t i = 0; i < rig.particles.size(); ++i)
      // The surface is at y = 0 and a particle's radius is l0 / 2: overlap under 10 % of l0.
      ASSERT_GT(rig.particles.position[i].y(), 0.4 * kL0) << "step " << s << ": a particle entered the wall, y = " << rig.particles.position[i].y() / kL0 << " l0";
  }
  EXPECT_LT(rig.fibers.fibers[0].centre.y(), 1.5 * kL0) << "the push should have brought it to the wall";
}

}  // namespace
}  // namespace fibermps
