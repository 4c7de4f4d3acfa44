#pragma once
// Fibers from the inflow (paper 4.2: the resin enters with its fibers). After each column
// the piston inserts, fibers replace fluid at random places along it until the fiber
// particles are `volume_fraction` of everything inserted. A fiber starts with its upstream
// end on the new column (so it never reaches into the piston), oriented along the inflow
// (`flow`), at random, or at a fixed angle, and moving at the inflow speed; it follows the
// rules of the initial placement (scene/FiberPlacement.h): no overlap with another fiber,
// no particle inside a wall, every particle in the fluid.
#include <random>
#include <vector>

#include "core/Domain.h"
#include "core/FiberSet.h"
#include "core/ParticleSet.h"
#include "core/StateStream.h"
#include "scene/Scene.h"

namespace fibermps {

class InflowFibers {
 public:
  InflowFibers(const Scene& scene, const Domain& domain, FiberSet& fibers);
  // The indices of a column just inserted by the inflow emitter. Returns fibers added.
  int onColumn(ParticleSet& particles, const std::vector<int>& column);
  long fibersAdded() const { return added_; }
  // The random generator and the fibers owed, for checkpoints.
  void saveState(StateWriter& out) const;
  void loadState(StateReader& in);

 private:
  double angleOfNext();

  InflowFiberSpec spec_;
  Vec2 direction_;
  double speed_;
  int count_;  // particles per fiber
  Domain domain_;
  FiberSet& fibers_;
  std::mt19937_64 random_;
  double credit_ = 0.0;  // fibers owed to the target fraction
  long added_ = 0;
};

}  // namespace fibermps
