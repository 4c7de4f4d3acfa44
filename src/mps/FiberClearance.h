#pragma once
// Keeps the resin out of the fibers. Bullet moves a fiber as a rigid body after the fluid
// step (its pose written back to the particles), and nothing in that move sees the fluid:
// in a dense pack a fiber particle slid onto a resin particle (0.11 l0 apart) whose
// pressure stayed near zero while its number density climbed past 3 n0 (at 200 Pa s and
// dt ~ 4e-4 s the number-density source of the Poisson step is worth a few pascal). So at
// the start of the next step a fluid particle closer than `clearance` to a fiber particle
// is moved out to that distance, positions only, as Bullet itself removes overlap. Dense
// pack at 40 %, seeds 1-30: all 30 run 2000 steps (without it 7 of the first 20 stop).
#include <vector>

#include "core/ParticleSet.h"
#include "mps/Operators.h"

namespace fibermps {

// Returns how many fluid particles were moved. move receives the moves (Jacobi style:
// each from the positions before any of them).
int keepFluidOutOfFibers(ParticleSet& particles, const Neighbourhood& nb, double clearance,
                         std::vector<Vec2>& move);

}  // namespace fibermps
