#include "mps/WallMotion.h"

#include <algorithm>

namespace fibermps {

WallMotion::WallMotion(const ParticleSet& particles, std::vector<ReciprocatingWall> walls)
    : walls_(std::move(walls)) {
  const auto moves = [&](const Vec2& v) {
    for (int a = 0; a < 2; ++a) movesAlong_[a] = movesAlong_[a] || v[a] != 0.0;
    any_ = any_ || v.squaredNorm() > 0.0;
  };
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (!isMovable(particles.kind[i])) moves(particles.velocity[i]);
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    states_.push_back({walls_[w].velocity, 0.0});
    for (int id : walls_[w].ids) {
      if (id >= static_cast<int>(wallOfId_.size())) wallOfId_.resize(id + 1, -1);
      wallOfId_[id] = static_cast<int>(w);
    }
    moves(walls_[w].velocity);
  }
}

void WallMotion::apply(ParticleSet& particles, double dt) {
  // Each reciprocating wall's displacement over dt, with the turns inside the step.
  std::vector<Vec2> moved(walls_.size(), Vec2::Zero());
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    State& s = states_[w];
    const double speed = s.velocity.norm();
    double left = dt;
    while (left > 0.0 && speed > 0.0) {
      const bool outward = s.velocity.dot(walls_[w].velocity) > 0.0;
      const double room = outward ? walls_[w].stroke - s.offset : s.offset;
      const double t = std::min(left, room / speed);
      moved[w] += t * s.velocity;
      s.offset += outward ? speed * t : -speed * t;
      left -= t;
      if (left > 0.0) s.velocity = -s.velocity;  // reached an end with time to spare
    }
  }
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (isMovable(particles.kind[i])) continue;
    const int id = particles.id[i];
    const int w = id < static_cast<int>(wallOfId_.size()) ? wallOfId_[id] : -1;
    if (w < 0) {
      particles.position[i] += dt * particles.velocity[i];
    } else {
      particles.position[i] += moved[w];
      particles.velocity[i] = states_[w].velocity;
    }
  }
}


void WallMotion::saveState(StateWriter& out) const {
  out.tag("wall motion");
  out.put<std::uint64_t>(states_.size());
  for (const State& s : states_) {
    out.put(s.velocity);
    out.put(s.offset);
  }
}

void WallMotion::loadState(StateReader& in) {
  in.expectTag("wall motion");
  if (in.get<std::uint64_t>() != states_.size())
    throw StateError("checkpoint: its scene has another number of reciprocating walls");
  for (State& s : states_) {
    in.get(s.velocity);
    in.get(s.offset);
  }
}

}  // namespace fibermps
