#include "core/ParticleSet.h"

#include <algorithm>

namespace fibermps {

const char* kindName(ParticleKind kind) {
  switch (kind) {
    case ParticleKind::Fluid: return "fluid";
    case ParticleKind::Wall: return "wall";
    case ParticleKind::DummyWall: return "dummy wall";
    case ParticleKind::Fiber: return "fiber";
  }
  return "unknown";
}

void ParticleSet::add(const Vec2& p, ParticleKind k, const Vec2& v, int fiber) {
  id.push_back(nextId++);
  position.push_back(p);
  velocity.push_back(v);
  pressure.push_back(0.0);
  pnd.push_back(0.0);
  kind.push_back(k);
  fiberId.push_back(fiber);
  freeSurface.push_back(0);
  carriesPressure.push_back(k != ParticleKind::DummyWall);
  wallNormal.push_back(Vec2::Zero());
  wallDepth.push_back(0.0);
  wallSlip.push_back(0);
}

void ParticleSet::setWallSurface(std::size_t i, const Vec2& normal, double depth) {
  wallNormal[i] = normal;
  wallDepth[i] = depth;
}

std::size_t ParticleSet::count(ParticleKind k) const {
  return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

namespace {
template <class T>
void permute(std::vector<T>& values, const std::vector<int>& order) {
  std::vector<T> result(values.size());
  for (std::size_t i = 0; i < order.size(); ++i) result[i] = values[order[i]];
  values.swap(result);
}
}  // namespace

void ParticleSet::reorder(const std::vector<int>& order) {
  permute(position, order);
  permute(velocity, order);
  permute(pressure, order);
  permute(pnd, order);
  permute(kind, order);
  permute(fiberId, order);
  permute(freeSurface, order);
  permute(carriesPressure, order);
  permute(id, order);
  permute(wallNormal, order);
  permute(wallDepth, order);
  permute(wallSlip, order);
}

void ParticleSet::removeIf(const std::vector<bool>& remove) {
  std::vector<int> kept;
  for (std::size_t i = 0; i < size(); ++i)
    if (!remove[i]) kept.push_back(static_cast<int>(i));
  const auto shrink = [&](auto& values) {
    permute(values, kept);
    values.resize(kept.size());
  };
  shrink(position);
  shrink(velocity);
  shrink(pressure);
  shrink(pnd);
  shrink(kind);
  shrink(fiberId);
  shrink(freeSurface);
  shrink(carriesPressure);
  shrink(id);
  shrink(wallNormal);
  shrink(wallDepth);
  shrink(wallSlip);
}

}  // namespace fibermps
