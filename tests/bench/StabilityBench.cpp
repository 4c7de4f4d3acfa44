// The largest stable Courant number, by bisection (not a test: prints figures).
// Cases: the dam break (scenes/dam_break.json) to 0.5 s, through the collapse and the run
// up the far wall, and the T-bifurcation's inflow (scenes/t_bifurcation.json) to 0.02 s.
// dt_max is lifted to the end time, so the Courant number (which also scales the gravity
// limit, mps/TimeStep.h) is what sets the step. A run is stable when it reaches its end
// time without the stability checks stopping it (exit 0); max |n - n0| / n0 is printed
// beside it. Bisection between a stable and an unstable Courant number down to 0.01; the
// scenes' allowed range is (0, 1].
// Usage: bench_stability [dam_break|t_bifurcation ...]   (default both)
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/HeapPolicy.h"
#include "support/RunScene.h"

namespace {

using namespace fibermps;

struct Case {
  std::string name, scene, end;
};

bool stableAt(const Case& c, double courant, RunSummary& summary) {
  std::filesystem::path dir;
  summary = testing::runSceneFile(testing::sceneFile(c.scene),
                                  {"time.end=" + c.end, "time.dt_max=" + c.end, "time.courant=" + std::to_string(courant),
                                   "output.every=" + c.end},
                                  dir);
  std::filesystem::remove_all(dir);
  return summary.status == "ok";
}

void report(double courant, bool ok, const RunSummary& s) {
  std::printf("  courant %.3f: %-8s %6ld steps %7.1f s  max |n - n0|/n0 %.3f  %s\n", courant, s.status.c_str(), s.steps,
              s.wallSeconds, s.maxPndDeviation, ok ? "" : s.message.c_str());
  std::fflush(stdout);
}

void bisect(const Case& c) {
  double stable = 0.0, unstable = 0.0;
  RunSummary s;
  std::printf("%s to %s s:\n", c.name.c_str(), c.end.c_str());
  for (double courant = 0.2; courant <= 1.0 + 1e-9; courant *= 2.0) {  // bracket it
    const bool ok = stableAt(c, courant, s);
    report(courant, ok, s);
    if (!ok) {
      unstable = courant;
      break;
    }
    stable = courant;
  }
  if (unstable == 0.0) {
    const bool ok = stableAt(c, 1.0, s);
    report(1.0, ok, s);
    if (ok) {
      std::printf("  stable over the whole allowed range (0, 1]\n");
      return;
    }
    unstable = 1.0;
  }
  if (stable == 0.0) {
    std::printf("  unstable already at 0.2\n");
    return;
  }
  while (unstable - stable > 0.01) {
    const double courant = 0.5 * (stable + unstable);
    const bool ok = stableAt(c, courant, s);
    report(courant, ok, s);
    (ok ? stable : unstable) = courant;
  }
  std::printf("  largest stable Courant number: %.3f (unstable at %.3f)\n", stable, unstable);
}

}  // namespace

int main(int argc, char** argv) {
  fibermps::keepLargeBuffersInHeap();
  const std::vector<Case> cases = {{"dam_break", "dam_break.json", "0.5"},
                                   {"t_bifurcation", "t_bifurcation.json", "0.02"}};
  std::vector<std::string> wanted(argv + 1, argv + argc);
  for (const Case& c : cases) {
    bool run = wanted.empty();
    for (const std::string& w : wanted) run = run || w == c.name;
    if (run) bisect(c);
  }
  return 0;
}
