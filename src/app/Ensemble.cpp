#include "app/Ensemble.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>
#include <thread>
#include <vector>

#include "analysis/OrientationPlot.h"
#include "analysis/RegionOrientation.h"
#include "cluster/Cluster.h"
#include "core/Parallel.h"
#include "io/AtomicFile.h"
#include "scene/SceneLoader.h"

extern char** environ;

namespace fibermps {
namespace {

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// This process's environment without the launcher's variables (Open MPI, PMIx, PMI): a run
// started from a rank is a process of its own, and must not try to join the rank's job when
// its linear solver initialises MPI. With passiveWaits, OMP_WAIT_POLICY=passive is added.
std::vector<char*> childEnvironment(bool passiveWaits) {
  static std::string passive = "OMP_WAIT_POLICY=passive";
  std::vector<char*> out;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string_view entry(*e);
    if (entry.rfind("OMPI_", 0) == 0 || entry.rfind("PMIX_", 0) == 0 || entry.rfind("PMI_", 0) == 0) continue;
    out.push_back(*e);
  }
  if (passiveWaits) out.push_back(passive.data());
  out.push_back(nullptr);
  return out;
}

// The last non-empty line of a run's log: its one-line result or diagnosis.
std::string lastLine(const std::filesystem::path& log) {
  std::istringstream in(readText(log));
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

void printTable(const std::vector<RegionSample>& merged) {
  std::printf("%-10s %-12s %8s %8s %8s  %s\n", "time", "region", "fibers", "a11", "a12", "peak bin (deg)");
  for (const RegionSample& s : merged) {
    std::size_t peak = 0;
    for (std::size_t b = 0; b < s.stats.counts.size(); ++b)
      if (s.stats.counts[b] > s.stats.counts[peak]) peak = b;
    std::printf("%-10.5g %-12s %8ld %8.4f %8.4f  %g-%g\n", s.time, s.region.c_str(), s.stats.total, s.stats.a11,
                s.stats.a12, peak * s.stats.binDegrees, (peak + 1) * s.stats.binDegrees);
  }
}

struct Child {
  pid_t pid;
  long seed;
};

// The statistics of each run directory that has them (parsed, and as text when asked); the
// others are named on stderr.
std::vector<std::vector<RegionSample>> readRunStatistics(const std::vector<std::string>& dirs,
                                                         std::vector<std::string>* texts = nullptr) {
  std::vector<std::vector<RegionSample>> runs;
  for (const std::string& dir : dirs) {
    const std::filesystem::path csv = std::filesystem::path(dir) / "orientation.csv";
    std::vector<RegionSample> samples;
    std::string problem;
    if (!std::filesystem::exists(csv)) {
      std::fprintf(stderr, "fibermps: %s: no orientation.csv (the run failed, or its scene has no analysis.regions)\n",
                   dir.c_str());
      continue;
    }
    const std::string text = readText(csv);
    if (!parseRegionSamplesCsv(text, samples, problem)) {
      std::fprintf(stderr, "fibermps: %s: %s\n", csv.c_str(), problem.c_str());
      continue;
    }
    runs.push_back(samples);
    if (texts) texts->push_back(text);
  }
  return runs;
}

// Writes the merge of `merged` (from `runs` of `attempted` runs) as CSV and SVG and prints
// the table. Exit code 0, 1 when it could not be written.
int writeMerged(const std::vector<RegionSample>& merged, std::size_t runs, std::size_t attempted,
                const std::string& outputCsv) {
  const std::string svg = std::filesystem::path(outputCsv).replace_extension(".svg").string();
  const std::string title = "merged orientation statistics of " + std::to_string(runs) + " runs";
  if (!writeFileAtomically(outputCsv, regionSamplesCsv(merged)) ||
      !writeFileAtomically(svg, orientationHistogramsSvg(merged, title))) {
    std::fprintf(stderr, "fibermps: cannot write %s or %s\n", outputCsv.c_str(), svg.c_str());
    return 1;
  }
  std::printf("merged %zu of %zu runs into %s and %s\n", runs, attempted, outputCsv.c_str(), svg.c_str());
  printTable(merged);
  return 0;
}

}  // namespace

int mergeRunDirectories(const std::vector<std::string>& dirs, const std::string& outputCsv) {
  const std::vector<std::vector<RegionSample>> runs = readRunStatistics(dirs);
  if (runs.empty()) {
    std::fprintf(stderr, "fibermps: no orientation statistics to merge\n");
    return 1;
  }
  if (writeMerged(mergeRuns(runs), runs.size(), dirs.size(), outputCsv) != 0) return 1;
  return runs.size() == dirs.size() ? 0 : 1;
}

int runEnsemble(const EnsembleOptions& options) {
  const Cluster cluster;  // under mpirun: rank r runs the seeds r, r + size, ...
  if (!cluster.problem().empty()) {
    std::fprintf(stderr, "fibermps: %s\n", cluster.problem().c_str());
    return 1;
  }
  const bool root = cluster.rank() == 0;
  LoadedScene loaded = loadSceneFile(options.scenePath, options.overrides);
  if (!loaded.ok()) {
    if (!root) return 2;  // rank 0 tells
    for (const SceneError& e : loaded.errors) std::fprintf(stderr, "%s: %s\n", options.scenePath.c_str(), e.line().c_str());
    std::fprintf(stderr, "fibermps: %zu problem%s in the scene; nothing was run or written\n", loaded.errors.size(),
                 loaded.errors.size() == 1 ? "" : "s");
    return 2;
  }
  const std::filesystem::path dir = options.outputDir.empty()
                                        ? std::filesystem::path("out") / (loaded.scene.name + "_ensemble")
                                        : std::filesystem::path(options.outputDir);
  std::filesystem::create_directories(dir);
  const long seed0 = options.seed0 >= 0 ? options.seed0 : static_cast<long>(loaded.scene.seed);
  // Ranks on one machine share its cores.
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / cluster.localSize());
  const int jobs = options.jobs > 0 ? options.jobs : cores;
  const int fromEnvironment = threadsFromEnvironment();
  const int threads = options.threads > 0    ? options.threads
                      : fromEnvironment > 0 ? fromEnvironment
                                            : std::max(1, cores / jobs);
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();

  std::vector<std::string> runDirs;
  std::map<long, int> exitCodes;
  std::vector<Child> running;
  const auto reapOne = [&]() {
    int status = 0;
    const pid_t pid = ::wait(&status);
    for (std::size_t k = 0; k < running.size(); ++k)
      if (running[k].pid == pid) {
        exitCodes[running[k].seed] = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        running.erase(running.begin() + static_cast<long>(k));
        return;
      }
  };
  // Runs whose threads outnumber the cores get waiting threads that sleep, unless the user
  // chose a policy: libgomp's idle threads spin, and runs that share cores then slow each
  // other many times over (README).
  const bool passiveWaits = jobs * threads > cores && threads > 1 && std::getenv("OMP_WAIT_POLICY") == nullptr;
  if (root)
    std::printf("ensemble: %d runs of %s, seeds %ld-%ld, %d at a time (%d thread%s each%s)%s, into %s\n",
                options.runs, options.scenePath.c_str(), seed0, seed0 + options.runs - 1, jobs, threads,
                threads == 1 ? "" : "s", passiveWaits ? ", more than the cores: waiting threads sleep" : "",
                cluster.size() > 1 ? (" on each of " + std::to_string(cluster.size()) + " MPI ranks").c_str() : "",
                dir.c_str());
  std::fflush(stdout);
  std::vector<char*> environment = childEnvironment(passiveWaits);
  std::vector<int> mine;  // this rank's share of the runs
  for (int r = cluster.rank(); r < options.runs; r += cluster.size()) mine.push_back(r);
  for (const int r : mine) {
    const long seed = seed0 + r;
    const std::filesystem::path runDir = dir / ("seed_" + std::to_string(seed));
    runDirs.push_back(runDir.string());
    std::vector<std::string> args = {self,     "run",  options.scenePath,         "--quiet",
                                     "--out",  runDir.string(), "--threads", std::to_string(threads),
                                     "--set",  "seed=" + std::to_string(seed)};
    for (const std::string& o : options.overrides) {
      args.push_back("--set");
      args.push_back(o);
    }
    if (options.checkpointEvery > 0.0) {
      char every[32];
      std::snprintf(every, sizeof every, "%.17g", options.checkpointEvery);
      args.push_back("--checkpoint-every");
      args.push_back(every);
    }
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string log = (dir / ("seed_" + std::to_string(seed) + ".log")).string();
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
    while (static_cast<int>(running.size()) >= jobs) reapOne();
    pid_t pid = 0;
    const int error = posix_spawn(&pid, self.c_str(), &files, nullptr, argv.data(), environment.data());
    posix_spawn_file_actions_destroy(&files);
    if (error != 0) {
      exitCodes[seed] = 127;
      continue;
    }
    running.push_back({pid, seed});
  }
  while (!running.empty()) reapOne();

  long failedHere = 0;
  for (const auto& [seed, code] : exitCodes) {
    if (code == 0) continue;
    ++failedHere;
    std::fprintf(stderr, "fibermps: seed %ld failed (exit %d): %s\n", seed, code,
                 lastLine(dir / ("seed_" + std::to_string(seed) + ".log")).c_str());
  }
  const long failed = cluster.sum(failedHere);
  if (root) std::printf("ensemble: %ld of %d runs succeeded\n", options.runs - failed, options.runs);
  if (loaded.scene.orientation.regions.empty()) return failed ? 1 : 0;

  // Each rank sends the statistics of its runs to rank 0 (a few kB each, so the runs'
  // own CSVs, joined by a record separator), which merges them as if it had run them all:
  // the same file as a run on one machine.
  std::vector<std::string> good;
  for (std::size_t k = 0; k < mine.size(); ++k)
    if (exitCodes[seed0 + mine[k]] == 0) good.push_back(runDirs[k]);
  std::vector<std::string> texts;
  readRunStatistics(good, &texts);
  const char separator = '\x1e';
  std::string joined;
  for (const std::string& text : texts) joined += text + separator;
  const std::vector<std::string> fromRanks = cluster.gatherToRoot(joined);
  if (!root) return failed ? 1 : 0;
  std::vector<std::vector<RegionSample>> parts;
  for (const std::string& rankText : fromRanks) {
    std::istringstream records(rankText);
    std::string text;
    while (std::getline(records, text, separator)) {
      std::vector<RegionSample> samples;
      std::string problem;
      if (!parseRegionSamplesCsv(text, samples, problem)) {
        std::fprintf(stderr, "fibermps: statistics from another rank did not parse: %s\n", problem.c_str());
        return 1;
      }
      parts.push_back(samples);
    }
  }
  const long merged = static_cast<long>(parts.size());
  if (parts.empty()) {
    std::fprintf(stderr, "fibermps: no orientation statistics to merge\n");
    return 1;
  }
  const int write = writeMerged(mergeRuns(parts), static_cast<std::size_t>(merged),
                                static_cast<std::size_t>(options.runs), (dir / "orientation.csv").string());
  return failed || write || merged < options.runs ? 1 : 0;
}

}  // namespace fibermps
