#include "mps/FluidSolver.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/StageNames.h"
#include "mps/CollisionGuard.h"
#include "mps/FiberAmbientFlow.h"
#include "mps/FiberClearance.h"
#include "mps/FreeSurface.h"
#include "mps/Gravity.h"
#include "mps/Operators.h"
#include "mps/PressureCorrection.h"
#include "mps/StabilityCheck.h"
#include "mps/SurfacePressure.h"
#include "mps/SystemSolverOptions.h"
#include "mps/TimeStep.h"
#include "mps/ViscosityExplicit.h"

namespace fibermps {
namespace {
constexpr int kReorderEvery = 25;  // steps between sorting particles by cell

void noteMethod(std::vector<std::string>& methods, const char* method) {
  if (*method != '\0' && std::find(methods.begin(), methods.end(), method) == methods.end()) methods.push_back(method);
}
}

FluidSolver::FluidSolver(ParticleSet& particles, const Domain& domain, const Kernel& kernel,
                         const SolverSettings& settings)
    : particles_(particles), domain_(domain), kernel_(kernel), settings_(settings),
      implicitViscosity_(viscousSolverOptions(settings), settings.fluid.viscousTerm),
      stokesPressure_({settings.fluid.stokesIterations, settings.fluid.stokesRelaxation, settings.fluid.stokesTolerance}),
      wallMotion_(particles, settings.reciprocatingWalls) {
  // The list is built at r^k and reused at r*: the skin covers what two particles can
  // close in during the predictor (checked each step, rebuilt when exceeded).
  searchRadius_ = kernel_.re + (2.0 * settings_.time.courant + 0.2) * kernel_.l0;
  if (settings_.inflow.enabled) emitter_ = std::make_unique<InflowEmitter>(settings_.inflow, particles_, kernel_.l0);
  // A container the fluid fills, with nothing flowing in and no wall moving away, keeps no
  // free surface to find (see fluidFillsContainer).
  findsFreeSurface_ = emitter_ || !wallMotion_.onlySlidesAlongPeriodicAxes(domain_) ||
                      !fluidFillsContainer(particles_, domain_, 2.0 * kernel_.l0);
  pressureSolver_ = makeLinearSolver(pressureSolverOptions(settings, findsFreeSurface_));
  if (!findsFreeSurface_) std::fill(particles_.freeSurface.begin(), particles_.freeSurface.end(), 0);
}

std::vector<std::string> FluidSolver::stages() const {
  // In the order step() runs them.
  std::vector<std::string> names = {stage::kNeighbourSearch};
  if (clearsFibers()) names.push_back(stage::kFiberClearance);
  if (hasGravity()) names.push_back(stage::kGravity);
  names.push_back(stage::kPredictor);
  if (fitsFiberFlow()) names.push_back(stage::kFiberFlow);
  names.push_back(stage::kNumberDensity);
  if (findsFreeSurface_) names.push_back(stage::kFreeSurface);
  for (const char* name : {stage::kPressureAssemble, stage::kPressureSolve, stage::kCorrection}) names.push_back(name);
  if (settings_.fluid.shifting > 0.0) names.push_back(stage::kShifting);
  if (wallMotion_.any()) names.push_back(stage::kMovingWalls);
  if (emitter_) names.push_back(stage::kInflow);
  return names;
}

void FluidSolver::searchNeighbours() {
  if (steps_ % kReorderEvery == 0) {
    grid_.build(particles_.position, domain_, searchRadius_);
    particles_.reorder(grid_.particlesByCell());
  }
  grid_.build(particles_.position, domain_, searchRadius_);
  grid_.findNeighbours(particles_.position, domain_, searchRadius_, neighbours_);
  searchPosition_ = particles_.position;
}

bool FluidSolver::updateNumberDensity(std::string& problem) {
  // Rebuild when some particle moved more than half the skin since the search.
  const double halfSkin = 0.5 * (searchRadius_ - kernel_.re);
  double moved2 = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i)
    moved2 = std::max(moved2, domain_.minimumImage(particles_.position[i] - searchPosition_[i]).squaredNorm());
  if (!std::isfinite(moved2) || moved2 > halfSkin * halfSkin) {
    // Before a search over the new positions: a particle far outside would size the grid.
    problem = checkStability(particles_, domain_, kernel_, StabilitySettings{1e300});
    if (!problem.empty()) return false;
    grid_.build(particles_.position, domain_, searchRadius_);
    grid_.findNeighbours(particles_.position, domain_, searchRadius_, neighbours_);
    searchPosition_ = particles_.position;
    ++stats_.neighbourRebuilds;
  }
  numberDensity(Neighbourhood{particles_.position, neighbours_, kernel_, domain_}, particles_.pnd,
                neighbourCount_, support_, supportBuffers_);
  return true;
}

void FluidSolver::numberDensityOf(const ParticleSet& state, std::vector<double>& pnd) const {
  CellGrid grid;
  NeighbourList list;
  std::vector<int> count;
  grid.build(state.position, domain_, kernel_.re);
  grid.findNeighbours(state.position, domain_, kernel_.re, list);
  numberDensity(Neighbourhood{state.position, list, kernel_, domain_}, pnd, count);
}

StepOutcome FluidSolver::step(double dt) {
  {
    // A caller's dt above the stable limit would throw particles through each other: the
    // step is refused before anything moves (the runner never asks for one).
    const TimeStepChoice stable = stableTimeStep(particles_, kernel_, settings_);
    if (!(dt > 0.0) || dt > stable.dt * (1.0 + 1e-9)) {
      std::ostringstream out;
      out << "step " << steps_ + 1 << ": dt = " << dt << " s refused, nothing moved: ";
      if (dt > 0.0)
        out << "above the stable limit " << stable.dt << " s (" << stable.limitedBy << ")";
      else
        out << "it must be > 0";
      return {false, out.str()};
    }
  }
  // The operators at r* (number density to correction) visit support_, the pairs within
  // re there; the rest visit the whole list (at r^k a pass to find support_ would cost the
  // predictor more than it saves; the Stokes predictor finds its pairs itself).
  const Neighbourhood wide{particles_.position, neighbours_, kernel_, domain_};
  const Neighbourhood nb{particles_.position, support_, kernel_, domain_};
  const double density = settings_.fluid.density;
  const bool implicitStep = !usesExplicitViscosity(settings_, kernel_, dt);
  const bool withStokes = implicitStep && settings_.fluid.stokesIterations > 0;
  insertedIds_.clear();
  {
    ScopedStageTimer t(timers_, stage::kNeighbourSearch);
    searchNeighbours();
  }
  if (clearsFibers()) {
    ScopedStageTimer t(timers_, stage::kFiberClearance);
    stats_.fluidMovedOutOfFibers += keepFluidOutOfFibers(particles_, wide, fibers_->clearance * kernel_.l0, scratch_);
  }
  if (hasGravity()) {
    ScopedStageTimer t(timers_, stage::kGravity);
    applyGravity(particles_, settings_.gravity, dt);
  }
  {
    ScopedStageTimer t(timers_, stage::kPredictor);
    const double nu = settings_.fluid.kinematicViscosity();
    if (!implicitStep) {
      predictExplicitViscosity(particles_, wide, settings_, dt, scratch_);
      ++stats_.explicitViscositySteps;
    } else {
      const ImplicitViscosityReport report =
          withStokes ? stokesPressure_.predict(particles_, wide, implicitViscosity_, nu,
                                               settings_.fluid.viscosity, density, dt)
                     : implicitViscosity_.predict(particles_, wide, nu, Vec2::Zero(), dt);
      ++stats_.implicitViscositySteps;
      stats_.viscosityIterationsTotal += report.iterations;
      stats_.rigidFibersLastStep = report.rigidFibers;
      noteMethod(methods_.viscosity, report.method);
      if (!report.ok) {
        ++steps_;
        return {false, "step " + std::to_string(steps_) + ": " + report.message};
      }
    }
  }
  if (fitsFiberFlow() && !fibers_->empty()) {  // the predictor's flow, before the correction's particle-scale noise
    ScopedStageTimer t(timers_, stage::kFiberFlow);
    fiberAmbientFlow(wide, particles_, *fibers_, fiberFlow_);
  }
  {
    ScopedStageTimer t(timers_, stage::kNumberDensity);
    std::string problem;
    if (!updateNumberDensity(problem)) {
      ++steps_;
      return {false, "step " + std::to_string(steps_) + ", after the predictor: " + problem};
    }
    markPressureCarriers(particles_, nb);
  }
  if (findsFreeSurface_) {
    ScopedStageTimer t(timers_, stage::kFreeSurface);
    stats_.lastSurfaceCount =
        detectFreeSurface(particles_, nb, neighbourCount_, SurfaceCriteria(settings_.pressure));
  }
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (isMovable(particles_.kind[i]) && !particles_.freeSurface[i])
      stats_.maxPndDeviation = std::max(stats_.maxPndDeviation, std::abs(particles_.pnd[i] - kernel_.n0) / kernel_.n0);
  if (withStokes)  // the Poisson step solves for P alone; warm-start it without Q
    for (std::size_t i = 0; i < particles_.size(); ++i) particles_.pressure[i] -= stokesPressure_.at(particles_, i);
  {
    ScopedStageTimer t(timers_, stage::kPressureAssemble);
    assemblePressureSystem(particles_, nb, settings_.pressure, density, dt, pressure_);
    pressureUnknowns_.update(particles_, pressure_.particleOfUnknown, *pressureSolver_);
  }
  {
    ScopedStageTimer t(timers_, stage::kPressureSolve);
    const SolveReport report = pressureSolver_->solve(pressure_.matrix, pressure_.rhs, pressure_.solution);
    noteMethod(methods_.pressure, pressureSolver_->methodFor(pressure_.matrix.rows()));  // decided by now
    ++stats_.pressureSolves;
    stats_.pressureIterationsTotal += report.iterations;
    stats_.pressureIterationsMax = std::max(stats_.pressureIterationsMax, report.iterations);
    if (!report.ok || !pressure_.solution.allFinite()) {
      ++steps_;
      return {false, "pressure solve failed at step " + std::to_string(steps_) + ": " +
                         (report.ok ? std::string("solution is not finite") : report.message)};
    }
    scatterPressure(pressure_, settings_.pressure.clampNegative, particles_);
    if (settings_.pressure.surface == SurfacePressure::Extrapolated)
      extrapolateSurfacePressure(particles_, nb, pressure_.unknownOfParticle);
    // The system is rebuilt every step: freed now, it is not held beside the predictor's.
    pressureSolver_->releaseMatrix();
    releaseIfLarge(pressure_.matrix);
  }
  {
    ScopedStageTimer t(timers_, stage::kCorrection);
    stats_.correctionsLimited += correctWithPressureGradient(particles_, nb, settings_, dt, scratch_);
    applyCollisionGuard(particles_, wide, settings_.collision, dt, scratch_);
    if (withStokes) {  // the pressure of the fluid is P + Q; the next Q starts from it
      for (std::size_t i = 0; i < particles_.size(); ++i) particles_.pressure[i] += stokesPressure_.at(particles_, i);
      stokesPressure_.carryOver(particles_);
    }
    // The stages at r* are done with support_: freed, it is not held through the next
    // predictor.
    releaseIfLarge(support_.index);
  }
  if (settings_.fluid.shifting > 0.0) {
    ScopedStageTimer t(timers_, stage::kShifting);
    stats_.shiftsLimited +=
        shiftParticles(particles_, wide, settings_.fluid.shifting, settings_.fluid.shiftingCap, dt, shifting_).limited;
  }
  if (wallMotion_.any()) {
    ScopedStageTimer t(timers_, stage::kMovingWalls);
    wallMotion_.apply(particles_, dt);
  }
  if (emitter_) {
    ScopedStageTimer t(timers_, stage::kInflow);
    insertedIds_ = emitter_->apply(particles_, dt);
  }
  for (Vec2& p : particles_.position) domain_.wrap(p);
  ++steps_;
  if (const long lost = removeFluidOutside(particles_, domain_); lost > 0) {
    stats_.fluidLost += lost;
    const double share = double(stats_.fluidLost) / double(stats_.fluidLost + particles_.count(ParticleKind::Fluid));
    if (share > settings_.stability.maxLostShare) {
      std::ostringstream out;
      out << "step " << steps_ << ": " << stats_.fluidLost << " resin particles (" << 100.0 * share
          << " %) have left the domain [" << domain_.lo.x() << ", " << domain_.hi.x() << "] x [" << domain_.lo.y()
          << ", " << domain_.hi.y() << "], more than stability.max_lost_share = " << settings_.stability.maxLostShare;
      return {false, out.str()};
    }
  }
  const std::string problem = checkStability(particles_, domain_, kernel_, settings_.stability);
  if (!problem.empty()) return {false, "step " + std::to_string(steps_) + ": " + problem};
  return {};
}


void FluidSolver::saveState(StateWriter& out) const {
  out.tag("fluid solver");
  out.put(steps_);
  out.put(stats_);
  timers_.saveState(out);
  stokesPressure_.saveState(out);
  wallMotion_.saveState(out);
  out.put<std::uint8_t>(emitter_ ? 1 : 0);
  if (emitter_) emitter_->saveState(out);
}

void FluidSolver::loadState(StateReader& in) {
  in.expectTag("fluid solver");
  in.get(steps_);
  in.get(stats_);
  timers_.loadState(in);
  stokesPressure_.loadState(in);
  wallMotion_.loadState(in);
  if ((in.get<std::uint8_t>() != 0) != (emitter_ != nullptr))
    throw StateError("checkpoint: its scene and this one disagree on inflow");
  if (emitter_) emitter_->loadState(in);
}

}  // namespace fibermps
