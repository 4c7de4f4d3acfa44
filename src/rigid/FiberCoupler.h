#pragma once
// The rigid stage of a step (paper Eq. 11-15): after the fluid correction each fiber's
// particles have provisional positions. Their mean displacement gives the target v'
// (Eq. 11); the target omega' is Jeffery's rotation in the flow around the fiber
// (core/Jeffery.h, mps/FiberAmbientFlow.h) for the fibers' r_e, or Eq. 12 on the
// particles' own displacements where no flow could be fitted. These
// become a force m (v' - v) / dt and a torque I (omega' - omega) / dt on the fiber's
// Bullet body; Bullet steps once with the same dt and resolves fiber-fiber and fiber-wall
// contact; the new pose is written back to the particles, and the body's velocity at each
// particle becomes the particle's velocity (see apply() for why not displacement / dt).
#include <memory>
#include <vector>

#include "core/Domain.h"
#include "core/FiberSet.h"
#include "core/Jeffery.h"
#include "core/ParticleSet.h"
#include "core/StateStream.h"

namespace fibermps {

class BulletWorld2D;

struct RigidStats {
  int maxContacts = 0;         // most touching contact points at one step, all fibers
  double maxOutOfPlane = 0.0;  // largest |z|, |v_z|, |omega_x|, |omega_y| seen (should be 0)
};

class FiberCoupler {
 public:
  FiberCoupler(FiberSet& fibers, const std::vector<WallSlab>& walls, const Domain& domain);
  ~FiberCoupler();

  // Provisional fiber particle positions in, rigid ones out (particles of other kinds are
  // not touched). Updates the FiberSet.
  // flow: the flow around each fiber (mps/FiberAmbientFlow.h), which sets its rotation by
  // Jeffery's equation; a fiber without one turns by Eq. 12 on its own particles.
  void apply(ParticleSet& particles, double dt, const std::vector<AmbientFlow>& flow = {});
  const RigidStats& stats() const { return stats_; }

  // Checkpoints. Bullet keeps contact caches and pair orders that it cannot export, so a
  // checkpoint is a point where the Bullet world is rebuilt from the bodies' exact states:
  // loadState does it in the run that resumes, and rebuildWorld in the run that wrote the
  // checkpoint, so both go on from the same world.
  void saveState(StateWriter& out) const;
  void loadState(StateReader& in);
  void rebuildWorld();

 private:
  // A new world with a body for every fiber (at its FiberSet pose) and the wall slabs.
  void buildWorld();
  // Bodies (and periodic images) for the fibers that have none yet.
  void addBodies();
  // Puts each fiber's images on the far side of the periodic seams.
  void placeImages();

  FiberSet& fibers_;
  Domain domain_;
  std::vector<WallSlab> walls_;
  double lambda_ = 1.0;  // Jeffery's, of every fiber
  int imagesPerFiber_ = 0;  // one per periodic axis
  std::unique_ptr<BulletWorld2D> world_;
  std::vector<Vec2> displacementSum_;
  std::vector<double> turnSum_;
  std::vector<int> contacts_;
  RigidStats stats_;
};

}  // namespace fibermps
