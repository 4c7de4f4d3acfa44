#include "app/Observers.h"

#include <algorithm>

#include "core/StageNames.h"
#include "analysis/FillMonitor.h"
#include "analysis/FlowAnalysis.h"
#include "analysis/JefferyOrbit.h"
#include "analysis/LineProbe.h"
#include "analysis/OrientationPlot.h"
#include "analysis/RegionOrientation.h"
#include "io/AtomicFile.h"

namespace fibermps {
namespace {

bool writeAll(const std::filesystem::path& dir, const std::vector<std::pair<std::string, std::string>>& files,
              std::vector<std::string>& failures) {
  bool ok = true;
  for (const auto& [name, text] : files) {
    const std::string path = (dir / name).string();
    if (!writeFileAtomically(path, text)) {
      failures.push_back(path);
      ok = false;
    }
  }
  return ok;
}

// Velocity gradient fields and the orientation model on the fluid particles.
class FlowObserver : public RunObserver {
 public:
  FlowObserver(const FlowAnalysisSpec& spec, const Kernel& kernel, const Domain& domain)
      : flow_(spec, kernel, domain) {}
  const FlowAnalysis& flow() const { return flow_; }

  std::vector<std::string> stages() const override { return flow_.stages(); }
  bool afterStep(const RunMoment& now) override {
    flow_.afterStep(now.particles, now.dt, now.timers);
    return false;
  }
  void addFrameFields(const ParticleSet& particles, const FiberSet& fibers, std::vector<NamedField>& fields) override {
    for (NamedField& f : flow_.frameFields(particles, fibers)) fields.push_back(std::move(f));
  }
  void saveState(StateWriter& out) const override { flow_.saveState(out); }
  void loadState(StateReader& in) override { flow_.loadState(in); }

 private:
  FlowAnalysis flow_;
};

// Every fiber's angle each step, beside Eq. 16 (jeffery.csv, jeffery.svg).
class JefferyObserver : public RunObserver {
 public:
  JefferyObserver(double shearRate, const FiberSet& fibers) : shearRate_(shearRate), tracker_(shearRate, fibers) {}

  bool afterStep(const RunMoment& now) override {
    tracker_.sample(now.time, now.fibers);
    return false;
  }
  // A file it cannot write now is tried again, and named, when the run ends.
  void atFrame(const std::filesystem::path& dir) override {
    std::vector<std::string> failures;
    writeFiles(dir, failures);
  }
  void finish(const RunMoment& now, bool, const std::filesystem::path& dir, RunSummary& summary,
              std::vector<std::string>& failures) override {
    writeFiles(dir, failures);
    summary.jefferyPeriods.clear();
    summary.jefferyAspectRatios.clear();
    for (std::size_t f = 0; f < now.fibers.size(); ++f) {
      summary.jefferyPeriods.push_back(tracker_.period(f));
      summary.jefferyAspectRatios.push_back(effectiveAspectRatio(shearRate_, tracker_.period(f)));
    }
  }
  void saveState(StateWriter& out) const override { tracker_.saveState(out); }
  void loadState(StateReader& in) override { tracker_.loadState(in); }

 private:
  void writeFiles(const std::filesystem::path& dir, std::vector<std::string>& failures) const {
    writeAll(dir, {{"jeffery.csv", tracker_.csv()}, {"jeffery.svg", tracker_.svg()}}, failures);
  }

  double shearRate_;
  JefferyTracker tracker_;
};

// Fill events and, with time.stop_when_full, the end of the run when the cavity is full.
class FillObserver : public RunObserver {
 public:
  FillObserver(const FillSpec& spec, const Domain& domain, double l0) : monitor_(spec, domain, l0) {}

  bool afterStep(const RunMoment& now) override { return monitor_.update(now.particles, now.time); }
  double progress(const ParticleSet& particles) const override { return monitor_.filledShare(particles); }
  void finish(const RunMoment&, bool, const std::filesystem::path&, RunSummary& summary,
              std::vector<std::string>&) override {
    summary.fillWatched = true;
    summary.fullAt = monitor_.fullAt();
    summary.fillEvents = monitor_.eventTimes();
  }
  void saveState(StateWriter& out) const override { monitor_.saveState(out); }
  void loadState(StateReader& in) override { monitor_.loadState(in); }

 private:
  FillMonitor monitor_;
};

// Orientation statistics of the fibers (and the model) in named regions at given times
// (orientation.csv, orientation.svg).
class OrientationObserver : public RunObserver {
 public:
  // eps: how far past a step's end a sampling time may lie and still be taken there.
  OrientationObserver(std::vector<OrientationRegion> regions, std::vector<double> times, double eps,
                      const FlowAnalysis* flow, std::string title)
      : regions_(std::move(regions)), times_(std::move(times)), eps_(eps), flow_(flow), title_(std::move(title)) {
    std::sort(times_.begin(), times_.end());
  }

  std::vector<double> eventTimes() const override { return times_; }
  void start(const RunMoment& now) override { sampleUpTo(now, eps_); }
  bool afterStep(const RunMoment& now) override {
    sampleUpTo(now, now.time + eps_);
    return false;
  }
  void finish(const RunMoment& now, bool complete, const std::filesystem::path& dir, RunSummary&,
              std::vector<std::string>& failures) override {
    // A run that stops at its stop condition takes the samples still due at that moment.
    if (complete) sampleUpTo(now, times_.empty() ? 0.0 : times_.back());
    writeAll(dir, {{"orientation.csv", regionSamplesCsv(samples_)},
                   {"orientation.svg", orientationHistogramsSvg(samples_, title_)}},
             failures);
  }
  void saveState(StateWriter& out) const override {
    out.put<std::uint64_t>(next_);
    saveSamples(out, samples_);
  }
  void loadState(StateReader& in) override {
    next_ = in.get<std::uint64_t>();
    loadSamples(in, samples_);
  }

 private:
  void sampleUpTo(const RunMoment& now, double upTo) {
    for (; next_ < times_.size() && times_[next_] <= upTo; ++next_) {
      std::vector<RegionSample> taken = sampleRegions(now.fibers, regions_, now.time);
      if (flow_ && flow_->model()) addModelTensors(*flow_->model(), now.particles, regions_, taken);
      samples_.insert(samples_.end(), taken.begin(), taken.end());
    }
  }

  std::vector<OrientationRegion> regions_;
  std::vector<double> times_;
  double eps_;
  const FlowAnalysis* flow_;
  std::string title_;
  std::size_t next_ = 0;
  std::vector<RegionSample> samples_;
};

// Time-averaged velocity or pressure along a line over a window (probe_<name>.csv).
class ProbeObserver : public RunObserver {
 public:
  ProbeObserver(const LineProbeSpec& spec, const Domain& domain) : probe_(spec), domain_(domain) {}

  std::vector<double> eventTimes() const override { return {probe_.spec().start, probe_.spec().end}; }
  bool afterStep(const RunMoment& now) override {
    ScopedStageTimer t(now.timers, stage::kOutput);
    probe_.sample(now.particles, domain_, now.time, now.dt);
    return false;
  }
  void finish(const RunMoment&, bool, const std::filesystem::path& dir, RunSummary&,
              std::vector<std::string>& failures) override {
    if (probe_.hasSamples()) writeAll(dir, {{"probe_" + probe_.spec().name + ".csv", probe_.csv()}}, failures);
  }
  void saveState(StateWriter& out) const override { probe_.saveState(out); }
  void loadState(StateReader& in) override { probe_.loadState(in); }

 private:
  LineProbe probe_;
  Domain domain_;
};

}  // namespace

std::vector<std::unique_ptr<RunObserver>> makeObservers(const LoadedScene& loaded, const Simulation& simulation) {
  const Scene& scene = loaded.scene;
  const Domain& domain = loaded.geometry.domain;
  std::vector<std::unique_ptr<RunObserver>> observers;
  const FlowAnalysis* flow = nullptr;
  FlowAnalysisSpec flowSpec;
  flowSpec.fields = flowFields(scene.output.fields);
  flowSpec.model = scene.orientationModel;
  flowSpec.injectionSpeed = scene.solver.inflow.speed;
  if (flowSpec.needed()) {
    auto observer = std::make_unique<FlowObserver>(flowSpec, simulation.fluid().kernel(), domain);
    flow = &observer->flow();
    observers.push_back(std::move(observer));
  }
  if (scene.jeffery.enabled)
    observers.push_back(std::make_unique<JefferyObserver>(scene.jeffery.shearRate, simulation.fibers()));
  if (scene.fill.any()) observers.push_back(std::make_unique<FillObserver>(scene.fill, domain, scene.spacing));
  if (!scene.orientation.regions.empty())
    observers.push_back(std::make_unique<OrientationObserver>(
        scene.orientation.regions, scene.orientation.times, 1e-12 * std::max(1.0, scene.solver.time.end), flow,
        scene.name + ", seed " + std::to_string(scene.seed)));
  for (const LineProbeSpec& spec : scene.probes) observers.push_back(std::make_unique<ProbeObserver>(spec, domain));
  return observers;
}

}  // namespace fibermps
