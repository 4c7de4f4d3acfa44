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

void ParticleSet::saveState(StateWriter& out) const {
  out.tag("particles");
  out.putList(position);
  out.putList(velocity);
  out.putList(pressure);
  out.putList(pnd);
  out.putList(kind);
  out.putList(fiberId);
  out.putList(freeSurface);
  out.putList(carriesPressure);
  out.putList(id);
  out.putList(wallNormal);
  out.putList(wallDepth);
  out.putList(wallSlip);
  out.put(nextId);
}

void ParticleSet::loadState(StateReader& in) {
  in.expectTag("particles");
  in.getList(position);
  in.getList(velocity);
  in.getList(pressure);
  in.getList(pnd);
  in.getList(kind);
  in.getList(fiberId);
  in.getList(freeSurface);
  in.getList(carriesPressure);
  in.getList(id);
  in.getList(wallNormal);
  in.getList(wallDepth);
  in.getList(wallSlip);
  in.get(nextId);
  const std::size_t n = position.size();
  for (std::size_t size : {velocity.size(), pressure.size(), pnd.size(), kind.size(), fiberId.size(),
                           freeSurface.size(), carriesPressure.size(), id.size(), wallNormal.size(),
                           wallDepth.size(), wallSlip.size()})
    if (size != n) throw StateError("checkpoint: the particle arrays differ in length");
}

}  // namespace fibermps
