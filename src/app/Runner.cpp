#include "app/Runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <sstream>
#include <sys/resource.h>

#include "app/ProgressLine.h"
#include "app/Simulation.h"
#include "core/Kernel.h"
#include "core/Parallel.h"
#include "analysis/FillMonitor.h"
#include "analysis/FlowAnalysis.h"
#include "analysis/LineProbe.h"
#include "analysis/OrientationPlot.h"
#include "analysis/RegionOrientation.h"
#include "io/AtomicFile.h"
#include "io/CheckpointFile.h"
#include "io/FiberFrameWriter.h"
#include "io/FrameWriter.h"
#include "analysis/JefferyOrbit.h"
#include "mps/FluidSolver.h"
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

}  // namespace

std::string describeScene(const LoadedScene& loaded) {
  const Scene& s = loaded.scene;
  const ParticleSet& p = loaded.geometry.particles;
  const Kernel k = makeKernel(s.spacing, s.reOverL0);
  const double viscous = viscousTimeStepLimit(s.solver, k);
  const std::string& scheme = s.solver.fluid.viscosityScheme;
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
  if (scheme == "explicit" && std::isfinite(viscous)) out << "explicit viscous limit " << viscous << " s, ";
  out << "dt_max " << s.solver.time.dtMax << " s)";
  if (std::isfinite(viscous))
    out << "; the explicit viscous limit is " << viscous << " s"
        << (scheme == "auto" ? " (auto: explicit viscosity when dt is within it, implicit otherwise)" : "");
  out << ". Stages: neighbour search, " << (s.solver.gravity.norm() > 0 ? "gravity, " : "") << "predictor ("
      << scheme << " viscosity, nu = " << s.solver.fluid.kinematicViscosity() << " m^2/s"
      << "), free surface (beta " << s.solver.pressure.freeSurfaceBeta << "), pressure Poisson ("
      << s.solver.pressure.solver << ", "
      << (s.solver.pressure.source == PressureSource::Mixed ? "mixed" : "pnd") << " source), correction "
      << "with collision guard, output every " << s.output.every << " s (about "
      << static_cast<long>(std::ceil(s.solver.time.end / s.output.every - 1e-9)) + 1 << " frames).";
  const FiberSet& fibers = loaded.geometry.fibers;
  if (!fibers.empty()) {
    out << " Fibers: " << fibers.size() << " of " << s.fibers.particlesPerFiber << " particles ("
        << p.count(ParticleKind::Fiber) << " fiber particles, density " << fibers.density
        << " kg/m^3), rigid in the implicit viscous solve, Jeffery rotation with r_e = ";
    if (std::isinf(fibers.equivalentAspectRatio))
      out << "infinite (a line, lambda = 1)";
    else
      out << fibers.equivalentAspectRatio;
    out << ", rigid stage in Bullet against " << loaded.geometry.wallSlabs.size() << " wall slabs (friction "
        << fibers.friction << ")" << (s.jeffery.enabled ? "; Jeffery tracker writes jeffery.csv and jeffery.svg" : "")
        << ".";
  }
  if (s.fibers.inflow.enabled)
    out << " Fibers enter with the resin: " << 100 * s.fibers.inflow.volumeFraction << " % of the inserted particles, "
        << s.fibers.inflow.orientation << (s.fibers.inflow.orientation == "fixed" ? " angle" : "") << " orientation.";
  if (s.orientationModel.enabled) {
    const OrientationModelSpec& m = s.orientationModel;
    out << " Orientation model on the fluid particles (velocity gradient and orientation model stages): r = "
        << m.aspectRatio << ", " << m.cells << " cells, " << m.initial;
    if (m.initial == "aligned") out << " at " << m.angleDeg << " deg";
    out << " start, C_I =";
    for (double c : m.interaction) out << " " << c;
    out << ".";
  }
  return out.str();
}

namespace {

constexpr const char* kCheckpointTag = "fibermps checkpoint";

// resume: the checkpoint's state after its scene, or nullptr for a run from the start.
int runFrom(LoadedScene& loaded, const RunOptions& options, RunSummary& summary, StateReader* resume) {
  const auto wallStart = std::chrono::steady_clock::now();
  Scene& scene = loaded.scene;
  ParticleSet& particles = loaded.geometry.particles;
  const std::filesystem::path dir(options.outputDir);
  summary.sceneName = scene.name;
  summary.seed = scene.seed;
  summary.endTime = scene.solver.time.end;
  for (int k = 0; k < kParticleKindCount; ++k)
    summary.particleCounts[k] = particles.count(static_cast<ParticleKind>(k));
  summary.viscosityScheme = scene.solver.fluid.viscosityScheme;
  summary.pressureSolver = scene.solver.pressure.solver;

  Simulation simulation(loaded);
  FluidSolver& solver = simulation.fluid();
  const Kernel& kernel = solver.kernel();
  summary.stages = simulation.stages();
  // Gradient fields and the orientation model, only when the scene asks for them.
  std::unique_ptr<FlowAnalysis> flow;
  {
    FlowAnalysisSpec spec;
    spec.fields = flowFields(scene.output.fields);
    spec.model = scene.orientationModel;
    spec.injectionSpeed = scene.solver.inflow.speed;
    if (spec.needed()) flow = std::make_unique<FlowAnalysis>(spec, kernel, loaded.geometry.domain);
  }
  if (flow)
    for (const std::string& stage : flow->stages()) summary.stages.push_back(stage);
  summary.stages.push_back("output");

  std::unique_ptr<JefferyTracker> jeffery;
  if (scene.jeffery.enabled) jeffery = std::make_unique<JefferyTracker>(scene.jeffery.shearRate, simulation.fibers());

  std::vector<LineProbe> probes;
  for (const LineProbeSpec& spec : scene.probes) probes.emplace_back(spec);
  // Steps land exactly on frame times and on probe window ends.
  std::vector<double> eventTimes;
  for (const LineProbeSpec& spec : scene.probes) {
    eventTimes.push_back(spec.start);
    eventTimes.push_back(spec.end);
  }
  eventTimes.insert(eventTimes.end(), scene.orientation.times.begin(), scene.orientation.times.end());
  std::sort(eventTimes.begin(), eventTimes.end());
  // Orientation statistics when the run reaches each requested time.
  std::vector<RegionSample> orientationSamples;
  std::size_t nextOrientation = 0;
  std::vector<double> orientationTimes = scene.orientation.times;
  std::sort(orientationTimes.begin(), orientationTimes.end());
  // Takes the samples due up to `upTo` (all of them when a run stops early), at `time`.
  const auto sampleOrientation = [&](double time, double upTo) {
    for (; nextOrientation < orientationTimes.size() && orientationTimes[nextOrientation] <= upTo; ++nextOrientation) {
      std::vector<RegionSample> now = sampleRegions(simulation.fibers(), scene.orientation.regions, time);
      if (flow && flow->model()) addModelTensors(*flow->model(), particles, scene.orientation.regions, now);
      orientationSamples.insert(orientationSamples.end(), now.begin(), now.end());
    }
  };

  std::unique_ptr<FillMonitor> fill;
  if (scene.fill.any()) fill = std::make_unique<FillMonitor>(scene.fill, loaded.geometry.domain, scene.spacing);

  double wallBefore = 0.0;  // wall time of the processes before a resume
  const auto finish = [&](const std::string& status, const std::string& message, int code) {
    summary.message = message;
    for (int k = 0; k < kParticleKindCount; ++k)
      summary.particleCountsAtEnd[k] = particles.count(static_cast<ParticleKind>(k));
    if (fill) {
      summary.fillWatched = true;
      summary.fullAt = fill->fullAt();
      summary.fillEvents = fill->eventTimes();
    }
    for (const LineProbe& probe : probes) {
      if (!probe.hasSamples()) continue;
      const std::string path = (dir / ("probe_" + probe.spec().name + ".csv")).string();
      if (!writeFileAtomically(path, probe.csv())) {
        if (code == 0) code = 1;
        summary.message += "; cannot write " + path;
      }
    }
    if (!scene.orientation.regions.empty()) {
      const std::string csvPath = (dir / "orientation.csv").string(), svgPath = (dir / "orientation.svg").string();
      const std::string title = scene.name + ", seed " + std::to_string(scene.seed);
      if (!writeFileAtomically(csvPath, regionSamplesCsv(orientationSamples)) ||
          !writeFileAtomically(svgPath, orientationHistogramsSvg(orientationSamples, title))) {
        if (code == 0) code = 1;
        summary.message += "; cannot write " + csvPath + " or " + svgPath;
      }
    }
    if (jeffery) {
      const std::string csvPath = (dir / "jeffery.csv").string(), svgPath = (dir / "jeffery.svg").string();
      if (!writeFileAtomically(csvPath, jeffery->csv()) || !writeFileAtomically(svgPath, jeffery->svg())) {
        if (code == 0) code = 1;
        summary.message += "; cannot write " + csvPath + " or " + svgPath;
      }
      summary.jefferyPeriods.clear();
      summary.jefferyAspectRatios.clear();
      for (std::size_t f = 0; f < simulation.fibers().size(); ++f) {
        summary.jefferyPeriods.push_back(jeffery->period(f));
        summary.jefferyAspectRatios.push_back(effectiveAspectRatio(scene.jeffery.shearRate, jeffery->period(f)));
      }
    }
    summary.fibers = simulation.fibers().size();
    if (const FiberCoupler* rigid = simulation.rigid()) {
      summary.maxFiberContacts = rigid->stats().maxContacts;
      summary.maxOutOfPlane = rigid->stats().maxOutOfPlane;
      summary.fluidMovedOutOfFibers = solver.stats().fluidMovedOutOfFibers;
    }
    const FluidStats& stats = solver.stats();
    summary.status = status;
    summary.exitCode = code;
    summary.steps = solver.stepCount();
    summary.stageSeconds = solver.timers().entries();
    summary.solverIterationsMean =
        stats.pressureSolves ? double(stats.pressureIterationsTotal) / stats.pressureSolves : 0.0;
    summary.solverIterationsMax = stats.pressureIterationsMax;
    summary.maxPndDeviation = stats.maxPndDeviation;
    summary.correctionsLimited = stats.correctionsLimited;
    summary.explicitViscositySteps = stats.explicitViscositySteps;
    summary.implicitViscositySteps = stats.implicitViscositySteps;
    summary.viscosityIterationsMean =
        stats.implicitViscositySteps ? double(stats.viscosityIterationsTotal) / stats.implicitViscositySteps : 0.0;
    summary.peakMemoryMiB = peakMemoryMiB();
    summary.threads = threadCount();
    summary.wallSeconds =
        wallBefore + std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    if (!writeFileAtomically((dir / "summary.json").string(), summaryToJson(summary)) && code == 0)
      return 1;
    return code;
  };

  const double end = scene.solver.time.end;
  const double every = scene.output.every;
  const double eps = 1e-12 * std::max(1.0, end);
  double time = 0.0;
  long frameIndex = 0;
  double lastFrameTime = -1.0;
  const double checkpointEvery = options.checkpointEvery;
  long checkpointIndex = 0;  // checkpoints due so far, at (k + 1) x checkpointEvery
  summary.checkpointEvery = checkpointEvery;

  std::unique_ptr<FrameWriter> frames;
  std::unique_ptr<FiberFrameWriter> fiberFrames;
  try {
    std::filesystem::create_directories(dir);
    frames = std::make_unique<FrameWriter>(dir.string(), scene.output.fields);
    if (simulation.rigid()) fiberFrames = std::make_unique<FiberFrameWriter>(dir.string());
  } catch (const std::exception& e) {
    return finish("error", e.what(), 1);
  }

  // Everything the loop carries from step to step; a checkpoint holds it (and the scene).
  const auto saveRun = [&](StateWriter& out) {
    out.tag(kCheckpointTag);
    out.putText(scene.resolvedJson);
    out.put(checkpointEvery);
    out.tag("run");
    out.put(time);
    out.put(frameIndex);
    out.put(lastFrameTime);
    out.put(checkpointIndex);
    out.put<std::uint64_t>(nextOrientation);
    out.put(summary.wallSeconds);
    frames->saveState(out);
    if (fiberFrames) fiberFrames->saveState(out);
    saveSamples(out, orientationSamples);
    if (jeffery) jeffery->saveState(out);
    for (const LineProbe& probe : probes) probe.saveState(out);
    if (fill) fill->saveState(out);
    simulation.saveState(out);
    if (flow) flow->saveState(out);
  };
  if (resume) {  // the scene and the checkpoint's schedule were read by resumeRun
    try {
      StateReader& in = *resume;
      in.expectTag("run");
      in.get(time);
      in.get(frameIndex);
      in.get(lastFrameTime);
      in.get(checkpointIndex);
      nextOrientation = in.get<std::uint64_t>();
      in.get(wallBefore);
      frames->loadState(in);
      if (fiberFrames) fiberFrames->loadState(in);
      loadSamples(in, orientationSamples);
      if (jeffery) jeffery->loadState(in);
      for (LineProbe& probe : probes) probe.loadState(in);
      if (fill) fill->loadState(in);
      simulation.loadState(in);
      if (flow) flow->loadState(in);
      if (!in.atEnd()) throw StateError("checkpoint has " + std::to_string(resume->offset()) +
                                        " bytes of state and more after them");
    } catch (const std::exception& e) {
      summary.status = "invalid";
      summary.message = e.what();
      summary.exitCode = 2;
      return 2;  // before anything is written: the run's files stay as they were
    }
    summary.resumedFrom = time;
    summary.simulatedTime = time;
    summary.framesWritten = frames->framesWritten();
    summary.wallSeconds = wallBefore;
  }
  const auto writeCheckpoint = [&]() -> bool {
    ScopedStageTimer t(solver.timers(), "output");
    summary.wallSeconds =
        wallBefore + std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    StateWriter out;
    saveRun(out);
    if (!writeCheckpointFile(checkpointPath(dir.string()), out.bytes())) return false;
    ++summary.checkpointsWritten;
    simulation.checkpointWritten();
    return true;
  };

  try {
    if (!resume) removeStaleFrames(dir);
    const bool writesPnd = std::find(scene.output.fields.begin(), scene.output.fields.end(), "pnd") !=
                           scene.output.fields.end();
    std::vector<double> framePnd;
    const auto writeFrameOf = [&](const ParticleSet& state, const FiberSet& fibers, double time) {
      lastFrameTime = time;
      ScopedStageTimer t(solver.timers(), "output");
      if (writesPnd) solver.numberDensityOf(state, framePnd);
      frames->write(state, time, flow ? flow->frameFields(state, fibers) : std::vector<NamedField>{},
                    writesPnd ? &framePnd : nullptr);
      if (fiberFrames) fiberFrames->write(fibers, time);
      summary.framesWritten = frames->framesWritten();
    };
    const auto writeFrame = [&](double time) { writeFrameOf(particles, simulation.fibers(), time); };
    // The state at the start of the current step: when the step fails it becomes the last
    // frame, so the diagnosis can be read off the particles as they were just before.
    ParticleSet beforeStep;
    FiberSet fibersBeforeStep;
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);

    if (!resume) {
      writeFrame(0.0);
      sampleOrientation(0.0, eps);
    }
    ProgressLine progress(options.quiet, solver.stepCount(), time);
    while (time < end - eps) {
      if (interrupted) {
        progress.finish();
        summary.simulatedTime = time;
        std::string message = "stopped by a signal at t = " + std::to_string(time) + " s";
        if (checkpointEvery > 0) {
          message += writeCheckpoint() ? "; checkpoint written, `fibermps resume " + dir.string() + "` continues"
                                       : "; the checkpoint could not be written";
        }
        return finish("interrupted", message, 1);
      }
      const double nextFrameTime = std::min(end, (frameIndex + 1) * every);
      double nextEvent = nextFrameTime;
      for (double t : eventTimes)
        if (t > time + eps) {
          nextEvent = std::min(nextEvent, t);
          break;
        }
      double dt = chooseTimeStep(particles, kernel, scene.solver).dt;
      // Land exactly on the next event, without a sliver step just before it and without
      // going past the stable dt: when the event is less than 0.1 % further than dt, two
      // half steps reach it (stretching dt to it failed seed 5 of the T-bifurcation
      // ensemble: 0.04 % above the Courant limit, refused by the fluid step).
      if (time + dt >= nextEvent) {
        dt = nextEvent - time;
      } else if (time + dt > nextEvent - 1e-3 * dt) {
        dt = 0.5 * (nextEvent - time);
      }
      if (!(dt >= scene.solver.time.dtMin)) {
        progress.finish();
        summary.simulatedTime = time;
        return finish("unstable", "time step " + std::to_string(dt) + " s fell below " +
                                      std::to_string(scene.solver.time.dtMin) + " s at t = " +
                                      std::to_string(time) + " s", 3);
      }
      beforeStep = particles;
      if (fiberFrames) fibersBeforeStep = simulation.fibers();
      const StepOutcome outcome = simulation.step(dt);
      if (!outcome.ok) {
        progress.finish();
        summary.simulatedTime = time;
        if (lastFrameTime < time) writeFrameOf(beforeStep, fibersBeforeStep, time);
        return finish("unstable", outcome.message + " (t = " + std::to_string(time + dt) +
                                      " s; the last frame, t = " + std::to_string(time) +
                                      " s, is the state before this step)", 3);
      }
      if (flow) flow->afterStep(particles, dt, solver.timers());
      time += dt;
      if (std::abs(time - nextEvent) <= eps) time = nextEvent;
      if (jeffery) jeffery->sample(time, simulation.fibers());
      const bool full = fill && fill->update(particles, time);
      // A run that stops full takes the orientation statistics still due at that moment.
      sampleOrientation(time, full ? end : time + eps);
      if (!probes.empty()) {
        ScopedStageTimer t(solver.timers(), "output");
        for (LineProbe& probe : probes) probe.sample(particles, loaded.geometry.domain, time, dt);
      }
      if (time >= nextFrameTime - eps) {
        time = nextFrameTime;
        ++frameIndex;
        writeFrame(time);
      }
      summary.simulatedTime = time;
      progress.update(solver.stepCount(), time, end, dt, particles.size());
      if (full) {
        if (lastFrameTime < time) writeFrame(time);
        progress.finish();
        return finish("ok", "the cavity is full at t = " + std::to_string(time) + " s", 0);
      }
      if (checkpointEvery > 0 && time < end - eps && time >= (checkpointIndex + 1) * checkpointEvery - eps) {
        while (time >= (checkpointIndex + 1) * checkpointEvery - eps) ++checkpointIndex;
        if (!writeCheckpoint()) {
          progress.finish();
          return finish("error", "cannot write the checkpoint " + checkpointPath(dir.string()), 1);
        }
        if (options.stopAfterCheckpoints > 0 && summary.checkpointsWritten >= options.stopAfterCheckpoints) {
          progress.finish();
          return finish("interrupted", "stopped after checkpoint " + std::to_string(summary.checkpointsWritten) +
                                           " at t = " + std::to_string(time) + " s", 1);
        }
      }
    }
    progress.finish();
    return finish("ok", "reached the end time", 0);
  } catch (const std::exception& e) {
    return finish("error", e.what(), 1);
  }
}

}  // namespace

std::string checkpointPath(const std::string& outputDir) {
  return (std::filesystem::path(outputDir) / "checkpoint.bin").string();
}

int runScene(LoadedScene& loaded, const RunOptions& options, RunSummary& summary) {
  return runFrom(loaded, options, summary, nullptr);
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
  const int code = runFrom(loaded, resumed, summary, &in);
  if (code == 2) summary.message = path + ": " + summary.message;
  return code;
}

}  // namespace fibermps
