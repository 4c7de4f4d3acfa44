#pragma once
// A Bullet dynamics world constrained to the x-y plane, for fibers as rigid bodies.
// Bullet is tuned for objects of 0.05-10 units, so lengths are scaled by `unitLength`
// (e.g. l0) at this boundary: callers see SI units only. This header keeps Bullet out of
// its includers.
#include <memory>
#include <vector>

#include "core/Vec2.h"

namespace fibermps {

struct RigidPose {
  Vec2 position = Vec2::Zero();  // m
  double angle = 0.0;            // rad, from x
  Vec2 velocity = Vec2::Zero();  // m/s
  double angularVelocity = 0.0;  // rad/s
};

class BulletWorld2D {
 public:
  explicit BulletWorld2D(double unitLength);
  ~BulletWorld2D();
  BulletWorld2D(const BulletWorld2D&) = delete;
  BulletWorld2D& operator=(const BulletWorld2D&) = delete;

  // A rod of `length` between its end-circle centres and `radius`, as a capsule along
  // its own x axis; mass in kg and moment of inertia about z in kg m^2. Returns its index.
  int addRod(const RigidPose& pose, double length, double radius, double mass, double inertiaZ);
  // A static box (for walls): centre, half extents along its own axes, rotation in rad.
  void addStaticBox(const Vec2& centre, const Vec2& halfExtents, double angle);
  // A kinematic copy of rod `body`, its image across a periodic seam: at every substep it
  // takes the body's pose shifted by its offset, and the body's velocity, so it pushes the
  // fibers on the other side as the body would (images do not collide with each other or
  // with walls, and have no contacts of their own). Returns its index among images.
  int addImage(int body);
  void setImageOffset(int image, const Vec2& offset);
  // Coulomb friction of one body; a contact uses the product of its two bodies' values.
  void setFriction(int body, double friction);
  // Sweeps fast bodies against thin walls (continuous collision detection).
  void enableSweptCollision(int body, double radius);
  // Moves a body without changing its velocity (wrapping across a periodic seam).
  void teleport(int body, const Vec2& position);
  // An impulse (N s per metre of depth) and an angular impulse (N m s per metre).
  void applyImpulse(int body, const Vec2& impulse, double angularImpulse);
  // One Bullet step of exactly dt (no fixed-step interpolation), made of `substeps` equal
  // internal steps (contacts are found again in each).
  void step(double dt);
  void setSubsteps(int substeps) { substeps_ = substeps; }
  RigidPose pose(int body) const;
  int bodyCount() const;
  // Touching contact points per dynamic body (within 1 % of a spacing; speculative points
  // further apart are not counted); counts has bodyCount() entries afterwards.
  void contactCounts(std::vector<int>& counts) const;
  // Largest |z|, |v_z|, |omega_x|, |omega_y| over all bodies (in SI units): should stay 0.
  double outOfPlaneDrift() const;
  // The rods' exact state as Bullet holds it (transforms and velocities, current and
  // interpolated; kBodyStateSize values per rod), for checkpoints: a pose in SI units
  // would not convert back to the same bits.
  static constexpr int kBodyStateSize = 36;
  std::vector<double> bodyStates() const;
  // Puts every rod into a state from bodyStates(); throws std::invalid_argument when the
  // count does not match.
  void setBodyStates(const std::vector<double>& states);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int substeps_ = 1;
};

}  // namespace fibermps
