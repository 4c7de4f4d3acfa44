// The paper's Fig. 11 on this code (issue 7): the straight-path ensembles of Table 1 at
// Vf 10 % and 40 % with the orientation model riding on the flow, and the C_I at which the
// model's a11 meets the explicit fibers' in skin and core (the paper: C_I < 0.002 at 10 %,
// about 0.01 at 40 %). Each ensemble runs `fibermps ensemble` (2 jobs of 1 thread on 2
// cores, about 12 min for 10 runs at 10 %) into OUT/vf10 and OUT/vf40; the charts are
// OUT/vf*/fit_ci.svg. Not a test: prints figures.
// Usage: bench_fit_ci [--runs N] [--aspect R] [--out DIR]
//   --aspect: r_e of the model, a number or infinite (default: the fibers' own r_e, which
//   the paper's scenes set to infinite)
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "analysis/InteractionFit.h"
#include "support/Cli.h"

int main(int argc, char** argv) {
  using namespace fibermps;
  int runs = 10;
  std::string aspect = "the fibers'", out = "bench_fit_ci";
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--runs") == 0 && k + 1 < argc) runs = std::atoi(argv[++k]);
    else if (std::strcmp(argv[k], "--aspect") == 0 && k + 1 < argc) aspect = argv[++k];
    else if (std::strcmp(argv[k], "--out") == 0 && k + 1 < argc) out = argv[++k];
    else {
      std::fprintf(stderr, "usage: bench_fit_ci [--runs N] [--aspect R] [--out DIR]\n");
      return 2;
    }
  }
  const std::string ratio = aspect == "the fibers'" ? ""
                            : aspect == "infinite" ? "\"aspect_ratio\":\"infinite\","
                                                   : "\"aspect_ratio\":" + aspect + ",";
  const std::string model =
      "analysis.orientation_model={" + ratio + "\"interaction\":[0,0.001,0.002,0.005,0.01,0.02,0.05]}";
  for (const char* fraction : {"10", "40"}) {
    const std::filesystem::path dir = std::filesystem::path(out) / (std::string("vf") + fraction);
    const auto start = std::chrono::steady_clock::now();
    const std::string args = "ensemble " + std::string(FIBERMPS_SCENES_DIR) + "/straight_path_vf" + fraction +
                             ".json --runs " + std::to_string(runs) + " --out " + dir.string() + " --set '" + model + "'";
    std::filesystem::create_directories(dir);
    const int code = testing::runCli(args, dir / "ensemble.log");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("Vf %s %%: %d runs with the model (r = %s), exit %d, %.0f s\n", fraction, runs, aspect.c_str(), code,
                seconds);
    const int fit = testing::runCli("fit-ci " + dir.string(), dir / "fit_ci.txt");
    std::fputs(testing::readFile(dir / "fit_ci.txt").c_str(), stdout);
    if (fit != 0) return 1;
  }
  std::printf("paper (Fig. 11): C_I < 0.002 at Vf 10 %%, about 0.01 at Vf 40 %%; Table 1 a11 skin/core "
              "0.981/0.832 (10 %%), 0.957/0.791 (40 %%)\n");
  return 0;
}
