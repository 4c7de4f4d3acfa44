#pragma once
// Fibers as rigid lines of particles (paper Eq. 9-10): the state that the fluid step, the
// rigid stage and the output share. Particle k of a fiber (k = particle id - firstId) sits
// at centre + (k - (count - 1) / 2) l0 (cos angle, sin angle).
#include <cmath>
#include <vector>

#include "core/StateStream.h"
#include "core/Vec2.h"

namespace fibermps {

struct Fiber {
  int firstId = 0;            // particle id of its first particle; the ids are consecutive
  int count = 0;              // particles in the fiber (its aspect ratio)
  Vec2 centre = Vec2::Zero(); // centre of gravity, m (inside the domain)
  double angle = 0.0;         // rad from x, continuous in time (not wrapped)
  Vec2 velocity = Vec2::Zero();
  double angularVelocity = 0.0;
  int contacts = 0;           // touching contact points with other fibers and walls
};

// How the rigid stage turns a fiber.
enum class FiberRotation {
  // Jeffery's equation for equivalentAspectRatio in the flow fitted around the fiber
  // (mps/FiberAmbientFlow.h).
  Jeffery,
  // The paper's Eq. 11-12 as printed: the rotation of the rigid fit to the fiber's own
  // particles' provisional displacements; no r_e enters.
  ParticleFit,
};

// What the fibers of a scene are made of and how they meet the resin: the scene's
// "fibers" keys, with the scene's defaults.
struct FiberMaterial {
  double density = 2540.0;  // kg/m^3 (glass)
  double friction = 0.0;    // Coulomb coefficient in fiber contacts
  FiberRotation rotation = FiberRotation::Jeffery;
  // Jeffery's equivalent aspect ratio r_e of every fiber (core/Jeffery.h): the rigid stage
  // turns a fiber at lambda(r_e); infinity is a line, lambda = 1, what the rigid fit of
  // Eq. 12 gives for particles on a line in a linear flow.
  double equivalentAspectRatio = INFINITY;
  // Fluid clearance, in l0: after Bullet has moved the fibers, a fluid particle closer than
  // this to a fiber particle is moved out to it (see mps/FiberClearance.h). 0: off.
  double clearance = 0.5;
};

struct FiberSet : FiberMaterial {
  double spacing = 0.0;  // l0, m
  std::vector<Fiber> fibers;

  bool empty() const { return fibers.empty(); }
  std::size_t size() const { return fibers.size(); }
  Vec2 axis(const Fiber& f) const { return Vec2(std::cos(f.angle), std::sin(f.angle)); }
  // Position of particle k relative to the centre at the fiber's current angle.
  double along(const Fiber& f, int k) const { return (k - 0.5 * (f.count - 1)) * spacing; }
  Vec2 offset(const Fiber& f, int k) const { return along(f, k) * axis(f); }
  double length(const Fiber& f) const { return (f.count - 1) * spacing; }
  // Per metre of depth, like every mass here: a particle is an l0 x l0 square.
  double particleMass() const { return density * spacing * spacing; }
  double mass(const Fiber& f) const { return f.count * particleMass(); }
  // Eq. 10: point masses at the particle centres.
  double inertia(const Fiber& f) const {
    double sum = 0.0;
    for (int k = 0; k < f.count; ++k) sum += along(f, k) * along(f, k);
    return particleMass() * sum;
  }
  // The fibers' state, for checkpoints (the material values come from the scene).
  void saveState(StateWriter& out) const {
    out.tag("fibers");
    out.put<std::uint64_t>(fibers.size());
    for (const Fiber& f : fibers) {
      out.put(f.firstId);
      out.put(f.count);
      out.put(f.centre);
      out.put(f.angle);
      out.put(f.velocity);
      out.put(f.angularVelocity);
      out.put(f.contacts);
    }
  }
  void loadState(StateReader& in) {
    in.expectTag("fibers");
    fibers.resize(in.get<std::uint64_t>());
    for (Fiber& f : fibers) {
      in.get(f.firstId);
      in.get(f.count);
      in.get(f.centre);
      in.get(f.angle);
      in.get(f.velocity);
      in.get(f.angularVelocity);
      in.get(f.contacts);
    }
  }
};

// A straight piece of wall that fibers collide with: the surface from a to b, the
// material behind it (away from normal, which points into the fluid) `thickness` deep.
struct WallSlab {
  Vec2 a = Vec2::Zero(), b = Vec2::Zero();
  Vec2 normal = Vec2::Zero();  // towards the fluid
  double thickness = 0.0;
  // How far the slab reaches past a and past b: a thickness closes the notch where walls
  // meet at an open end or where the wall turns towards the fluid; 0 where it turns away
  // (a corner of the fluid like a branch's entrance), which the reach would block.
  double reachA = 0.0, reachB = 0.0;
};

// Angle in degrees folded into [0, 180): a fiber has no head or tail.
inline double foldedAngleDegrees(double radians) {
  double deg = std::fmod(radians * 180.0 / M_PI, 180.0);
  if (deg < 0) deg += 180.0;
  return deg >= 180.0 ? 0.0 : deg;
}

}  // namespace fibermps
