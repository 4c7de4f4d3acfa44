#pragma once
// Gravity as its own stage, before the predictor: u <- u + dt g for the movable particles
// (resin and fiber particles), so a scene without gravity runs none of it. The predictors
// then see no body force; only a fiber's own momentum (its FiberSet velocity, which the
// rigid fibers' rows of the implicit solve start from) takes its dt g there
// (ImplicitViscosity::setFibers).
#include "core/ParticleSet.h"
#include "core/Vec2.h"

namespace fibermps {

void applyGravity(ParticleSet& particles, const Vec2& gravity, double dt);

}  // namespace fibermps
