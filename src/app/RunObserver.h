#pragma once
// An analysis a run carries beside the solvers (probes, fill monitor, orientation
// statistics, Jeffery tracker, flow fields). The run loop calls every observer at the
// same points, in the order they were registered (app/Observers.cpp), and a checkpoint
// holds their states in that order. A scene pays only for the observers it asks for.
#include <filesystem>
#include <string>
#include <vector>

#include "core/FiberSet.h"
#include "core/NamedField.h"
#include "core/ParticleSet.h"
#include "core/RunSummary.h"
#include "core/StageTimers.h"
#include "core/StateStream.h"

namespace fibermps {

// The run as an observer sees it: the state at `time`, reached by a step of `dt`.
struct RunMoment {
  double time = 0.0;
  double dt = 0.0;
  const ParticleSet& particles;
  const FiberSet& fibers;
  StageTimers& timers;
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;

  // Stage names it adds to the summary's list, in order.
  virtual std::vector<std::string> stages() const { return {}; }
  // Times the steps must land on exactly (sampling times, window ends).
  virtual std::vector<double> eventTimes() const { return {}; }
  // At t = 0 of a run from the start (not of a resumed one), after the first frame.
  virtual void start(const RunMoment&) {}
  // After each step that succeeded. True when the run is complete (the cavity is full).
  virtual bool afterStep(const RunMoment&) { return false; }
  // Point data it adds to a frame of this state.
  virtual void addFrameFields(const ParticleSet&, const FiberSet&, std::vector<NamedField>&) {}
  // After each frame is written: files it keeps current while the run goes on, so that a
  // run killed before its end still leaves them up to its last frame.
  virtual void atFrame(const std::filesystem::path& dir) { (void)dir; }
  // The share of the run done, when it knows better than time / end; -1 otherwise.
  virtual double progress(const ParticleSet&) const { return -1.0; }
  // The run stops at `now`; complete: it reached its end or its stop condition. Writes
  // its files into `dir` and its figures into `summary`; a file it cannot write is named
  // in `failures`.
  virtual void finish(const RunMoment& now, bool complete, const std::filesystem::path& dir,
                      RunSummary& summary, std::vector<std::string>& failures) {
    (void)now, (void)complete, (void)dir, (void)summary, (void)failures;
  }
  virtual void saveState(StateWriter&) const {}
  virtual void loadState(StateReader&) {}
};

}  // namespace fibermps
