#pragma once
// All particles of a run, as a structure of arrays (fluid, walls and fibers alike).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/StateStream.h"
#include "core/Vec2.h"

namespace fibermps {

enum class ParticleKind : std::uint8_t {
  Fluid = 0,
  Wall = 1,       // wall layer that takes part in the pressure solve
  DummyWall = 2,  // wall layers behind it: only complete the neighbourhood
  Fiber = 3,
};
constexpr int kParticleKindCount = 4;
const char* kindName(ParticleKind kind);

// Particles that the fluid step moves.
inline bool isMovable(ParticleKind kind) {
  return kind == ParticleKind::Fluid || kind == ParticleKind::Fiber;
}

struct ParticleSet {
  std::vector<Vec2> position;
  std::vector<Vec2> velocity;
  std::vector<double> pressure;
  std::vector<double> pnd;             // particle number density n_i (Eq. 2)
  std::vector<ParticleKind> kind;
  std::vector<int> fiberId;            // -1 for particles that belong to no fiber
  std::vector<std::uint8_t> freeSurface;
  // Whether the particle carries pressure this step: fluid and fibers always, wall-layer
  // particles only while a movable particle is within re of them, dummies never.
  std::vector<std::uint8_t> carriesPressure;
  std::vector<int> id;                 // stable id, kept through reordering
  // Wall particles of polyline walls: the unit normal into the fluid and the depth of the
  // particle centre behind the wall surface (zero normal elsewhere). Used for no-slip.
  std::vector<Vec2> wallNormal;
  std::vector<double> wallDepth;
  std::vector<std::uint8_t> wallSlip;  // 1: free-slip wall, left out of the viscous term
  int nextId = 0;                      // ids are never reused, also after removeIf

  std::size_t size() const { return position.size(); }
  void add(const Vec2& p, ParticleKind k, const Vec2& v = Vec2::Zero(), int fiber = -1);
  void setWallSurface(std::size_t i, const Vec2& normal, double depth);
  std::size_t count(ParticleKind k) const;
  // Permutes every array: particle i of the result is particle order[i] of before.
  void reorder(const std::vector<int>& order);
  // Drops the particles for which remove[i] is set; the others keep their ids.
  void removeIf(const std::vector<bool>& remove);
  // Every array, for checkpoints; loadState throws StateError when they disagree in size.
  void saveState(StateWriter& out) const;
  void loadState(StateReader& in);
};

}  // namespace fibermps
