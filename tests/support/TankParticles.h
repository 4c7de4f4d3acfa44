#pragma once
// A small tank of particles on a lattice, for the free-surface and fill tests.
#include "core/Domain.h"
#include "core/ParticleSet.h"

namespace fibermps::testing {

inline constexpr double l0 = 1.0;

// Fluid on an nx x ny lattice with three wall layers below and (if lid) above; x periodic
// over nx spacings when periodic, else walled at both ends too.
inline ParticleSet tank(int nx, int ny, bool lid, bool periodic, Domain& domain) {
  ParticleSet p;
  const int wx = periodic ? 0 : 3;
  for (int j = -3; j < ny + 3; ++j)
    for (int i = -wx; i < nx + wx; ++i) {
      const bool fluid = i >= 0 && i < nx && j >= 0 && j < ny;
      if (!fluid && j >= ny && !lid) continue;
      p.add(Vec2((i + 0.5) * l0, (j + 0.5) * l0), fluid ? ParticleKind::Fluid : ParticleKind::Wall);
    }
  domain.periodic[0] = periodic;
  domain.lo = Vec2(0, -3 * l0);
  domain.hi = Vec2(nx * l0, (ny + 3) * l0);
  return p;
}

}  // namespace fibermps::testing
