#include "app/FitCommand.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/InteractionFit.h"
#include "io/AtomicFile.h"

namespace fibermps {

int fitInteractionCommand(const std::string& resultDir, std::string svgPath) {
  const std::filesystem::path csv = std::filesystem::path(resultDir) / "orientation.csv";
  std::ifstream in(csv);
  if (!in) {
    std::fprintf(stderr, "fibermps: %s: cannot read (is %s a run or ensemble folder?)\n", csv.c_str(),
                 resultDir.c_str());
    return 1;
  }
  std::stringstream text;
  text << in.rdbuf();
  std::vector<RegionSample> samples;
  std::string problem;
  if (!parseRegionSamplesCsv(text.str(), samples, problem)) {
    std::fprintf(stderr, "fibermps: %s: %s\n", csv.c_str(), problem.c_str());
    return 1;
  }
  const std::vector<InteractionFit> fits = fitInteraction(samples);
  if (fits.empty()) {
    std::fprintf(stderr,
                 "fibermps: %s has no model columns: run the scene with analysis.orientation_model and several "
                 "\"interaction\" values\n",
                 csv.c_str());
    return 1;
  }
  std::printf("%-10s %7s %10s  %-16s model a11 at C_I =", "region", "fibers", "fiber a11", "fit");
  for (double c : fits.front().interaction) std::printf(" %g", c);
  std::printf("\n");
  for (const InteractionFit& f : fits) {
    std::printf("%-10s %7ld %10.4f  %-16s", f.region.c_str(), f.fibers, f.fiberA11, f.describe().c_str());
    for (double a : f.modelA11) std::printf(" %.4f", a);
    std::printf("\n");
  }
  if (svgPath.empty()) svgPath = (std::filesystem::path(resultDir) / "fit_ci.svg").string();
  if (!writeFileAtomically(svgPath, interactionFitSvg(fits, "a11 against C_I: " + resultDir))) {
    std::fprintf(stderr, "fibermps: cannot write %s\n", svgPath.c_str());
    return 1;
  }
  std::printf("chart: %s\n", svgPath.c_str());
  return 0;
}

}  // namespace fibermps
