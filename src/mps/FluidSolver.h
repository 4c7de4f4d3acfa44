#pragma once
// One semi-implicit MPS step, read top to bottom in step(): neighbour search,
// predictor, free surface, pressure Poisson, correction, collision guard.
#include <memory>
#include <string>
#include <vector>

#include "core/CellGrid.h"
#include "core/Domain.h"
#include "core/Jeffery.h"
#include "core/Kernel.h"
#include "core/ParticleSet.h"
#include "core/StageTimers.h"
#include "core/StateStream.h"
#include "linear/LinearSolver.h"
#include "mps/ParticleShifting.h"
#include "mps/PressurePoisson.h"
#include "mps/Settings.h"
#include "mps/StokesPressure.h"
#include "mps/UnknownSet.h"
#include "mps/ViscosityImplicit.h"
#include "mps/WallMotion.h"

namespace fibermps {

struct FluidStats {
  long pressureSolves = 0;
  long pressureIterationsTotal = 0;
  long pressureIterationsMax = 0;
  double maxPndDeviation = 0.0;  // over movable particles off the free surface
  int lastSurfaceCount = 0;
  long neighbourRebuilds = 0;    // extra searches because particles moved beyond the skin
  long explicitViscositySteps = 0;
  long implicitViscositySteps = 0;
  long viscosityIterationsTotal = 0;
  long fluidMovedOutOfFibers = 0;  // particle moves by the fiber clearance
  long correctionsLimited = 0;     // pressure corrections cut to pressure.max_correction
  long shiftsLimited = 0;          // particle shifts cut to the cap
  std::size_t rigidFibersLastStep = 0;  // fibers the last implicit viscous solve held rigid
  long fluidLost = 0;              // resin particles removed when they left the domain
};

// The methods that solved the systems in this process, each once, in the order first used
// (what "auto" picked). Not in a checkpoint: a resumed run reports its own.
struct SolverMethods {
  std::vector<std::string> pressure, viscosity;
};

struct StepOutcome {
  bool ok = true;
  std::string message;  // diagnosis when !ok
};

class FluidSolver {
 public:
  FluidSolver(ParticleSet& particles, const Domain& domain, const Kernel& kernel,
              const SolverSettings& settings);

  StepOutcome step(double dt);

  // Stage names this solver runs, in step order.
  std::vector<std::string> stages() const;
  StageTimers& timers() { return timers_; }
  const FluidStats& stats() const { return stats_; }
  const SolverMethods& methods() const { return methods_; }
  const Kernel& kernel() const { return kernel_; }
  const Domain& domain() const { return domain_; }
  const SolverSettings& settings() const { return settings_; }
  long stepCount() const { return steps_; }
  InflowEmitter* emitter() { return emitter_.get(); }
  const InflowEmitter* emitter() const { return emitter_.get(); }
  // The stable ids of the resin particles the inflow inserted in the last step (a column
  // or nothing), for the caller to hand on (fibers from the inflow).
  const std::vector<int>& insertedIds() const { return insertedIds_; }
  // Fibers to keep rigid inside the implicit viscous solve (the rigid stage runs after
  // step(); see app/Simulation). fibers must outlive the solver.
  // Everything a step carries to the next besides the particles (step count, Stokes
  // pressure, piston, moving walls, statistics, stage times), for checkpoints.
  void saveState(StateWriter& out) const;
  void loadState(StateReader& in);
  // The number density of every particle of state at its positions (a frame's: the
  // particles' own pnd is the last step's at r*, and 0 for particles inserted since).
  void numberDensityOf(const ParticleSet& state, std::vector<double>& pnd) const;
  // The flow around each fiber in the last step's viscous predictor, for the rigid stage's
  // Jeffery rotation (mps/FiberAmbientFlow.h); empty without fibers and with the particle
  // fit, which fits no flow (fitsFiberFlow).
  const std::vector<AmbientFlow>& fiberFlow() const { return fiberFlow_; }
  // Jeffery's rotation needs the flow around each fiber; the particle fit does not.
  bool fitsFiberFlow() const { return fibers_ && fibers_->rotation == FiberRotation::Jeffery; }
  void setFibers(const FiberSet* fibers) {
    fibers_ = fibers;
    implicitViscosity_.setFibers(fibers, settings_.fluid.density, settings_.gravity);
  }

 private:
  void searchNeighbours();
  bool clearsFibers() const { return fibers_ && fibers_->clearance > 0.0; }
  bool hasGravity() const { return settings_.gravity.squaredNorm() > 0.0; }
  // Number density and support_ at r*; false (with the diagnosis in problem) when the
  // predictor has thrown a particle out of the domain or produced non-finite positions.
  bool updateNumberDensity(std::string& problem);

  ParticleSet& particles_;
  Domain domain_;
  Kernel kernel_;
  SolverSettings settings_;
  std::unique_ptr<LinearSolver> pressureSolver_;
  UnknownSet pressureUnknowns_;  // the pressure system's particles, for its solver's kept setup
  ImplicitViscosity implicitViscosity_;
  const FiberSet* fibers_ = nullptr;  // none: a scene without fibers
  StokesPressure stokesPressure_;
  std::unique_ptr<InflowEmitter> emitter_;  // only when the scene has inflow
  std::vector<int> insertedIds_;
  WallMotion wallMotion_;
  double searchRadius_ = 0.0;
  bool findsFreeSurface_ = true;  // false: the fluid fills its container

  CellGrid grid_;
  NeighbourList neighbours_;  // within the search radius: re and a skin
  NeighbourList support_;     // of those, the pairs within re at r* (numberDensity)
  RowBuffers<int> supportBuffers_;
  PressureSystem pressure_;
  std::vector<Vec2> searchPosition_;
  std::vector<Vec2> scratch_;
  std::vector<int> neighbourCount_;
  std::vector<AmbientFlow> fiberFlow_;
  ShiftingBuffers shifting_;
  StageTimers timers_;
  FluidStats stats_;
  SolverMethods methods_;
  long steps_ = 0;
};

}  // namespace fibermps
