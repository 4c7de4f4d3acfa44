#include "scene/SummaryJson.h"

#include <nlohmann/json.hpp>

namespace fibermps {

std::string summaryToJson(const RunSummary& s) {
  nlohmann::ordered_json j;
  j["scene"] = s.sceneName;
  j["seed"] = s.seed;
  j["status"] = s.status;
  j["message"] = s.message;
  j["exit_code"] = s.exitCode;
  nlohmann::ordered_json counts, countsAtEnd;
  for (int k = 0; k < kParticleKindCount; ++k) {
    counts[kindName(static_cast<ParticleKind>(k))] = s.particleCounts[k];
    countsAtEnd[kindName(static_cast<ParticleKind>(k))] = s.particleCountsAtEnd[k];
  }
  j["particles"] = counts;
  j["particles_at_end"] = countsAtEnd;
  j["particles_lost"] = s.fluidLost;
  j["steps"] = s.steps;
  j["simulated_time"] = s.simulatedTime;
  j["end_time"] = s.endTime;
  j["wall_seconds"] = s.wallSeconds;
  j["threads"] = s.threads;
  j["huge_pages"] = s.hugePages;
  j["steps_per_second"] = s.wallSeconds > 0 ? s.steps / s.wallSeconds : 0.0;
  j["stages"] = s.stages;
  nlohmann::ordered_json stages;
  for (const auto& [name, seconds] : s.stageSeconds) stages[name] = seconds;
  j["stage_seconds"] = stages;
  j["viscosity_scheme"] = s.viscosityScheme;
  j["viscous_term"] = s.viscousTerm;
  j["viscosity_steps"] = {{"explicit", s.explicitViscositySteps}, {"implicit", s.implicitViscositySteps}};
  j["viscosity_iterations_mean"] = s.viscosityIterationsMean;
  j["viscosity_methods"] = s.viscosityMethods;
  j["pressure_solver"] = s.pressureSolver;
  j["pressure_methods"] = s.pressureMethods;
  j["pressure_iterations"] = {{"mean", s.solverIterationsMean}, {"max", s.solverIterationsMax}};
  j["pressure_corrections_limited"] = s.correctionsLimited;
  j["shifts_limited"] = s.shiftsLimited;
  j["max_pnd_deviation"] = s.maxPndDeviation;
  j["frames_written"] = s.framesWritten;
  if (s.checkpointEvery > 0) {
    j["checkpoint_every"] = s.checkpointEvery;
    j["checkpoints_written"] = s.checkpointsWritten;
  }
  if (s.resumedFrom >= 0) j["resumed_from"] = s.resumedFrom;
  if (s.fillWatched) {
    const auto timeOrNull = [](double t) { return t < 0 ? nlohmann::ordered_json() : nlohmann::ordered_json(t); };
    nlohmann::ordered_json fill;
    fill["full_at"] = timeOrNull(s.fullAt);
    nlohmann::ordered_json events = nlohmann::ordered_json::object();
    for (const auto& [name, t] : s.fillEvents) events[name] = timeOrNull(t);
    fill["events"] = events;
    j["fill"] = fill;
  }
  if (s.fibers > 0) {
    nlohmann::ordered_json fibers;
    fibers["count"] = s.fibers;
    fibers["max_contacts"] = s.maxFiberContacts;
    fibers["max_out_of_plane"] = s.maxOutOfPlane;
    fibers["fluid_moved_out"] = s.fluidMovedOutOfFibers;
    if (!s.jefferyPeriods.empty()) {
      fibers["jeffery_period"] = s.jefferyPeriods;
      fibers["jeffery_effective_aspect_ratio"] = s.jefferyAspectRatios;
    }
    j["fibers"] = fibers;
  }
  j["peak_memory_mib"] = s.peakMemoryMiB;
  return j.dump(2) + "\n";
}

}  // namespace fibermps
