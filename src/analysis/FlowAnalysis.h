#pragma once
// What a scene may ask of the flow after each step, beyond the fluid and the fibers: the
// velocity gradient (shear rate, vorticity; paper Fig. 14), the speed over the injection
// speed (Fig. 15) and the continuum orientation model that rides on the gradient. A scene
// that asks for none of them has no FlowAnalysis and pays nothing.
#include <memory>
#include <string>
#include <vector>

#include "analysis/OrientationModel.h"
#include "core/CellGrid.h"
#include "core/FiberSet.h"
#include "core/Jeffery.h"
#include "core/NamedField.h"
#include "core/StageTimers.h"
#include "mps/VelocityGradient.h"

namespace fibermps {

struct FlowAnalysisSpec {
  std::vector<std::string> fields;  // frame fields it computes (of knownOutputFields)
  OrientationModelSpec model;
  double injectionSpeed = 0.0;      // for relative_speed
  bool needed() const { return model.enabled || !fields.empty(); }
};

// The flow each fiber's Jeffery rotation was computed from in the last step (the fitted
// gradient, mps/FiberAmbientFlow.h), as fiber-frame cell data: flow_shear_rate
// sqrt(2 E:E) and flow_vorticity dv/dx - du/dy (1/s, as the particle fields), and
// flow_fitted (1 where a flow was fitted; 0 with both rates 0 where it was not, and at t = 0).
std::vector<NamedField> fiberFlowFields(const FiberSet& fibers, const std::vector<AmbientFlow>& flow);

class FlowAnalysis {
 public:
  FlowAnalysis(const FlowAnalysisSpec& spec, const Kernel& kernel, const Domain& domain);

  // The stages it adds to a run, in order.
  std::vector<std::string> stages() const;
  // After a step of dt: the gradient at the new positions, then the model over dt.
  void afterStep(const ParticleSet& particles, double dt, StageTimers& timers);
  // The frame fields it was asked for, at the state of the last afterStep (or the start).
  std::vector<NamedField> frameFields(const ParticleSet& particles, const FiberSet& fibers);
  const OrientationModel* model() const { return model_.get(); }
  // Particles whose neighbours did not span the plane at the last gradient (plain model).
  int plainGradients() const { return plainGradients_; }

  void saveState(StateWriter& out) const;
  void loadState(StateReader& in);

 private:
  bool needsGradient() const;
  void computeGradient(const ParticleSet& particles);
  // The model's gradient: each fluid particle's L averaged once over its fluid neighbours
  // (weights w, itself 1). L from the corrected velocities carries the pressure
  // correction's particle-scale noise, which would turn the model's fibers like rotary
  // diffusion (scenes/README.md); one pass removes most of it, more passes little. The
  // explicit fibers likewise turn in a flow fitted over several l0
  // (mps/FiberAmbientFlow.h). Frame fields keep the particle's own L.
  void averageForModel(const ParticleSet& particles);

  FlowAnalysisSpec spec_;
  Kernel kernel_;
  Domain domain_;
  std::unique_ptr<OrientationModel> model_;
  CellGrid grid_;
  NeighbourList list_;
  std::vector<std::uint8_t> movable_;
  std::vector<Mat2> gradient_;
  std::vector<Mat2> modelGradient_;
  std::size_t gradientFor_ = 0;  // particle count gradient_ was computed for (0: none yet)
  int plainGradients_ = 0;
};

// The part of a scene's frame fields that FlowAnalysis computes.
std::vector<std::string> flowFields(const std::vector<std::string>& fields);
// a11, a12 and orientation_angle: the frame fields that need the orientation model.
bool isOrientationModelField(const std::string& field);

}  // namespace fibermps
