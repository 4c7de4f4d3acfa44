#include "scene/FiberPlacement.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "core/Segment.h"

namespace fibermps {
namespace {

constexpr double kBand = 0.55;  // fluid within this x l0 of a fiber's axis gives way

// The fluid block that holds q (the first one), or nullptr.
const FluidBlockSpec* blockAt(const Scene& scene, const Vec2& q) {
  for (const FluidBlockSpec& b : scene.geometry.fluidBlocks)
    if ((q.array() >= b.lo.array()).all() && (q.array() <= b.hi.array()).all()) return &b;
  return nullptr;
}

struct Candidate {
  Vec2 centre;
  double angle;
};

class Placer {
 public:
  Placer(const Scene& scene, BuiltGeometry& geometry, FiberSet& fibers)
      : scene_(scene), geometry_(geometry), fibers_(fibers), l0_(scene.spacing) {}

  // Why a fiber cannot go there, or "" when it can.
  std::string problemWith(const Candidate& c) const {
    const Fiber f = makeFiber(c);
    const Vec2 a = f.centre + fibers_.offset(f, 0), b = f.centre + fibers_.offset(f, f.count - 1);
    for (const Candidate& other : placed_) {
      const Fiber g = makeFiber(other);
      // The other fiber's image nearest to this one: fibers meet across a periodic seam.
      const Vec2 centre = unwrapNear(g.centre, f.centre);
      const double d = segmentSegmentDistance(a, b, centre + fibers_.offset(g, 0),
                                              centre + fibers_.offset(g, g.count - 1));
      if (d < l0_) return "overlaps the fiber at (" + point(other.centre) + ")";
    }
    const ParticleSet& p = geometry_.particles;
    for (int k = 0; k < f.count; ++k) {
      const Vec2 q = f.centre + fibers_.offset(f, k);
      bool inFluid = false;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const double d = geometry_.domain.minimumImage(p.position[i] - q).norm();
        if (!isMovable(p.kind[i])) {
          if (d < 0.99 * l0_) return "particle " + std::to_string(k) + " at (" + point(q) + ") is inside a wall";
        } else if (d < 0.75 * l0_) {
          inFluid = true;
        }
      }
      if (!inFluid) return "particle " + std::to_string(k) + " at (" + point(q) + ") is not in the fluid";
    }
    return "";
  }

  void accept(const Candidate& c) { placed_.push_back(c); }
  std::size_t placedCount() const { return placed_.size(); }

  // Replaces fluid by the accepted fibers; their rigid motion fits the fluid's initial one.
  void build() {
    ParticleSet& p = geometry_.particles;
    std::vector<bool> remove(p.size(), false);
    for (const Candidate& c : placed_) {
      const Fiber f = makeFiber(c);
      const Vec2 a = f.centre + fibers_.offset(f, 0), b = f.centre + fibers_.offset(f, f.count - 1);
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == ParticleKind::Fluid &&
            segmentDistance(unwrapNear(p.position[i], f.centre), a, b) < kBand * l0_)
          remove[i] = true;
    }
    p.removeIf(remove);
    for (const Candidate& c : placed_) {
      Fiber f = makeFiber(c);
      f.firstId = p.nextId;
      // Rigid fit of the initial flow (Eq. 11-12 applied to the velocity field).
      Vec2 v = Vec2::Zero();
      double torque = 0.0, inertia = 0.0;
      std::vector<Vec2> u(f.count);
      for (int k = 0; k < f.count; ++k) {
        u[k] = initialVelocity(f.centre + fibers_.offset(f, k));
        v += u[k] / f.count;
      }
      for (int k = 0; k < f.count; ++k) {
        const Vec2 r = fibers_.offset(f, k);
        torque += r.x() * (u[k] - v).y() - r.y() * (u[k] - v).x();
        inertia += r.squaredNorm();
      }
      f.velocity = v;
      f.angularVelocity = torque / inertia;
      const int index = static_cast<int>(fibers_.fibers.size());
      for (int k = 0; k < f.count; ++k) {
        const Vec2 r = fibers_.offset(f, k);
        Vec2 q = f.centre + r;
        geometry_.domain.wrap(q);
        p.add(q, ParticleKind::Fiber, v + f.angularVelocity * Vec2(-r.y(), r.x()), index);
      }
      fibers_.fibers.push_back(f);
    }
  }

 private:
  Fiber makeFiber(const Candidate& c) const {
    Fiber f;
    f.count = scene_.fibers.particlesPerFiber;
    f.centre = c.centre;
    f.angle = c.angle;
    return f;
  }
  Vec2 unwrapNear(const Vec2& p, const Vec2& near) const {
    return near + geometry_.domain.minimumImage(p - near);
  }
  Vec2 initialVelocity(const Vec2& q) const {
    const FluidBlockSpec* block = blockAt(scene_, q);
    return block ? block->velocityAt(q) : Vec2::Zero();
  }
  static std::string point(const Vec2& p) {
    std::ostringstream out;
    out << p.x() << ", " << p.y();
    return out.str();
  }

  const Scene& scene_;
  BuiltGeometry& geometry_;
  FiberSet& fibers_;
  double l0_;
  std::vector<Candidate> placed_;
};

double flowAngle(const Scene& scene, const Vec2& q) {
  if (const FluidBlockSpec* block = blockAt(scene, q)) {
    const Vec2 u = block->velocityAt(q);
    if (u.norm() > 0) return std::atan2(u.y(), u.x());
  }
  return scene.solver.inflow.enabled ? std::atan2(scene.solver.inflow.direction.y(), scene.solver.inflow.direction.x())
                                     : 0.0;
}

}  // namespace

FiberSet placeFibers(const Scene& scene, BuiltGeometry& geometry, SceneErrors& errors) {
  FiberSet fibers;
  fibers.density = scene.fibers.density;
  fibers.spacing = scene.spacing;
  fibers.friction = scene.fibers.friction;
  fibers.lever = scene.fibers.lever;
  fibers.clearance = scene.fibers.clearance;
  if (!scene.fibers.present) return fibers;
  Placer placer(scene, geometry, fibers);
  for (const ExplicitFiberSpec& e : scene.fibers.explicitFibers) {
    const Candidate c{e.centre, e.angleDeg * M_PI / 180.0};
    const std::string problem = placer.problemWith(c);
    if (!problem.empty()) {
      errors.push_back({e.path, "fiber at center [" + std::to_string(e.centre.x()) + ", " +
                                    std::to_string(e.centre.y()) + "]: " + problem});
      continue;
    }
    placer.accept(c);
  }
  std::mt19937_64 random(scene.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double l0 = scene.spacing;
  const int n = scene.fibers.particlesPerFiber;
  for (const FiberGenerateSpec& g : scene.fibers.generate) {
    std::size_t fluidInRegion = 0;
    for (std::size_t i = 0; i < geometry.particles.size(); ++i) {
      const Vec2& q = geometry.particles.position[i];
      if (geometry.particles.kind[i] == ParticleKind::Fluid && (q.array() >= g.lo.array()).all() &&
          (q.array() < g.hi.array()).all())
        ++fluidInRegion;
    }
    const long target = std::lround(g.volumeFraction * fluidInRegion / n);
    long made = 0, tries = 0;
    const long maxTries = 2000 * std::max(target, 1L);
    while (made < target && tries++ < maxTries) {
      Candidate c;
      c.centre = g.lo + Vec2(unit(random), unit(random)).cwiseProduct(g.hi - g.lo);
      c.angle = g.orientation == "fixed"  ? g.angleDeg * M_PI / 180.0
                : g.orientation == "flow" ? flowAngle(scene, c.centre)
                                          : M_PI * unit(random);
      const Vec2 half = 0.5 * (n - 1) * l0 * Vec2(std::cos(c.angle), std::sin(c.angle));
      const auto inside = [&](const Vec2& q) { return (q.array() >= g.lo.array()).all() && (q.array() <= g.hi.array()).all(); };
      if (!inside(c.centre - half) || !inside(c.centre + half)) continue;
      if (!placer.problemWith(c).empty()) continue;
      placer.accept(c);
      ++made;
    }
    if (made < target)
      errors.push_back({g.path, "placed only " + std::to_string(made) + " of " + std::to_string(target) +
                                    " fibers without overlap (volume_fraction " +
                                    std::to_string(g.volumeFraction) + " is too high for this region)"});
  }
  placer.build();
  return fibers;
}

std::vector<WallSlab> wallSlabs(const GeometrySpec& spec, double l0) {
  std::vector<WallSlab> slabs;
  for (const WallSpec& w : spec.walls) {
    if (w.isBox) {
      if (w.velocity.norm() > 0) continue;  // moving boxes (the piston) are left to the fluid
      WallSlab s;
      s.a = Vec2(w.lo.x(), w.hi.y());
      s.b = Vec2(w.hi.x(), w.hi.y());
      s.normal = Vec2(0, 1);
      s.thickness = w.hi.y() - w.lo.y();
      slabs.push_back(s);
      continue;
    }
    for (std::size_t k = 0; k + 1 < w.polyline.size(); ++k) {
      const Vec2 d = (w.polyline[k + 1] - w.polyline[k]).normalized();
      WallSlab s;
      s.a = w.polyline[k];
      s.b = w.polyline[k + 1];
      s.normal = w.onLeft ? Vec2(d.y(), -d.x()) : Vec2(-d.y(), d.x());  // away from the layers
      s.thickness = w.layers * l0;
      slabs.push_back(s);
    }
  }
  return slabs;
}

}  // namespace fibermps
