#include "rigid/FiberCoupler.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/Jeffery.h"
#include "rigid/BulletWorld2D.h"

namespace fibermps {
namespace {
constexpr int kSubsteps = 8;
}

FiberCoupler::FiberCoupler(FiberSet& fibers, const std::vector<WallSlab>& walls, const Domain& domain)
    : fibers_(fibers), domain_(domain), walls_(walls), lambda_(shapeFactor(fibers.equivalentAspectRatio)) {
  for (int a = 0; a < 2; ++a) imagesPerFiber_ += domain.periodic[a] ? 1 : 0;
  buildWorld();
}

void FiberCoupler::buildWorld() {
  world_ = std::make_unique<BulletWorld2D>(fibers_.spacing);
  // Bullet finds one contact point per capsule pair and step: fibers side by side, pushed
  // together by the fluid every step, scissored into each other by 20 % of a diameter.
  // Substeps find the contact again as the fibers turn; eight keep the 40 % dense pack's
  // fibers at least 0.978 diameters apart (seeds 1-40, scenes/README.md), and more do not
  // do better.
  world_->setSubsteps(kSubsteps);
  addBodies();
  for (const WallSlab& w : walls_) {
    // The slab reaches past the ends of its segment where that closes a corner.
    const Vec2 along = (w.b - w.a).normalized();
    const Vec2 centre = 0.5 * (w.a + w.b) + 0.5 * (w.reachB - w.reachA) * along - 0.5 * w.thickness * w.normal;
    const Vec2 half(0.5 * ((w.b - w.a).norm() + w.reachA + w.reachB), 0.5 * w.thickness);
    world_->addStaticBox(centre, half, std::atan2(along.y(), along.x()));
  }
}

FiberCoupler::~FiberCoupler() = default;

void FiberCoupler::addBodies() {
  const double radius = 0.5 * fibers_.spacing;
  // Contacts combine two bodies' friction as a product: sqrt on each gives the scene's
  // value between fibers, and against walls (which carry 1).
  const double friction = std::sqrt(fibers_.friction);
  for (std::size_t f = world_->bodyCount(); f < fibers_.size(); ++f) {
    const Fiber& fiber = fibers_.fibers[f];
    RigidPose pose;
    pose.position = fiber.centre;
    pose.angle = fiber.angle;
    pose.velocity = fiber.velocity;
    pose.angularVelocity = fiber.angularVelocity;
    const int body = world_->addRod(pose, fibers_.length(fiber), radius, fibers_.mass(fiber), fibers_.inertia(fiber));
    world_->setFriction(body, friction);
    world_->enableSweptCollision(body, radius);
    // Bullet has no periodic boundaries: each fiber gets a kinematic image per periodic
    // axis on the far side, so fibers meet across the seam too.
    for (int g = 0; g < imagesPerFiber_; ++g) world_->addImage(body);
  }
}

void FiberCoupler::placeImages() {
  for (std::size_t f = 0; f < static_cast<std::size_t>(world_->bodyCount()); ++f) {
    const Fiber& fiber = fibers_.fibers[f];
    int image = static_cast<int>(f) * imagesPerFiber_;
    for (int a = 0; a < 2; ++a) {
      if (!domain_.periodic[a]) continue;
      Vec2 offset = Vec2::Zero();
      const double middle = 0.5 * (domain_.lo[a] + domain_.hi[a]);
      offset[a] = fiber.centre[a] < middle ? domain_.length(a) : -domain_.length(a);
      world_->setImageOffset(image++, offset);
    }
  }
}

void FiberCoupler::apply(ParticleSet& particles, double dt, const std::vector<AmbientFlow>& flow) {
  // Fibers inserted during this step (the inflow) have no provisional displacement yet:
  // they keep their pose and join from the next step.
  const std::size_t count = world_->bodyCount();
  displacementSum_.assign(count, Vec2::Zero());
  turnSum_.assign(count, 0.0);
  // Eq. 11-12 from each particle's displacement relative to its rigid place at step k.
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const int f = particles.fiberId[i];
    if (f < 0 || f >= static_cast<int>(count)) continue;
    const Fiber& fiber = fibers_.fibers[f];
    const Vec2 r = fibers_.offset(fiber, particles.id[i] - fiber.firstId);
    const Vec2 moved = domain_.minimumImage(particles.position[i] - (fiber.centre + r));
    displacementSum_[f] += moved;
    turnSum_[f] += r.x() * moved.y() - r.y() * moved.x();
  }
  for (std::size_t f = 0; f < count; ++f) {
    const Fiber& fiber = fibers_.fibers[f];
    const double mass = fibers_.mass(fiber), inertia = fibers_.inertia(fiber);
    const Vec2 velocity = displacementSum_[f] / (fiber.count * dt);
    double angularVelocity = turnSum_[f] * fibers_.particleMass() / (inertia * dt);
    // The rotation: Eq. 12 on the fiber's own particles, or (FiberRotation::Jeffery)
    // Jeffery's equation in the flow around the fiber, integrated over the step, where that
    // flow could be fitted.
    if (fibers_.rotation == FiberRotation::Jeffery && f < flow.size() && flow[f].fitted)
      angularVelocity = jefferyRate(flow[f].gradient, lambda_).turn(fiber.angle, dt) / dt;
    // The force m (v' - v) / dt and torque I (omega' - omega) / dt, given as their impulse
    // over the step so that every Bullet substep starts from the target velocity.
    world_->applyImpulse(static_cast<int>(f), mass * (velocity - fiber.velocity),
                         inertia * (angularVelocity - fiber.angularVelocity));
  }
  if (imagesPerFiber_ > 0) placeImages();
  world_->step(dt);
  stats_.maxOutOfPlane = std::max(stats_.maxOutOfPlane, world_->outOfPlaneDrift());
  world_->contactCounts(contacts_);

  // Eq. 13 and 15: the new pose to the particles.
  int contactsNow = 0;
  for (std::size_t f = 0; f < count; ++f) {
    Fiber& fiber = fibers_.fibers[f];
    const RigidPose pose = world_->pose(static_cast<int>(f));
    fiber.angle += std::remainder(pose.angle - fiber.angle, 2.0 * M_PI);
    fiber.centre = pose.position;
    fiber.velocity = pose.velocity;
    fiber.angularVelocity = pose.angularVelocity;
    fiber.contacts = contacts_[f];
    contactsNow += contacts_[f];
    Vec2 wrapped = fiber.centre;
    domain_.wrap(wrapped);
    if (wrapped != fiber.centre) {  // across a periodic seam: Bullet's body follows
      world_->teleport(static_cast<int>(f), wrapped);
      fiber.centre = wrapped;
    }
  }
  stats_.maxContacts = std::max(stats_.maxContacts, contactsNow);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const int f = particles.fiberId[i];
    if (f < 0 || f >= static_cast<int>(count)) continue;
    const Fiber& fiber = fibers_.fibers[f];
    const Vec2 r = fibers_.offset(fiber, particles.id[i] - fiber.firstId);
    // The body's velocity at the particle, not displacement / dt (Eq. 14): Bullet removes
    // overlap by moving bodies without giving them velocity, and Eq. 14 would turn that
    // move into velocity (it broke angular momentum by 1.7e-4 in a glancing hit).
    particles.velocity[i] = fiber.velocity + fiber.angularVelocity * Vec2(-r.y(), r.x());
    Vec2 p = fiber.centre + r;
    domain_.wrap(p);
    particles.position[i] = p;
  }
  addBodies();
}


void FiberCoupler::saveState(StateWriter& out) const {
  out.tag("rigid");
  out.put(stats_.maxContacts);
  out.put(stats_.maxOutOfPlane);
  out.putList(world_->bodyStates());
}

void FiberCoupler::loadState(StateReader& in) {
  in.expectTag("rigid");
  in.get(stats_.maxContacts);
  in.get(stats_.maxOutOfPlane);
  std::vector<double> states;
  in.getList(states);
  if (states.size() != fibers_.size() * BulletWorld2D::kBodyStateSize)
    throw StateError("checkpoint: rigid states for " + std::to_string(states.size() / BulletWorld2D::kBodyStateSize) +
                     " fibers, but it has " + std::to_string(fibers_.size()) + " fibers");
  buildWorld();
  world_->setBodyStates(states);
}

void FiberCoupler::rebuildWorld() {
  const std::vector<double> states = world_->bodyStates();
  buildWorld();
  world_->setBodyStates(states);
}

}  // namespace fibermps
