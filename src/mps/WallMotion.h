#pragma once
// Prescribed wall motion: every wall particle moves with its velocity; a reciprocating
// wall (a piston that moves and returns) travels `stroke` along its velocity, turns, comes
// back to where it started, turns again, and so on, landing exactly on each turn.
#include <vector>

#include "core/Domain.h"
#include "core/ParticleSet.h"
#include "core/StateStream.h"

namespace fibermps {

struct ReciprocatingWall {
  std::vector<int> ids;  // stable particle ids of the wall
  Vec2 velocity = Vec2::Zero();  // outward stroke
  double stroke = 0.0;           // m
};

class WallMotion {
 public:
  WallMotion(const ParticleSet& particles, std::vector<ReciprocatingWall> walls);
  bool any() const { return any_; }
  // True when walls only slide along periodic axes (shear plates): the container keeps
  // its shape, and no gap opens behind a wall.
  bool onlySlidesAlongPeriodicAxes(const Domain& domain) const {
    return (domain.periodic[0] || !movesAlong_[0]) && (domain.periodic[1] || !movesAlong_[1]);
  }
  // Moves the wall particles by dt and sets the reciprocating ones' current velocity.
  void apply(ParticleSet& particles, double dt);
  // Distance from its start of reciprocating wall w, and its velocity now.
  double offset(std::size_t w) const { return states_[w].offset; }
  Vec2 velocity(std::size_t w) const { return states_[w].velocity; }
  // Where each reciprocating wall is in its stroke, for checkpoints.
  void saveState(StateWriter& out) const;
  void loadState(StateReader& in);

 private:
  struct State {
    Vec2 velocity;         // current direction of travel
    double offset = 0.0;   // distance from the start, 0..stroke
  };
  std::vector<ReciprocatingWall> walls_;
  std::vector<State> states_;
  std::vector<int> wallOfId_;  // by particle id, -1: moves at its own constant velocity
  bool any_ = false;
  bool movesAlong_[2] = {false, false};  // some wall has a velocity component along x, y
};

}  // namespace fibermps
