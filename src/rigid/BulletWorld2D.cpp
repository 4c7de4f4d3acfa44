#include "rigid/BulletWorld2D.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <btBulletDynamicsCommon.h>

namespace fibermps {

namespace {
constexpr double kContactThreshold = 0.15;
}

struct BulletWorld2D::Impl {
  double unit;  // metres per Bullet length unit
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<std::unique_ptr<btRigidBody>> statics;
  std::vector<std::unique_ptr<btRigidBody>> images;
  struct Image {
    int body;
    btVector3 offset;  // Bullet units
  };
  std::vector<Image> imageOf;

  // Images take their bodies' current poses and velocities. Bullet does not move kinematic
  // bodies between substeps, and before the first it sets their velocity from how far
  // they were moved since the last step (zero here): both are put right before each
  // substep, or a fiber meets its neighbour's image standing still (a fiber crossing the
  // seam was hit at 0.09 m/s and overlapped the other by 6 %).
  void followBodies() {
    for (std::size_t i = 0; i < images.size(); ++i) {
      const btRigidBody& body = *bodies[imageOf[i].body];
      btRigidBody& image = *images[i];
      btTransform t = body.getWorldTransform();
      t.setOrigin(t.getOrigin() + imageOf[i].offset);
      image.setWorldTransform(t);
      image.setInterpolationWorldTransform(t);
      image.setLinearVelocity(body.getLinearVelocity());
      image.setAngularVelocity(body.getAngularVelocity());
      image.setInterpolationLinearVelocity(body.getLinearVelocity());
      image.setInterpolationAngularVelocity(body.getAngularVelocity());
    }
  }
  // Drops every contact pair of an object that jumped (a seam crossing). Bullet keeps a
  // contact point while it moves along the normal, so a point cached before a jump of one
  // period survived with a depth of -20 spacings, and split impulse threw a fiber 4
  // spacings in one substep.
  void forgetContacts(btCollisionObject& object) {
    world.getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(object.getBroadphaseHandle(),
                                                                        world.getDispatcher());
  }
  static void beforeSubstep(btDynamicsWorld* world, btScalar) {
    static_cast<Impl*>(world->getWorldUserInfo())->followBodies();
  }

  explicit Impl(double unitLength) : unit(unitLength) {
    world.setGravity(btVector3(0, 0, 0));  // Bullet's default is (0, -10, 0)
    // Overlap deeper than 2 % of a spacing is removed by moving bodies apart (split
    // impulse), which adds no velocity; shallower overlap by impulses, which keep linear
    // and angular momentum exactly (moving bodies apart does not: with a threshold of 0 a
    // glancing hit lost 1.7e-4 of its angular momentum, with -0.02 below 1e-12).
    world.getSolverInfo().m_splitImpulse = 1;
    world.getSolverInfo().m_splitImpulsePenetrationThreshold = -0.02;
    // Contact points (speculative ones included) are made within this fraction of a
    // shape's size (Bullet's default 0.02: 0.04 spacings for a 4-particle fiber, so a fiber
    // moving 0.2 spacings per step reached a wall before any contact existed).
    gContactBreakingThreshold = kContactThreshold;
    world.setInternalTickCallback(&Impl::beforeSubstep, this, /*isPreTick=*/true);
  }
  ~Impl() {
    for (auto& body : bodies) world.removeRigidBody(body.get());
    for (auto& body : statics) world.removeRigidBody(body.get());
    for (auto& body : images) world.removeRigidBody(body.get());
  }
};

BulletWorld2D::BulletWorld2D(double unitLength) : impl_(std::make_unique<Impl>(unitLength)) {}
BulletWorld2D::~BulletWorld2D() = default;

int BulletWorld2D::addRod(const RigidPose& pose, double length, double radius, double mass,
                          double inertiaZ) {
  const double u = impl_->unit;
  auto shape = std::make_unique<btCapsuleShapeX>(radius / u, length / u);
  btTransform transform;
  transform.setIdentity();
  transform.setOrigin(btVector3(pose.position.x() / u, pose.position.y() / u, 0));
  transform.setRotation(btQuaternion(btVector3(0, 0, 1), pose.angle));
  // Inertia in Bullet units: mass stays kg, lengths scale. Only Izz matters in the plane;
  // Bullet's box approximation is replaced by the particles' value.
  const btVector3 inertia(1, 1, inertiaZ / (u * u));
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape.get(), inertia);
  info.m_startWorldTransform = transform;
  auto body = std::make_unique<btRigidBody>(info);
  body->setLinearFactor(btVector3(1, 1, 0));
  body->setAngularFactor(btVector3(0, 0, 1));
  body->setActivationState(DISABLE_DEACTIVATION);  // slow fibers must not fall asleep
  body->setRestitution(0);
  body->setFlags(0);  // no gyroscopic term: rotation is about z, a principal axis
  // The factors do not filter set*Velocity: give planar values only.
  body->setLinearVelocity(btVector3(pose.velocity.x() / u, pose.velocity.y() / u, 0));
  body->setAngularVelocity(btVector3(0, 0, pose.angularVelocity));
  body->setUserIndex(static_cast<int>(impl_->bodies.size()));
  impl_->world.addRigidBody(body.get());
  impl_->shapes.push_back(std::move(shape));
  impl_->bodies.push_back(std::move(body));
  return static_cast<int>(impl_->bodies.size()) - 1;
}

void BulletWorld2D::addStaticBox(const Vec2& centre, const Vec2& halfExtents, double angle) {
  const double u = impl_->unit;
  auto shape = std::make_unique<btBoxShape>(btVector3(halfExtents.x() / u, halfExtents.y() / u, 1.0));
  btTransform transform;
  transform.setIdentity();
  transform.setOrigin(btVector3(centre.x() / u, centre.y() / u, 0));
  transform.setRotation(btQuaternion(btVector3(0, 0, 1), angle));
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape.get());
  info.m_startWorldTransform = transform;
  auto body = std::make_unique<btRigidBody>(info);
  body->setRestitution(0);
  body->setFriction(1.0);  // the fiber's own value then decides
  body->setUserIndex(-1);  // not a fiber
  impl_->world.addRigidBody(body.get());
  impl_->shapes.push_back(std::move(shape));
  impl_->statics.push_back(std::move(body));
}

int BulletWorld2D::addImage(int body) {
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, impl_->bodies[body]->getCollisionShape());
  auto image = std::make_unique<btRigidBody>(info);
  image->setCollisionFlags(image->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  image->setActivationState(DISABLE_DEACTIVATION);
  image->setRestitution(0);
  image->setFriction(impl_->bodies[body]->getFriction());
  image->setUserIndex(-1);
  impl_->world.addRigidBody(image.get());
  impl_->images.push_back(std::move(image));
  impl_->imageOf.push_back({body, btVector3(0, 0, 0)});
  return static_cast<int>(impl_->images.size()) - 1;
}

void BulletWorld2D::setImageOffset(int image, const Vec2& offset) {
  const btVector3 scaled(offset.x() / impl_->unit, offset.y() / impl_->unit, 0);
  if (scaled == impl_->imageOf[image].offset) return;
  impl_->imageOf[image].offset = scaled;
  impl_->followBodies();
  impl_->forgetContacts(*impl_->images[image]);
}

void BulletWorld2D::setFriction(int body, double friction) { impl_->bodies[body]->setFriction(friction); }

void BulletWorld2D::enableSweptCollision(int body, double radius) {
  const double r = radius / impl_->unit;
  impl_->bodies[body]->setCcdMotionThreshold(0.5 * r);
  impl_->bodies[body]->setCcdSweptSphereRadius(0.8 * r);
}

void BulletWorld2D::teleport(int body, const Vec2& position) {
  const double u = impl_->unit;
  btRigidBody& b = *impl_->bodies[body];
  btTransform t = b.getWorldTransform();
  t.setOrigin(btVector3(position.x() / u, position.y() / u, 0));
  b.setWorldTransform(t);
  b.setInterpolationWorldTransform(t);
  impl_->forgetContacts(b);
}

// Contact points closer than this (Bullet units, i.e. spacings) count as touching: a
// resting contact settles at a distance of about zero, slightly either side.
constexpr double kTouching = 0.01;

void BulletWorld2D::contactCounts(std::vector<int>& counts) const {
  counts.assign(impl_->bodies.size(), 0);
  btDispatcher& dispatcher = *impl_->world.getDispatcher();
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    int touching = 0;
    for (int c = 0; c < manifold->getNumContacts(); ++c)
      if (manifold->getContactPoint(c).getDistance() < kTouching) ++touching;
    if (touching == 0) continue;
    for (const btCollisionObject* object : {manifold->getBody0(), manifold->getBody1()}) {
      const int index = object->getUserIndex();
      if (index >= 0) counts[index] += touching;
    }
  }
}

void BulletWorld2D::step(double dt) {
  // Fresh fiber-fiber (and fiber-image) contact points every step: a kept point keeps the
  // normal it was made with while the bodies turn, and an impulse along a stale normal at
  // points that no longer face each other breaks angular momentum (4.7e-3 of it in a
  // glancing hit). Wall contacts keep their points: a fiber resting on a wall needs the
  // several points a manifold gathers over steps, and a wall does not conserve momentum.
  // (Images are kinematic, and Bullet also flags them static as they have no mass.)
  const auto isWall = [](const btCollisionObject* o) { return o->isStaticObject() && !o->isKinematicObject(); };
  btDispatcher& dispatcher = *impl_->world.getDispatcher();
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    if (!isWall(manifold->getBody0()) && !isWall(manifold->getBody1())) manifold->clearManifold();
  }
  if (substeps_ <= 1) impl_->world.stepSimulation(dt, 0);
  else impl_->world.stepSimulation(dt, substeps_, dt / substeps_);
}

void BulletWorld2D::applyImpulse(int body, const Vec2& impulse, double angularImpulse) {
  const double u = impl_->unit;
  btRigidBody& b = *impl_->bodies[body];
  b.applyCentralImpulse(btVector3(impulse.x() / u, impulse.y() / u, 0));  // N s -> kg unit/s
  b.applyTorqueImpulse(btVector3(0, 0, angularImpulse / (u * u)));
}

RigidPose BulletWorld2D::pose(int body) const {
  const double u = impl_->unit;
  const btRigidBody& b = *impl_->bodies[body];
  const btTransform& t = b.getWorldTransform();
  RigidPose p;
  p.position = Vec2(t.getOrigin().x() * u, t.getOrigin().y() * u);
  const btVector3 axis = t.getBasis().getColumn(0);
  p.angle = std::atan2(axis.y(), axis.x());
  p.velocity = Vec2(b.getLinearVelocity().x() * u, b.getLinearVelocity().y() * u);
  p.angularVelocity = b.getAngularVelocity().z();
  return p;
}

int BulletWorld2D::bodyCount() const { return static_cast<int>(impl_->bodies.size()); }

double BulletWorld2D::outOfPlaneDrift() const {
  double drift = 0.0;
  for (const auto& b : impl_->bodies) {
    drift = std::max({drift, std::abs(b->getWorldTransform().getOrigin().z() * impl_->unit),
                      std::abs(b->getLinearVelocity().z() * impl_->unit),
                      std::abs(b->getAngularVelocity().x()), std::abs(b->getAngularVelocity().y())});
  }
  return drift;
}

namespace {
void putTransform(const btTransform& t, double*& out) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) *out++ = t.getBasis()[r][c];
  for (int k = 0; k < 3; ++k) *out++ = t.getOrigin()[k];
}
void putVector(const btVector3& v, double*& out) {
  for (int k = 0; k < 3; ++k) *out++ = v[k];
}
btTransform takeTransform(const double*& in) {
  btMatrix3x3 basis;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) basis[r][c] = *in++;
  const btVector3 origin(in[0], in[1], in[2]);
  in += 3;
  return btTransform(basis, origin);
}
btVector3 takeVector(const double*& in) {
  const btVector3 v(in[0], in[1], in[2]);
  in += 3;
  return v;
}
}  // namespace

std::vector<double> BulletWorld2D::bodyStates() const {
  std::vector<double> states(impl_->bodies.size() * kBodyStateSize);
  double* out = states.data();
  for (const auto& b : impl_->bodies) {
    putTransform(b->getWorldTransform(), out);
    putTransform(b->getInterpolationWorldTransform(), out);
    putVector(b->getLinearVelocity(), out);
    putVector(b->getAngularVelocity(), out);
    putVector(b->getInterpolationLinearVelocity(), out);
    putVector(b->getInterpolationAngularVelocity(), out);
  }
  return states;
}

void BulletWorld2D::setBodyStates(const std::vector<double>& states) {
  if (states.size() != impl_->bodies.size() * kBodyStateSize)
    throw std::invalid_argument("rigid state for " + std::to_string(states.size() / kBodyStateSize) +
                                " bodies, the world has " + std::to_string(impl_->bodies.size()));
  const double* in = states.data();
  for (auto& b : impl_->bodies) {
    b->setWorldTransform(takeTransform(in));
    b->setInterpolationWorldTransform(takeTransform(in));
    b->setLinearVelocity(takeVector(in));
    b->setAngularVelocity(takeVector(in));
    b->setInterpolationLinearVelocity(takeVector(in));
    b->setInterpolationAngularVelocity(takeVector(in));
  }
  impl_->followBodies();
}

}  // namespace fibermps
