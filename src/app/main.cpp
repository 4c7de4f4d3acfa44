// fibermps: the command line. Parses arguments, validates the scene completely before
// anything is written, then runs it. Exit codes: 0 ok, 1 failure, 2 invalid scene or
// arguments, 3 the simulation became unstable.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "app/Ensemble.h"
#include "app/FitCommand.h"
#include "app/Runner.h"
#include "core/HeapPolicy.h"
#include "core/Parallel.h"
#include "scene/SceneLoader.h"

namespace {

constexpr int kExitInvalid = 2;

const char* kUsage =
    "usage: fibermps run SCENE.json [--out DIR] [--set path=value ...] [--threads T] [--quiet]\n"
    "                [--checkpoint-every T]\n"
    "       fibermps resume DIR [--end T] [--threads T] [--quiet]\n"
    "       fibermps check SCENE.json [--set path=value ...] [--print-scene] [--print-keys]\n"
    "       fibermps ensemble SCENE.json --runs N [--jobs J] [--threads T] [--seed0 S] [--out DIR]\n"
    "                [--set ...] [--checkpoint-every T]\n"
    "       fibermps merge RUN_DIR... [--out FILE]\n"
    "       fibermps fit-ci RESULT_DIR [--out FILE.svg]\n"
    "       fibermps --help | --version\n"
    "\n"
    "  run     validate the scene, run it, write frames (DIR/frames.pvd), summary.json\n"
    "          and the scene with every default (DIR/scene.json); DIR defaults to\n"
    "          out/<scene name>\n"
    "  --checkpoint-every  write DIR/checkpoint.bin every T simulated seconds (and when\n"
    "          stopped by SIGINT or SIGTERM)\n"
    "  resume  continue the run in DIR from DIR/checkpoint.bin, with its scene and\n"
    "          schedule, into the same folder; --end T runs it on to time T instead\n"
    "  check   validate the scene and describe what would run; --print-scene prints the\n"
    "          scene with every default filled in, --print-keys the table of the keys it\n"
    "          read (default and allowed values; scenes/README.md has their meaning)\n"
    "  ensemble  run seeds S, S+1, ... (S: the scene's seed) J at a time (default: the\n"
    "          cores) into DIR/seed_<S> (DIR defaults to out/<scene name>_ensemble), then\n"
    "          merge their orientation statistics into DIR/orientation.csv\n"
    "  merge   merge RUN_DIR/orientation.csv of runs made elsewhere into FILE\n"
    "          (default orientation_merged.csv) and print the table\n"
    "  fit-ci  the interaction coefficient C_I of each region of a run or ensemble whose\n"
    "          scene has analysis.orientation_model: where the model's a11 meets the\n"
    "          fibers' (table, and the chart RESULT_DIR/fit_ci.svg)\n"
    "  --threads  threads for the per-particle loops of a run (default: OMP_NUM_THREADS\n"
    "          when set, else every core; ensemble: the cores shared between the jobs);\n"
    "          results do not depend on it\n"
    "  --set   override one scene value before validation, e.g. --set time.end=0.5\n"
    "          or --set geometry.fluid_blocks.0.velocity=[1,0]\n"
    "\n"
    "exit codes: 0 ok, 1 failure, 2 invalid scene or arguments, 3 simulation unstable\n"
    "scene format: scenes/README.md\n";

int usageError(const std::string& message) {
  std::fprintf(stderr, "fibermps: %s\n%s", message.c_str(), kUsage);
  return kExitInvalid;
}

struct Arguments {
  std::string command, scenePath, outputDir;
  std::vector<std::string> overrides;
  bool quiet = false, printScene = false, printKeys = false;
  int threads = 0;  // 0: OMP_NUM_THREADS, else every core
  double checkpointEvery = 0.0;
};

// The line every run and resume prints at its end.
void printOutcome(const fibermps::RunSummary& summary, const std::string& outputDir, bool quiet, int code) {
  if (code == 2) {
    std::fprintf(stderr, "fibermps: %s; nothing was run or written\n", summary.message.c_str());
    return;
  }
  if (quiet && code == 0) return;
  std::fprintf(code == 0 ? stdout : stderr,
               "fibermps: %s: %s after %ld steps, t = %.6g s, %.2f s wall (%.0f steps/s); "
               "results in %s\n",
               summary.status.c_str(), summary.message.c_str(), summary.steps, summary.simulatedTime,
               summary.wallSeconds, summary.wallSeconds > 0 ? summary.steps / summary.wallSeconds : 0.0,
               outputDir.c_str());
}

// A time in simulated seconds > 0 (--checkpoint-every, resume --end).
bool parsePositiveTime(const std::string* value, double& time) {
  char* end = nullptr;
  const double t = value ? std::strtod(value->c_str(), &end) : 0.0;
  if (!value || value->empty() || *end != '\0' || !(t > 0.0) || !std::isfinite(t)) return false;
  time = t;
  return true;
}

// Whole number >= 1 for --threads; false when it is not one.
bool parseThreads(const std::string* value, int& threads) {
  char* end = nullptr;
  const long n = value ? std::strtol(value->c_str(), &end, 10) : 0;
  if (!value || value->empty() || *end != '\0' || n < 1) return false;
  threads = static_cast<int>(n);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fibermps;
  keepLargeBuffersInHeap();
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return usageError("missing command");
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  // Any command's --help: its usage line, then the whole usage.
  for (std::size_t k = 1; k < args.size(); ++k)
    if (args[k] == "--help" || args[k] == "-h") {
      const std::string usage = kUsage, key = "fibermps " + args[0] + " ";
      const std::size_t at = usage.find(key);
      if (at == std::string::npos) return usageError("unknown command \"" + args[0] + "\"");
      const std::size_t end = usage.find("\n       fibermps ", at);
      std::printf("usage: %s\n\n", usage.substr(at, end == std::string::npos ? std::string::npos : end - at).c_str());
      std::fputs(kUsage, stdout);
      return 0;
    }
  if (args[0] == "--version") {
    std::printf("fibermps %s\n", FIBERMPS_VERSION);
    return 0;
  }
  if (args[0] == "merge") {
    std::vector<std::string> dirs;
    std::string out = "orientation_merged.csv";
    for (std::size_t k = 1; k < args.size(); ++k) {
      if (args[k] == "--out") {
        if (k + 1 >= args.size()) return usageError("--out needs a file");
        out = args[++k];
      } else if (!args[k].empty() && args[k][0] == '-') {
        return usageError("unknown option \"" + args[k] + "\" for merge");
      } else {
        dirs.push_back(args[k]);
      }
    }
    if (dirs.empty()) return usageError("merge needs at least one RUN_DIR");
    return mergeRunDirectories(dirs, out);
  }
  if (args[0] == "fit-ci") {
    std::string dir, svg;
    for (std::size_t k = 1; k < args.size(); ++k) {
      if (args[k] == "--out") {
        if (k + 1 >= args.size()) return usageError("--out needs a file");
        svg = args[++k];
      } else if (!args[k].empty() && args[k][0] == '-') {
        return usageError("unknown option \"" + args[k] + "\" for fit-ci");
      } else if (dir.empty()) {
        dir = args[k];
      } else {
        return usageError("more than one RESULT_DIR given (\"" + dir + "\", \"" + args[k] + "\")");
      }
    }
    if (dir.empty()) return usageError("fit-ci needs the RESULT_DIR of a run or an ensemble");
    return fitInteractionCommand(dir, svg);
  }
  if (args[0] == "ensemble") {
    EnsembleOptions e;
    const auto count = [&](std::size_t& k, const char* option, long lo, long& out) -> bool {
      if (k + 1 >= args.size()) return false;
      const std::string& v = args[++k];
      char* end = nullptr;
      out = std::strtol(v.c_str(), &end, 10);
      (void)option;
      return !v.empty() && *end == '\0' && out >= lo;
    };
    for (std::size_t k = 1; k < args.size(); ++k) {
      const std::string& arg = args[k];
      long v = 0;
      if (arg == "--runs") {
        if (!count(k, "--runs", 1, v)) return usageError("--runs needs a whole number >= 1");
        e.runs = static_cast<int>(v);
      } else if (arg == "--jobs") {
        if (!count(k, "--jobs", 1, v)) return usageError("--jobs needs a whole number >= 1");
        e.jobs = static_cast<int>(v);
      } else if (arg == "--threads") {
        if (!count(k, "--threads", 1, v)) return usageError("--threads needs a whole number >= 1");
        e.threads = static_cast<int>(v);
      } else if (arg == "--seed0") {
        if (!count(k, "--seed0", 0, v)) return usageError("--seed0 needs a whole number >= 0");
        e.seed0 = v;
      } else if (arg == "--out") {
        if (k + 1 >= args.size()) return usageError("--out needs a directory");
        e.outputDir = args[++k];
      } else if (arg == "--checkpoint-every") {
        if (!parsePositiveTime(k + 1 < args.size() ? &args[++k] : nullptr, e.checkpointEvery))
          return usageError("--checkpoint-every needs a time in simulated seconds > 0, e.g. 0.01");
      } else if (arg == "--set") {
        if (k + 1 >= args.size()) return usageError("--set needs path=value");
        e.overrides.push_back(args[++k]);
      } else if (!arg.empty() && arg[0] == '-') {
        return usageError("unknown option \"" + arg + "\" for ensemble");
      } else if (e.scenePath.empty()) {
        e.scenePath = arg;
      } else {
        return usageError("more than one scene given (\"" + e.scenePath + "\", \"" + arg + "\")");
      }
    }
    if (e.scenePath.empty()) return usageError("missing SCENE.json");
    return runEnsemble(e);
  }
  if (args[0] == "resume") {
    std::string dir;
    int threads = 0;
    bool quiet = false;
    double end = 0.0;
    for (std::size_t k = 1; k < args.size(); ++k) {
      if (args[k] == "--threads") {
        if (!parseThreads(k + 1 < args.size() ? &args[++k] : nullptr, threads))
          return usageError("--threads needs a whole number >= 1");
      } else if (args[k] == "--end") {
        if (!parsePositiveTime(k + 1 < args.size() ? &args[++k] : nullptr, end))
          return usageError("--end needs a simulated time in seconds > 0, e.g. 0.3");
      } else if (args[k] == "--quiet") {
        quiet = true;
      } else if (!args[k].empty() && args[k][0] == '-') {
        return usageError("unknown option \"" + args[k] + "\" for resume");
      } else if (dir.empty()) {
        dir = args[k];
      } else {
        return usageError("more than one DIR given (\"" + dir + "\", \"" + args[k] + "\")");
      }
    }
    if (dir.empty()) return usageError("resume needs the DIR of a run with a checkpoint");
    setThreadCount(threads);
    RunOptions options;
    options.outputDir = dir;
    options.quiet = quiet;
    options.endTime = end;
    options.sceneRead = [argv](long particles) { restartOnHugePagesIfLarge(particles, argv); };
    RunSummary summary;
    const int code = resumeRun(options, summary);
    printOutcome(summary, dir, quiet, code);
    return code;
  }
  Arguments a;
  a.command = args[0];
  if (a.command != "run" && a.command != "check") return usageError("unknown command \"" + a.command + "\"");
  for (std::size_t k = 1; k < args.size(); ++k) {
    const std::string& arg = args[k];
    const auto value = [&](const char* option) -> const std::string* {
      if (k + 1 >= args.size()) return nullptr;
      (void)option;
      return &args[++k];
    };
    if (arg == "--out" && a.command == "run") {
      const std::string* v = value("--out");
      if (!v) return usageError("--out needs a directory");
      a.outputDir = *v;
    } else if (arg == "--set") {
      const std::string* v = value("--set");
      if (!v) return usageError("--set needs path=value");
      a.overrides.push_back(*v);
    } else if (arg == "--threads" && a.command == "run") {
      if (!parseThreads(value("--threads"), a.threads)) return usageError("--threads needs a whole number >= 1");
    } else if (arg == "--checkpoint-every" && a.command == "run") {
      if (!parsePositiveTime(value("--checkpoint-every"), a.checkpointEvery))
        return usageError("--checkpoint-every needs a time in simulated seconds > 0, e.g. 0.01");
    } else if (arg == "--quiet" && a.command == "run") {
      a.quiet = true;
    } else if (arg == "--print-scene" && a.command == "check") {
      a.printScene = true;
    } else if (arg == "--print-keys" && a.command == "check") {
      a.printKeys = true;
    } else if (!arg.empty() && arg[0] == '-') {
      return usageError("unknown option \"" + arg + "\" for " + a.command);
    } else if (a.scenePath.empty()) {
      a.scenePath = arg;
    } else {
      return usageError("more than one scene given (\"" + a.scenePath + "\", \"" + arg + "\")");
    }
  }
  if (a.scenePath.empty()) return usageError("missing SCENE.json");

  std::vector<SceneKey> keys;
  LoadedScene loaded = loadSceneFile(a.scenePath, a.overrides, &keys);
  if (!loaded.ok()) {
    for (const SceneError& e : loaded.errors)
      std::fprintf(stderr, "%s: %s\n", a.scenePath.c_str(), e.line().c_str());
    std::fprintf(stderr, "fibermps: %zu problem%s in the scene; nothing was run or written\n",
                 loaded.errors.size(), loaded.errors.size() == 1 ? "" : "s");
    return kExitInvalid;
  }
  if (a.command == "check") {
    std::printf("%s\n", describeScene(loaded).c_str());
    if (a.printScene) std::printf("%s\n", loaded.scene.resolvedJson.c_str());
    if (a.printKeys) {
      std::printf("| key | default | allowed |\n|---|---|---|\n");
      for (const SceneKey& k : keys) std::printf("| `%s` | %s | %s |\n", k.path.c_str(), k.fallback.c_str(), k.allowed.c_str());
    }
    return 0;
  }

  restartOnHugePagesIfLarge(static_cast<long>(loaded.geometry.particles.size()), argv);
  setThreadCount(a.threads);
  RunOptions options;
  options.outputDir = a.outputDir.empty() ? (std::filesystem::path("out") / loaded.scene.name).string()
                                          : a.outputDir;
  options.quiet = a.quiet;
  options.checkpointEvery = a.checkpointEvery;
  RunSummary summary;
  const int code = runScene(loaded, options, summary);
  printOutcome(summary, options.outputDir, a.quiet, code);
  return code;
}
