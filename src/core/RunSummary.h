#pragma once
// What a run reports at its end (written as summary.json by the scene module).
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "core/ParticleSet.h"

namespace fibermps {

struct RunSummary {
  std::string sceneName;
  unsigned seed = 0;
  std::array<std::size_t, kParticleKindCount> particleCounts{};       // at the start
  std::array<std::size_t, kParticleKindCount> particleCountsAtEnd{};  // when the run stopped
  long steps = 0;
  double simulatedTime = 0.0;
  double endTime = 0.0;
  double wallSeconds = 0.0;
  int threads = 1;  // for the per-particle loops
  bool hugePages = false;  // the heap on transparent huge pages (core/HeapPolicy.h)
  std::vector<std::pair<std::string, double>> stageSeconds;
  std::vector<std::string> stages;  // stages built for this scene, in step order
  std::string viscosityScheme;     // as the scene asked: auto, explicit or implicit
  std::string viscousTerm;         // laplacian or stress (implicit steps)
  long explicitViscositySteps = 0;  // which ran
  long implicitViscositySteps = 0;
  double viscosityIterationsMean = 0.0;  // CG iterations per implicit step (both components)
  std::string pressureSolver;
  // The methods that solved each system in this process, in the order first used (what
  // "auto" picked: cholmod, amg or cg).
  std::vector<std::string> pressureMethods, viscosityMethods;
  double solverIterationsMean = 0.0;
  long solverIterationsMax = 0;
  double maxPndDeviation = 0.0;  // max |n - n0| / n0 over interior movable particles
  long correctionsLimited = 0;   // pressure corrections cut to pressure.max_correction
  long shiftsLimited = 0;        // particle shifts cut to their cap
  long fluidLost = 0;            // resin particles removed when they left the domain
  double peakMemoryMiB = 0.0;
  long framesWritten = 0;
  double checkpointEvery = 0.0;   // simulated seconds between checkpoints, 0: none
  long checkpointsWritten = 0;    // by this process
  double resumedFrom = -1.0;      // the checkpoint's time when resumed, -1: not resumed
  // Fibers (only present when the scene has them).
  std::size_t fibers = 0;
  int maxFiberContacts = 0;        // most touching contact points at one step
  double maxOutOfPlane = 0.0;      // Bullet's largest z drift (should stay 0)
  long fluidMovedOutOfFibers = 0;  // resin particle moves by the fiber clearance, whole run
  std::vector<double> jefferyPeriods;         // per fiber, s (0: not yet half a turn)
  std::vector<double> jefferyAspectRatios;    // r_e from the period
  // Mold filling (only when the scene asks): when the cavity was full, and each fill
  // event's time; -1: not (yet).
  bool fillWatched = false;
  double fullAt = -1.0;
  std::vector<std::pair<std::string, double>> fillEvents;
  std::string status = "ok";     // ok | invalid | unstable | error
  std::string message;
  int exitCode = 0;
};

}  // namespace fibermps
