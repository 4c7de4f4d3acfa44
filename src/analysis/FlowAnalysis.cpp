#include "analysis/FlowAnalysis.h"

#include <algorithm>
#include <cmath>

#include "core/StageNames.h"

namespace fibermps {
namespace {

bool has(const std::vector<std::string>& fields, const char* name) {
  return std::find(fields.begin(), fields.end(), name) != fields.end();
}

}  // namespace

bool isOrientationModelField(const std::string& f) { return f == "a11" || f == "a12" || f == "orientation_angle"; }

std::vector<std::string> flowFields(const std::vector<std::string>& fields) {
  std::vector<std::string> out;
  for (const std::string& f : fields)
    if (f == "shear_rate" || f == "vorticity" || f == "relative_speed" || isOrientationModelField(f)) out.push_back(f);
  return out;
}

FlowAnalysis::FlowAnalysis(const FlowAnalysisSpec& spec, const Kernel& kernel, const Domain& domain)
    : spec_(spec), kernel_(kernel), domain_(domain) {
  if (spec.model.enabled) model_ = std::make_unique<OrientationModel>(spec.model);
}

bool FlowAnalysis::needsGradient() const {
  return model_ || has(spec_.fields, "shear_rate") || has(spec_.fields, "vorticity");
}

std::vector<std::string> FlowAnalysis::stages() const {
  std::vector<std::string> names;
  if (needsGradient()) names.push_back(stage::kVelocityGradient);
  if (model_) names.push_back(stage::kOrientationModel);
  return names;
}

void FlowAnalysis::computeGradient(const ParticleSet& particles) {
  const std::size_t n = particles.size();
  movable_.resize(n);
  for (std::size_t i = 0; i < n; ++i) movable_[i] = isMovable(particles.kind[i]);
  grid_.build(particles.position, domain_, kernel_.re);
  grid_.findNeighbours(particles.position, domain_, kernel_.re, list_);
  const Neighbourhood nb{particles.position, list_, kernel_, domain_};
  plainGradients_ = velocityGradients(nb, particles, movable_, gradient_);
  gradientFor_ = n;
}

void FlowAnalysis::afterStep(const ParticleSet& particles, double dt, StageTimers& timers) {
  if (!needsGradient()) return;
  {
    ScopedStageTimer t(timers, stage::kVelocityGradient);
    computeGradient(particles);
  }
  if (model_) {
    ScopedStageTimer t(timers, stage::kOrientationModel);
    averageForModel(particles);
    model_->advance(particles, modelGradient_, dt);
  }
}

void FlowAnalysis::averageForModel(const ParticleSet& particles) {
  const Neighbourhood nb{particles.position, list_, kernel_, domain_};
  const auto fluid = [&](int j) { return particles.kind[j] == ParticleKind::Fluid; };
  const int n = static_cast<int>(particles.size());
  modelGradient_.assign(gradient_.begin(), gradient_.end());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (!fluid(i)) continue;
    Mat2 sum = gradient_[i];
    double weight = 1.0;
    forEachNeighbour(nb, i, fluid, [&](int j, const Vec2&, double, double w) {
      sum += w * gradient_[j];
      weight += w;
    });
    modelGradient_[i] = sum / weight;
  }
}

std::vector<NamedField> FlowAnalysis::frameFields(const ParticleSet& particles, const FiberSet& fibers) {
  const std::size_t n = particles.size();
  // The first frame comes before any step, and particles may have been inserted since the
  // last gradient: the gradient then is that of the state written.
  if (needsGradient() && gradientFor_ != n) computeGradient(particles);
  std::vector<NamedField> out;
  for (const std::string& name : spec_.fields) {
    NamedField field{name, std::vector<double>(n, 0.0),
                     name == "shear_rate" || name == "vorticity" ? "1/s" : name == "orientation_angle" ? "deg" : "1"};
    for (std::size_t i = 0; i < n; ++i) {
      double& v = field.values[i];
      if (name == "shear_rate") {
        v = shearRate(gradient_[i]);
      } else if (name == "vorticity") {
        v = vorticity(gradient_[i]);
      } else if (name == "relative_speed") {
        v = particles.velocity[i].norm() / spec_.injectionSpeed;
      } else if (isOrientationModelField(name)) {
        // The model on fluid particles (its first C_I), a fiber particle's own fiber, -1 on walls.
        PlanarTensor t;
        if (model_->tracks(particles, i)) {
          t = model_->tensor(particles, i, 0);
        } else if (particles.kind[i] == ParticleKind::Fiber && particles.fiberId[i] >= 0) {
          const double a = fibers.fibers[particles.fiberId[i]].angle;
          t = {std::cos(a) * std::cos(a), std::sin(a) * std::cos(a)};
        } else {
          v = -1.0;
          continue;
        }
        v = name == "a11" ? t.a11 : name == "a12" ? t.a12 : t.principalAngleDegrees();
      }
    }
    out.push_back(std::move(field));
  }
  return out;
}

void FlowAnalysis::saveState(StateWriter& out) const {
  out.tag("flow analysis");
  out.put<std::uint8_t>(model_ ? 1 : 0);
  if (model_) model_->saveState(out);
}

void FlowAnalysis::loadState(StateReader& in) {
  in.expectTag("flow analysis");
  const bool model = in.get<std::uint8_t>() != 0;
  if (model != (model_ != nullptr)) throw StateError("checkpoint: its scene and this one disagree on the orientation model");
  if (model_) model_->loadState(in);
  gradientFor_ = 0;
}

std::vector<NamedField> fiberFlowFields(const FiberSet& fibers, const std::vector<AmbientFlow>& flow) {
  const std::size_t n = fibers.size();
  std::vector<NamedField> out = {{"flow_shear_rate", std::vector<double>(n, 0.0), "1/s"},
                                 {"flow_vorticity", std::vector<double>(n, 0.0), "1/s"},
                                 {"flow_fitted", std::vector<double>(n, 0.0), "1"}};
  for (std::size_t f = 0; f < n && f < flow.size(); ++f) {
    if (!flow[f].fitted) continue;
    out[0].values[f] = shearRate(flow[f].gradient);
    out[1].values[f] = vorticity(flow[f].gradient);
    out[2].values[f] = 1.0;
  }
  return out;
}

}  // namespace fibermps
