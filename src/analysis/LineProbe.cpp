#include "analysis/LineProbe.h"

#include <cmath>
#include <sstream>

namespace fibermps {

LineProbe::LineProbe(LineProbeSpec spec) : spec_(std::move(spec)) {
  weight_.assign(spec_.bins, 0.0);
  velocitySum_.assign(spec_.bins, Vec2::Zero());
  pressureSum_.assign(spec_.bins, 0.0);
  count_.assign(spec_.bins, 0);
}

void LineProbe::sample(const ParticleSet& p, const Domain& domain, double time, double dt) {
  const double eps = 1e-9 * std::max(1e-12, dt);
  double w;
  if (spec_.start == spec_.end) {
    if (std::abs(time - spec_.start) > eps) return;
    w = 1.0;
  } else {
    if (time <= spec_.start + eps || time > spec_.end + eps) return;
    w = dt;
  }
  const Vec2 axis = spec_.to - spec_.from;
  const double length = axis.norm();
  const Vec2 t = axis / length, n(-t.y(), t.x());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!isMovable(p.kind[i])) continue;
    const Vec2 d = domain.minimumImage(p.position[i] - spec_.from);
    const double along = d.dot(t);
    if (std::abs(d.dot(n)) > spec_.halfWidth || along < 0.0 || along >= length) continue;
    const int bin = std::min(spec_.bins - 1, static_cast<int>(along / length * spec_.bins));
    weight_[bin] += w;
    velocitySum_[bin] += w * p.velocity[i];
    pressureSum_[bin] += w * p.pressure[i];
    ++count_[bin];
  }
  weightSum_ += w;
}

std::vector<LineProbe::Bin> LineProbe::result() const {
  std::vector<Bin> bins(spec_.bins);
  const Vec2 axis = spec_.to - spec_.from;
  for (int b = 0; b < spec_.bins; ++b) {
    Bin& bin = bins[b];
    const double f = (b + 0.5) / spec_.bins;
    bin.s = f * axis.norm();
    bin.point = spec_.from + f * axis;
    bin.samples = count_[b];
    if (weight_[b] > 0.0) {
      bin.velocity = velocitySum_[b] / weight_[b];
      bin.pressure = pressureSum_[b] / weight_[b];
    }
  }
  return bins;
}

std::string LineProbe::csv() const {
  std::ostringstream out;
  out.precision(10);
  out << (spec_.velocity ? "s,x,y,samples,velocity_x,velocity_y\n" : "s,x,y,samples,pressure\n");
  for (const Bin& b : result()) {
    out << b.s << ',' << b.point.x() << ',' << b.point.y() << ',' << b.samples;
    if (spec_.velocity) out << ',' << b.velocity.x() << ',' << b.velocity.y() << '\n';
    else out << ',' << b.pressure << '\n';
  }
  return out.str();
}


void LineProbe::saveState(StateWriter& out) const {
  out.tag("probe");
  out.putList(weight_);
  out.putList(velocitySum_);
  out.putList(pressureSum_);
  out.putList(count_);
  out.put(weightSum_);
}

void LineProbe::loadState(StateReader& in) {
  in.expectTag("probe");
  const std::size_t bins = weight_.size();
  in.getList(weight_);
  in.getList(velocitySum_);
  in.getList(pressureSum_);
  in.getList(count_);
  in.get(weightSum_);
  if (weight_.size() != bins || velocitySum_.size() != bins || pressureSum_.size() != bins || count_.size() != bins)
    throw StateError("checkpoint: probe \"" + spec_.name + "\" has another number of bins");
}

}  // namespace fibermps
