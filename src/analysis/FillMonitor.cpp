#include "analysis/FillMonitor.h"

#include <cmath>

#include "mps/FreeSurface.h"

namespace fibermps {

FillMonitor::FillMonitor(FillSpec spec, const Domain& domain, double l0)
    : spec_(std::move(spec)), domain_(domain), cell_(2.0 * l0), times_(spec_.events.size(), -1.0) {}

bool FillMonitor::boxFull(const ParticleSet& particles, const FillEventSpec& e) const {
  const Vec2 size = e.hi - e.lo;
  const int nx = std::max(1, static_cast<int>(std::floor(size.x() / cell_)));
  const int ny = std::max(1, static_cast<int>(std::floor(size.y() / cell_)));
  std::vector<char> occupied(static_cast<std::size_t>(nx) * ny, 0);
  for (const Vec2& p : particles.position) {
    const Vec2 q = (p - e.lo).cwiseQuotient(size);
    if (q.x() < 0 || q.y() < 0 || q.x() >= 1 || q.y() >= 1) continue;
    occupied[static_cast<std::size_t>(q.y() * ny) * nx + static_cast<std::size_t>(q.x() * nx)] = 1;
  }
  for (char c : occupied)
    if (!c) return false;
  return true;
}

bool FillMonitor::update(const ParticleSet& particles, double time) {
  for (std::size_t k = 0; k < spec_.events.size(); ++k) {
    if (times_[k] >= 0) continue;
    const FillEventSpec& e = spec_.events[k];
    bool happened = false;
    if (e.whenFull) {
      happened = boxFull(particles, e);
    } else {
      for (std::size_t i = 0; i < particles.size() && !happened; ++i)
        happened = isMovable(particles.kind[i]) && (particles.position[i].array() >= e.lo.array()).all() &&
                   (particles.position[i].array() <= e.hi.array()).all();
    }
    if (happened) times_[k] = time;
  }
  if (fullAt_ < 0 && spec_.stopWhenFull && fluidFillsContainer(particles, domain_, cell_)) {
    fullAt_ = time;
    // A box inside a full cavity is full, even where a void smaller than two cells is
    // still empty in the box's own grid but not in the cavity's (they are aligned apart).
    for (std::size_t k = 0; k < spec_.events.size(); ++k)
      if (spec_.events[k].whenFull && times_[k] < 0) times_[k] = time;
  }
  return fullAt_ >= 0;
}

std::vector<std::pair<std::string, double>> FillMonitor::eventTimes() const {
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t k = 0; k < spec_.events.size(); ++k) out.push_back({spec_.events[k].name, times_[k]});
  return out;
}

}  // namespace fibermps
