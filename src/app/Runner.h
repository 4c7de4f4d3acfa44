#pragma once
// Runs a validated scene to its end time: the time loop, the output schedule, the
// summary. Returns the process exit code (0 ok, 3 unstable, 1 other failure).
#include <functional>
#include <string>

#include "core/RunSummary.h"
#include "scene/SceneLoader.h"

namespace fibermps {

struct RunOptions {
  std::string outputDir;
  bool quiet = false;
  // Simulated seconds between checkpoints (DIR/checkpoint.bin), 0: none. A run resumed
  // from a checkpoint keeps the schedule it was written with.
  double checkpointEvery = 0.0;
  // Stop (status "interrupted", exit 1) once this many checkpoints are written, 0: never;
  // for tests and drivers that split a run into pieces.
  int stopAfterCheckpoints = 0;
  // resume: a new time.end for the resumed run (0: the checkpoint's scene's).
  double endTime = 0.0;
  // resume: called with the particles of the checkpoint's scene at its start once that
  // scene is read, before anything is written (main restarts a large run on huge pages).
  std::function<void(long particles)> sceneRead;
};

// The checkpoint a run in DIR writes.
std::string checkpointPath(const std::string& outputDir);

int runScene(LoadedScene& loaded, const RunOptions& options, RunSummary& summary);

// Continues the run whose checkpoint is in options.outputDir, into the same folder. A
// checkpoint that is missing, corrupt or not of this build is refused (exit 2) with a
// one-line reason in summary.message before anything is written.
int resumeRun(const RunOptions& options, RunSummary& summary);

// The one-paragraph description `fibermps check` prints.
std::string describeScene(const LoadedScene& loaded);

}  // namespace fibermps
