// Straight path (paper 4.1) with implicit and with explicit viscosity: steps, wall time
// and the Poiseuille figures at x = 20 mm over 0.06-0.08 s (centre velocity against
// 1.5 x mean, profile L2, dP/dx against 12 mu U / W^2). Explicit viscosity needs
// dt ~ 6e-8 s (1.4 million steps to 0.08 s): it is run for a short time and its step count
// and wall time are extrapolated. With --convergence the implicit run is repeated at
// l0 = 0.5 and 0.125 mm (the fine one takes about 35 minutes on one core).
// Not a test: prints figures. Usage: bench_straight_path [--convergence] [scenes dir]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "core/HeapPolicy.h"
#include "support/ChannelMetrics.h"
#include "support/RunScene.h"

namespace {

using namespace fibermps;

void printImplicit(const std::string& label, const RunSummary& run, const std::filesystem::path& dir) {
  const testing::ChannelFigures f =
      testing::channelFigures(dir, "probe_profile_x20.csv", "probe_pressure_centre.csv", 0.5, 5e-3, 200.0);
  std::printf("%-18s %10ld %10.1f %10.4f %+11.2f%% %9.2f%% %+9.2f%%  %s %s\n", label.c_str(), run.steps,
              run.wallSeconds, run.simulatedTime, 100 * f.centreError, 100 * f.profileL2, 100 * f.gradientError,
              run.status.c_str(), run.message.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  fibermps::keepLargeBuffersInHeap();
  bool convergence = false;
  std::string scenes = FIBERMPS_SCENES_DIR;
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--convergence") == 0) convergence = true;
    else scenes = argv[k];
  }
  const std::string scene = scenes + "/straight_path.json";
  std::printf("%-18s %10s %10s %10s %12s %10s %10s  %s\n", "run", "steps", "wall s", "sim s", "centre", "L2",
              "dP/dx", "status");

  std::filesystem::path implicitDir, explicitDir;
  const RunSummary implicitRun = testing::runSceneFile(scene, {"fluid.viscosity_scheme=implicit"}, implicitDir);
  printImplicit("implicit 0.25 mm", implicitRun, implicitDir);
  std::filesystem::remove_all(implicitDir);

  const double shortEnd = 2e-4;
  const RunSummary explicitRun = testing::runSceneFile(
      scene, {"fluid.viscosity_scheme=explicit", "time.end=" + std::to_string(shortEnd),
              "output.every=" + std::to_string(shortEnd), "analysis.probes=[]"},
      explicitDir);
  const double scale = 0.08 / std::max(explicitRun.simulatedTime, 1e-12);
  std::printf("%-18s %10.0f %10.1f %10.4f %12s %10s %10s  %s (extrapolated x%.0f from %ld steps to %.1e s)\n",
              "explicit 0.25 mm", explicitRun.steps * scale, explicitRun.wallSeconds * scale, 0.08, "n/a", "n/a",
              "n/a", explicitRun.status.c_str(), scale, explicitRun.steps, explicitRun.simulatedTime);
  if (implicitRun.steps > 0)
    std::printf("step ratio explicit / implicit: %.0f\n", explicitRun.steps * scale / implicitRun.steps);
  std::filesystem::remove_all(explicitDir);

  if (convergence)
    for (double l0 : {0.5e-3, 0.125e-3}) {
      std::vector<std::string> overrides = testing::straightPathAtSpacing(l0);
      overrides.push_back("fluid.viscosity_scheme=implicit");
      // At 0.125 mm the scene's Uzawa relaxation 0.8 diverges in the second step.
      if (l0 < 0.2e-3) overrides.push_back("fluid.stokes_relaxation=0.5");
      std::filesystem::path dir;
      const RunSummary run = testing::runSceneFile(scene, overrides, dir);
      printImplicit("implicit " + std::to_string(l0 * 1e3).substr(0, 5) + " mm", run, dir);
      std::filesystem::remove_all(dir);
    }
  return 0;
}
