#pragma once
// The resin just behind a free front, counted: for a channel along +x, the movable
// particles in each row of height l0 whose x lies 1-4 mm behind that row's own front (its
// furthest particle), against a dense lattice's one particle per l0^2. Row by row, so a
// curved (fountain) front is measured behind itself rather than behind its tip.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "app/Simulation.h"
#include "core/ParticleSet.h"
#include "mps/TimeStep.h"
#include "scene/SceneLoader.h"

namespace fibermps::testing {

struct FrontDensity {
  double front = 0.0;  // the furthest row front (m)
  long counted = 0;    // particles in the band
  long dense = 0;      // a dense lattice's count in the same rows
  double ratio() const { return dense > 0 ? double(counted) / double(dense) : 0.0; }
};

// Rows between yLo and yHi (the channel's walls), particles with x < xMax only (the inlet
// before a junction); band [front - far, front - near] in each row.
inline FrontDensity frontDensity(const ParticleSet& p, double l0, double yLo, double yHi, double xMax,
                                 double near = 1e-3, double far = 4e-3) {
  const int rows = static_cast<int>(std::lround((yHi - yLo) / l0));
  std::vector<double> rowFront(rows, -1e300);
  const auto rowOf = [&](const Vec2& x) { return static_cast<int>(std::floor((x.y() - yLo) / l0)); };
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!isMovable(p.kind[i]) || p.position[i].x() >= xMax) continue;
    const int r = rowOf(p.position[i]);
    if (r >= 0 && r < rows) rowFront[r] = std::max(rowFront[r], p.position[i].x());
  }
  FrontDensity out;
  out.front = *std::max_element(rowFront.begin(), rowFront.end());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!isMovable(p.kind[i])) continue;
    const int r = rowOf(p.position[i]);
    if (r < 0 || r >= rows) continue;
    const double behind = rowFront[r] - p.position[i].x();
    if (behind >= near && behind < far) ++out.counted;
  }
  for (double f : rowFront)
    if (f > -1e300) out.dense += std::lround((far - near) / l0);
  return out;
}

// A channel along +x between yLo and yHi, counted up to xMax (see frontDensity).
struct Channel {
  double yLo, yHi, xMax;
};

struct FrontSample {
  double time = 0.0;
  FrontDensity density;
};

// Runs the scene until t = end or its front has crossed every mark, and counts the band
// behind the front at the first step past each mark. problem is empty unless a step failed.
struct FrontRun {
  std::vector<FrontSample> samples;
  std::string problem;
};
inline FrontRun frontDensityAtMarks(LoadedScene& scene, const Channel& channel, const std::vector<double>& marks,
                                    double end) {
  const double l0 = scene.scene.spacing;
  Simulation simulation(scene);
  ParticleSet& p = scene.geometry.particles;
  FrontRun run;
  double time = 0.0;
  while (run.samples.size() < marks.size() && time < end) {
    const double dt = chooseTimeStep(p, simulation.fluid().kernel(), scene.scene.solver).dt;
    const StepOutcome outcome = simulation.step(dt);
    if (!outcome.ok) {
      run.problem = outcome.message;
      break;
    }
    time += dt;
    const FrontDensity d = frontDensity(p, l0, channel.yLo, channel.yHi, channel.xMax);
    if (d.front >= marks[run.samples.size()]) run.samples.push_back({time, d});
  }
  return run;
}

}  // namespace fibermps::testing
