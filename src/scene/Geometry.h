#pragma once
// Builds the particles of a scene on one square lattice: particle centres at
// ((i + 1/2) l0, (j + 1/2) l0), so a box holds exactly area / l0^2 particles. Wall
// particles with an empty lattice site next to them take part in the pressure solve
// (ParticleKind::Wall); the ones behind them are dummies.
#include "core/Domain.h"
#include "core/FiberSet.h"
#include "core/ParticleSet.h"
#include "scene/Scene.h"
#include "scene/SceneError.h"

namespace fibermps {

struct BuiltGeometry {
  ParticleSet particles;
  Domain domain;
  std::vector<int> pistonIds;  // particle ids of the inflow piston
  std::vector<std::vector<int>> wallIds;  // particle ids of each wall, by index in spec.walls
  FiberSet fibers;             // empty unless the scene has fibers
  std::vector<WallSlab> wallSlabs;  // what fibers collide with
};

BuiltGeometry buildGeometry(const GeometrySpec& spec, double l0, SceneErrors& errors);

}  // namespace fibermps
