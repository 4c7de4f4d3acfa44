#include "app/Runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <sys/resource.h>

#include "core/StageNames.h"
#include "analysis/FlowAnalysis.h"
#include "app/Observers.h"
#include "app/ProgressLine.h"
#include "app/Simulation.h"
#include "core/HeapPolicy.h"
#include "core/Kernel.h"
#include "core/Parallel.h"
#include "io/AtomicFile.h"
#include "io/CheckpointFile.h"
#include "io/FiberFrameWriter.h"
#include "io/FrameWriter.h"
#include "linear/LinearSolver.h"
#include "mps/FluidSolver.h"
#include "mps/SystemSolverOptions.h"
#include "mps/TimeStep.h"
#include "scene/SummaryJson.h"

namespace fibermps {
namespace {

std::atomic<bool> interrupted{false};
void onInterrupt(int) { interrupted = true; }

double peakMemoryMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // ru_maxrss is in KiB on Linux
}

// Frames of an earlier run into the same folder would mix with this one's.
void removeStaleFrames(const std::filesystem::path& dir) {
  std::error_code ec;
  for (const char* series : {"frames", "fibers"}) {
    const auto frames = dir / series;
    if (!std::filesystem::is_directory(frames, ec)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(frames, ec))
      if (entry.path().extension() == ".vtp") std::filesystem::remove(entry.path(), ec);
  }
  std::filesystem::remove(dir / "fibers.pvd", ec);
}

// The stages a run times, in the order a step runs them: the simulation's, the
// observers', then output.
std::vector<std::string> stageList(const Simulation& simulation,
                                   const std::vector<std::unique_ptr<RunObserver>>& observers) {
  std::vector<std::string> names = simulation.stages();
  for (const auto& observer : observers)
    for (const std::string& stage : observer->stages()) names.push_back(stage);
  names.push_back(stage::kOutput);
  return names;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

}  // namespace

std::string describeScene(const LoadedScene& loaded) {
  const Scene& s = loaded.scene;
  const ParticleSet& p = loaded.geometry.particles;
  const Kernel k = makeKernel(s.spacing, s.reOverL0);
  const double viscous = viscousTimeStepLimit(s.solver, k);
  const ViscosityScheme scheme = s.solver.fluid.viscosityScheme;
  std::ostringstream out;
  out.precision(4);
  out << "Scene \"" << s.name << "\" (seed " << s.seed << ") is valid: " << p.count(ParticleKind::Fluid)
      << " fluid, " << p.count(ParticleKind::Wall) << " wall and " << p.count(ParticleKind::DummyWall)
      << " dummy wall particles at l0 = " << s.spacing << " m (re = " << s.reOverL0
      << " l0, n0 = " << k.n0 << ", lambda = " << k.lambda / (s.spacing * s.spacing) << " l0^2). "
      << "Time 0 to " << s.solver.time.end << " s with dt = min(Courant " << s.solver.time.courant
      << " x l0 / u_max, ";
  const double gravity = gravityTimeStepLimit(s.solver, k);
  if (std::isfinite(gravity)) out << "gravity limit " << gravity << " s, ";
  if (scheme == ViscosityScheme::Explicit && std::isfinite(viscous)) out << "explicit viscous limit " << viscous << " s, ";
  out << "dt_max " << s.solver.time.dtMax << " s)";
  if (std::isfinite(viscous))
    out << "; the explicit viscous limit is " << viscous << " s"
        << (scheme == ViscosityScheme::Auto ? " (auto: explicit viscosity when dt is within it, implicit otherwise)" : "");
  // The stages from the objects a run builds (on a copy: building them may touch the particles).
  LoadedScene planned = loaded;
  const Simulation simulation(planned);
  const std::vector<std::string> stages = stageList(simulation, makeObservers(planned, simulation));
  const bool findsSurface = std::find(stages.begin(), stages.end(), stage::kFreeSurface) != stages.end();
  out << ". Stages: " << joined(stages) << ". Predictor: " << nameOf(scheme) << " viscosity, nu = "
      << s.solver.fluid.kinematicViscosity() << " m^2/s"
      << (s.solver.fluid.viscousTerm == ViscousTerm::Stress ? ", the pair term along each pair" : "")
      << (scheme == ViscosityScheme::Explicit ? std::string() : ", solver " + describe(viscousSolverOptions(s.solver)))
      << ". ";
  if (findsSurface) out << "Free surface: n < " << s.solver.pressure.freeSurfaceBeta << " n0. ";
  out << "Pressure Poisson: " << describe(pressureSolverOptions(s.solver, findsSurface)) << ", "
      << (s.solver.pressure.source == PressureSource::Mixed ? "mixed" : "pnd") << " source. Correction: "
      << nameOf(s.solver.pressure.gradient) << " pressure gradient, with collision guard. Output every "
      << s.output.every << " s (about " << static_cast<long>(std::ceil(s.solver.time.end / s.output.every - 1e-9)) + 1
      << " frames).";
  const FiberSet& fibers = loaded.geometry.fibers;
  if (!fibers.empty()) {
    out << " Fibers: " << fibers.size() << " of " << s.fibers.particlesPerFiber << " particles ("
        << p.count(ParticleKind::Fiber) << " fiber particles, density " << fibers.density
        << " kg/m^3), rigid in the implicit viscous solve, ";
    if (fibers.rotation == FiberRotation::ParticleFit)
      out << "turned by the rigid fit to their particles' displacements (Eq. 12)";
    else if (std::isinf(fibers.equivalentAspectRatio))
      out << "Jeffery rotation with r_e = infinite (a line, lambda = 1)";
    else
      out << "Jeffery rotation with r_e = " << fibers.equivalentAspectRatio;
    out << ", rigid stage in Bullet against " << loaded.geometry.wallSlabs.size() << " wall slabs (friction "
        << fibers.friction << ")" << (s.jeffery.enabled ? "; Jeffery tracker writes jeffery.csv and jeffery.svg" : "")
        << ".";
  }
  if (s.fibers.inflow.enabled)
    out << " Fibers enter with the resin: " << 100 * s.fibers.inflow.volumeFraction << " % of the inserted particles, "
        << nameOf(s.fibers.inflow.orientation) << (s.fibers.inflow.orientation == FiberOrientation::Fixed ? " angle" : "")
        << " orientation.";
  if (s.orientationModel.enabled) {
    const OrientationModelSpec& m = s.orientationModel;
    out << " Orientation model on the fluid particles: r = "
        << m.aspectRatio << ", " << m.cells << " cells, " << (m.initial == ModelStart::Aligned ? "aligned" : "isotropic");
    if (m.initial == ModelStart::Aligned) out << " at " << m.angleDeg << " deg";
    out << " start, C_I =";
    for (double c : m.interaction) out << " " << c;
    out << ".";
  }
  return out.str();
}

namespace {

constexpr const char* kCheckpointTag = "fibermps checkpoint";

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// One run of a scene: the time loop, the frames, the checkpoints and the summary. The
// analyses are observers (app/Observers.h), called at the same points of the loop.
class RunLoop {
 public:
  RunLoop(LoadedScene& loaded, const RunOptions& options, RunSummary& summary)
      : loaded_(loaded), scene_(loaded.scene), particles_(loaded.geometry.particles), dir_(options.outputDir),
        options_(options), summary_(summary), simulation_(loaded), solver_(simulation_.fluid()),
        observers_(makeObservers(loaded, simulation_)),
        end_(scene_.solver.time.end), eps_(1e-12 * std::max(1.0, end_)) {
    summary_.sceneName = scene_.name;
    summary_.seed = scene_.seed;
    summary_.endTime = end_;
    for (int k = 0; k < kParticleKindCount; ++k) summary_.particleCounts[k] = particles_.count(ParticleKind(k));
    summary_.viscosityScheme = nameOf(scene_.solver.fluid.viscosityScheme);
    summary_.viscousTerm = nameOf(scene_.solver.fluid.viscousTerm);
    summary_.pressureSolver = nameOf(scene_.solver.pressure.solver);
    summary_.checkpointEvery = options_.checkpointEvery;
    summary_.stages = stageList(simulation_, observers_);
    for (const auto& observer : observers_)
      for (double t : observer->eventTimes()) eventTimes_.push_back(t);
    std::sort(eventTimes_.begin(), eventTimes_.end());
    writesPnd_ = std::find(scene_.output.fields.begin(), scene_.output.fields.end(), "pnd") !=
                 scene_.output.fields.end();
  }

  // resume: the checkpoint's state after its scene, or nullptr for a run from the start.
  int run(StateReader* resume) {
    try {
      std::filesystem::create_directories(dir_);
      frames_ = std::make_unique<FrameWriter>(dir_.string(), scene_.output.fields);
      if (simulation_.rigid()) fiberFrames_ = std::make_unique<FiberFrameWriter>(dir_.string());
    } catch (const std::exception& e) {
      return finish("error", e.what(), 1);
    }
    if (resume && !loadState(*resume)) return 2;  // nothing written: the run's files stay as they were
    try {
      return loop(resume != nullptr);
    } catch (const std::exception& e) {
      return finish("error", e.what(), 1);
    }
  }

 private:
  int loop(bool resumed) {
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    // The scene as run, every default filled in: `fibermps run DIR/scene.json` repeats it.
    if (!writeFileAtomically((dir_ / "scene.json").string(), scene_.resolvedJson + "\n"))
      return finish("error", "cannot write " + (dir_ / "scene.json").string(), 1);
    if (!resumed) {
      removeStaleFrames(dir_);
      writeFrame(particles_, simulation_.fibers(), 0.0);
      for (const auto& observer : observers_) observer->start(moment(0.0));
    }
    ProgressLine progress(options_.quiet, solver_.stepCount(), time_, progressShare());
    // The state at the start of the current step: when the step fails it becomes the last
    // frame, so the diagnosis can be read off the particles as they were just before.
    ParticleSet beforeStep;
    FiberSet fibersBeforeStep;
    while (time_ < end_ - eps_) {
      if (interrupted) {
        progress.finish();
        std::string message = "stopped by a signal at t = " + std::to_string(time_) + " s";
        if (options_.checkpointEvery > 0)
          message += writeCheckpoint() ? "; checkpoint written, `fibermps resume " + dir_.string() + "` continues"
                                       : "; the checkpoint could not be written";
        return finish("interrupted", message, 1);
      }
      const double nextFrameTime = std::min(end_, (frameIndex_ + 1) * scene_.output.every);
      const double dt = nextTimeStep(nextFrameTime);
      if (!(dt >= scene_.solver.time.dtMin)) {
        progress.finish();
        return finish("unstable", "time step " + std::to_string(dt) + " s fell below " +
                                      std::to_string(scene_.solver.time.dtMin) + " s at t = " +
                                      std::to_string(time_) + " s", 3);
      }
      beforeStep = particles_;
      if (fiberFrames_) fibersBeforeStep = simulation_.fibers();
      const StepOutcome outcome = simulation_.step(dt);
      if (!outcome.ok) {
        progress.finish();
        if (lastFrameTime_ < time_) writeFrame(beforeStep, fibersBeforeStep, time_);
        return finish("unstable", outcome.message + " (t = " + std::to_string(time_ + dt) +
                                      " s; the last frame, t = " + std::to_string(time_) +
                                      " s, is the state before this step)", 3);
      }
      time_ += dt;
      if (std::abs(time_ - nextEvent_) <= eps_) time_ = nextEvent_;
      reportFirstLoss(progress);
      bool complete = false;
      for (const auto& observer : observers_) complete |= observer->afterStep(moment(dt));
      if (time_ >= nextFrameTime - eps_) {
        time_ = nextFrameTime;
        ++frameIndex_;
        writeFrame(particles_, simulation_.fibers(), time_);
      }
      summary_.simulatedTime = time_;
      if (progress.due()) progress.update(solver_.stepCount(), time_, end_, dt, particles_.size(), progressShare());
      if (complete) {
        if (lastFrameTime_ < time_) writeFrame(particles_, simulation_.fibers(), time_);
        progress.finish();
        return finish("ok", "the cavity is full at t = " + std::to_string(time_) + " s", 0);
      }
      if (options_.checkpointEvery > 0 && time_ < end_ - eps_ &&
          time_ >= (checkpointIndex_ + 1) * options_.checkpointEvery - eps_) {
        while (time_ >= (checkpointIndex_ + 1) * options_.checkpointEvery - eps_) ++checkpointIndex_;
        if (!writeCheckpoint()) {
          progress.finish();
          return finish("error", "cannot write the checkpoint " + checkpointPath(dir_.string()), 1);
        }
        if (options_.stopAfterCheckpoints > 0 && summary_.checkpointsWritten >= options_.stopAfterCheckpoints) {
          progress.finish();
          return finish("interrupted", "stopped after checkpoint " + std::to_string(summary_.checkpointsWritten) +
                                           " at t = " + std::to_string(time_) + " s", 1);
        }
      }
    }
    progress.finish();
    return finish("ok", "reached the end time", 0);
  }

  // The stable dt, shortened to land exactly on the next frame or event without a sliver
  // step just before it: when the event is less than 0.1 % further than dt, two half
  // steps reach it (stretching dt to it could exceed the Courant limit, which the fluid
  // step refuses).
  double nextTimeStep(double nextFrameTime) {
    nextEvent_ = nextFrameTime;
    for (double t : eventTimes_)
      if (t > time_ + eps_) {
        nextEvent_ = std::min(nextEvent_, t);
        break;
      }
    double dt = chooseTimeStep(particles_, solver_.kernel(), scene_.solver).dt;
    if (time_ + dt >= nextEvent_)
      dt = nextEvent_ - time_;
    else if (time_ + dt > nextEvent_ - 1e-3 * dt)
      dt = 0.5 * (nextEvent_ - time_);
    return dt;
  }

  // Once a run: resin leaving the domain is removed, which a user should know.
  void reportFirstLoss(ProgressLine& progress) {
    if (lossReported_ || solver_.stats().fluidLost == 0) return;
    lossReported_ = true;
    progress.finish();
    const Domain& d = loaded_.geometry.domain;
    std::fprintf(stderr,
                 "fibermps: note: at t = %g s resin particles left the domain [%g, %g] x [%g, %g] and were removed; "
                 "summary.json counts them (particles_lost), more than %g %% of the resin gone stops the run\n",
                 time_, d.lo.x(), d.hi.x(), d.lo.y(), d.hi.y(), 100.0 * scene_.solver.stability.maxLostShare);
  }

  RunMoment moment(double dt) { return {time_, dt, particles_, simulation_.fibers(), solver_.timers()}; }

  double progressShare() const {
    for (const auto& observer : observers_)
      if (const double share = observer->progress(particles_); share >= 0.0) return share;
    return -1.0;
  }

  void writeFrame(const ParticleSet& state, const FiberSet& fibers, double time) {
    lastFrameTime_ = time;
    ScopedStageTimer t(solver_.timers(), stage::kOutput);
    if (writesPnd_) solver_.numberDensityOf(state, framePnd_);
    std::vector<NamedField> fields;
    for (const auto& observer : observers_) observer->addFrameFields(state, fibers, fields);
    frames_->write(state, time, fields, writesPnd_ ? &framePnd_ : nullptr);
    if (fiberFrames_)
      fiberFrames_->write(fibers, time,
                          solver_.fitsFiberFlow() ? fiberFlowFields(fibers, solver_.fiberFlow()) : std::vector<NamedField>{});
    summary_.framesWritten = frames_->framesWritten();
    for (const auto& observer : observers_) observer->atFrame(dir_);
  }

  // Everything the loop carries from step to step; a checkpoint holds it (and the scene).
  void saveState(StateWriter& out) const {
    out.tag(kCheckpointTag);
    out.putText(scene_.resolvedJson);
    out.put(options_.checkpointEvery);
    out.tag("run");
    out.put(time_);
    out.put(frameIndex_);
    out.put(lastFrameTime_);
    out.put(checkpointIndex_);
    out.put(summary_.wallSeconds);
    frames_->saveState(out);
    if (fiberFrames_) fiberFrames_->saveState(out);
    simulation_.saveState(out);
    for (const auto& observer : observers_) observer->saveState(out);
  }

  // The scene and the checkpoint's schedule were read by resumeRun.
  bool loadState(StateReader& in) {
    try {
      in.expectTag("run");
      in.get(time_);
      in.get(frameIndex_);
      in.get(lastFrameTime_);
      in.get(checkpointIndex_);
      in.get(wallBefore_);
      frames_->loadState(in);
      if (fiberFrames_) fiberFrames_->loadState(in);
      simulation_.loadState(in);
      for (const auto& observer : observers_) observer->loadState(in);
      if (!in.atEnd())
        throw StateError("checkpoint has " + std::to_string(in.offset()) + " bytes of state and more after them");
    } catch (const std::exception& e) {
      summary_.status = "invalid";
      summary_.message = e.what();
      summary_.exitCode = 2;
      return false;
    }
    summary_.resumedFrom = time_;
    summary_.simulatedTime = time_;
    summary_.framesWritten = frames_->framesWritten();
    summary_.wallSeconds = wallBefore_;
    return true;
  }

  bool writeCheckpoint() {
    ScopedStageTimer t(solver_.timers(), stage::kOutput);
    summary_.wallSeconds = wallBefore_ + secondsSince(wallStart_);
    StateWriter out;
    saveState(out);
    if (!writeCheckpointFile(checkpointPath(dir_.string()), out.bytes())) return false;
    ++summary_.checkpointsWritten;
    simulation_.checkpointWritten();
    return true;
  }

  int finish(const std::string& status, const std::string& message, int code) {
    summary_.message = message;
    summary_.simulatedTime = time_;
    for (int k = 0; k < kParticleKindCount; ++k) summary_.particleCountsAtEnd[k] = particles_.count(ParticleKind(k));
    std::vector<std::string> failures;
    for (const auto& observer : observers_) observer->finish(moment(0.0), status == "ok", dir_, summary_, failures);
    for (const std::string& path : failures) summary_.message += "; cannot write " + path;
    if (!failures.empty() && code == 0) code = 1;
    summary_.fibers = simulation_.fibers().size();
    if (const FiberCoupler* rigid = simulation_.rigid()) {
      summary_.maxFiberContacts = rigid->stats().maxContacts;
      summary_.maxOutOfPlane = rigid->stats().maxOutOfPlane;
      summary_.fluidMovedOutOfFibers = solver_.stats().fluidMovedOutOfFibers;
    }
    const FluidStats& stats = solver_.stats();
    summary_.status = status;
    summary_.exitCode = code;
    summary_.steps = solver_.stepCount();
    summary_.stageSeconds = solver_.timers().entries();
    summary_.solverIterationsMean =
        stats.pressureSolves ? double(stats.pressureIterationsTotal) / stats.pressureSolves : 0.0;
    summary_.solverIterationsMax = stats.pressureIterationsMax;
    summary_.pressureMethods = solver_.methods().pressure;
    summary_.viscosityMethods = solver_.methods().viscosity;
    summary_.maxPndDeviation = stats.maxPndDeviation;
    summary_.correctionsLimited = stats.correctionsLimited;
    summary_.shiftsLimited = stats.shiftsLimited;
    summary_.fluidLost = stats.fluidLost;
    summary_.explicitViscositySteps = stats.explicitViscositySteps;
    summary_.implicitViscositySteps = stats.implicitViscositySteps;
    summary_.viscosityIterationsMean =
        stats.implicitViscositySteps ? double(stats.viscosityIterationsTotal) / stats.implicitViscositySteps : 0.0;
    summary_.peakMemoryMiB = peakMemoryMiB();
    summary_.threads = threadCount();
    summary_.hugePages = heapOnHugePages();
    summary_.wallSeconds = wallBefore_ + secondsSince(wallStart_);
    if (!writeFileAtomically((dir_ / "summary.json").string(), summaryToJson(summary_)) && code == 0) return 1;
    return code;
  }

  const std::chrono::steady_clock::time_point wallStart_ = std::chrono::steady_clock::now();
  LoadedScene& loaded_;
  Scene& scene_;
  ParticleSet& particles_;
  const std::filesystem::path dir_;
  const RunOptions& options_;
  RunSummary& summary_;
  Simulation simulation_;
  FluidSolver& solver_;
  std::vector<std::unique_ptr<RunObserver>> observers_;
  std::vector<double> eventTimes_;  // of the observers, sorted; frames come on top
  const double end_, eps_;
  bool writesPnd_ = false;
  bool lossReported_ = false;
  std::vector<double> framePnd_;
  std::unique_ptr<FrameWriter> frames_;
  std::unique_ptr<FiberFrameWriter> fiberFrames_;
  double time_ = 0.0;
  double nextEvent_ = 0.0;
  long frameIndex_ = 0;
  double lastFrameTime_ = -1.0;
  long checkpointIndex_ = 0;  // checkpoints due so far, at (k + 1) x checkpointEvery
  double wallBefore_ = 0.0;   // wall time of the processes before a resume
};

}  // namespace

std::string checkpointPath(const std::string& outputDir) {
  return (std::filesystem::path(outputDir) / "checkpoint.bin").string();
}

int runScene(LoadedScene& loaded, const RunOptions& options, RunSummary& summary) {
  return RunLoop(loaded, options, summary).run(nullptr);
}

int resumeRun(const RunOptions& options, RunSummary& summary) {
  const auto refuse = [&](const std::string& message) {
    summary.status = "invalid";
    summary.message = message;
    summary.exitCode = 2;
    return 2;
  };
  std::string payload, problem;
  const std::string path = checkpointPath(options.outputDir);
  if (!readCheckpointFile(path, payload, problem)) return refuse(problem);
  StateReader in(payload);
  std::string sceneText;
  RunOptions resumed = options;
  try {
    in.expectTag(kCheckpointTag);
    in.getText(sceneText);
    in.get(resumed.checkpointEvery);
  } catch (const StateError& e) {
    return refuse(path + ": " + e.what());
  }
  std::vector<std::string> overrides;
  if (options.endTime > 0.0) {
    char end[48];
    std::snprintf(end, sizeof end, "time.end=%.17g", options.endTime);
    overrides.push_back(end);
  }
  LoadedScene loaded = loadSceneText(sceneText, overrides);
  if (!loaded.ok())
    return refuse(path + ": its scene is not valid for this fibermps" + (overrides.empty() ? "" : " with --end") +
                  ": " + loaded.errors.front().line());
  if (options.sceneRead) options.sceneRead(static_cast<long>(loaded.geometry.particles.size()));
  const int code = RunLoop(loaded, resumed, summary).run(&in);
  if (code == 2) summary.message = path + ": " + summary.message;
  return code;
}

}  // namespace fibermps
