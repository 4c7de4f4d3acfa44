// Seed ensembles through the command line: `fibermps ensemble` runs the seeds into their
// own folders and merges their orientation statistics (counts summed); the same seed
// gives the same statistics twice; `fibermps merge` names a run without statistics and
// still merges the others; under `mpirun -np 2` (when built with MPI) the ranks share the
// seeds and rank 0 writes the same merge as one machine does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "analysis/RegionOrientation.h"
#include "support/CavityScene.h"
#include "support/Cli.h"

namespace fibermps {
namespace {

namespace fs = std::filesystem;

// The cavity of FillTest with fibers entering at 20 %, at random angles.
std::string cavityWithFibers() {
  nlohmann::json j = testing::cavityScene();
  j["name"] = "ensemble_cavity";
  j["fibers"] = {{"particles_per_fiber", 4}, {"inflow", {{"volume_fraction", 0.2}, {"orientation", "random"}}}};
  j["output"]["every"] = 0.002;
  j["analysis"] = nlohmann::json::parse(R"({ "regions": [ { "name": "lower", "box": [[0, 0], [5e-3, 2.5e-3]] },
                                                           { "name": "upper", "box": [[0, 2.5e-3], [5e-3, 5e-3]] } ] })");
  return j.dump();
}

int run(const std::string& args, const fs::path& log) { return testing::runCli(args, log); }
std::string read(const fs::path& p) { return testing::readFile(p); }

std::vector<RegionSample> samples(const fs::path& csv) {
  std::vector<RegionSample> s;
  std::string problem;
  EXPECT_TRUE(parseRegionSamplesCsv(read(csv), s, problem)) << csv << ": " << problem;
  return s;
}

struct Ensemble : ::testing::Test {
  fs::path dir = fs::temp_directory_path() / ("fibermps_ensemble_" + std::to_string(::getpid()));
  fs::path scene = dir / "cavity.json";
  void SetUp() override {
    fs::create_directories(dir);
    std::ofstream(scene) << cavityWithFibers();
  }
  void TearDown() override { fs::remove_all(dir); }
};

}  // namespace

TEST_F(Ensemble, MergesTheSeedsCountsAndRepeatsASeed) {
  const fs::path out = dir / "ens";
  ASSERT_EQ(run("ensemble " + scene.string() + " --runs 3 --jobs 2 --seed0 5 --out " + out.string(), dir / "log"), 0)
      << read(dir / "log");
  const std::vector<RegionSample> merged = samples(out / "orientation.csv");
  ASSERT_EQ(merged.size(), 2u);
  long total[2] = {0, 0};
  std::vector<long> bins[2];
  for (int seed = 5; seed <= 7; ++seed) {
    const std::vector<RegionSample> one = samples(out / ("seed_" + std::to_string(seed)) / "orientation.csv");
    ASSERT_EQ(one.size(), 2u);
    for (int r = 0; r < 2; ++r) {
      total[r] += one[r].stats.total;
      bins[r].resize(one[r].stats.counts.size(), 0);
      for (std::size_t b = 0; b < bins[r].size(); ++b) bins[r][b] += one[r].stats.counts[b];
    }
  }
  for (int r = 0; r < 2; ++r) {
    EXPECT_EQ(merged[r].stats.total, total[r]) << merged[r].region;
    EXPECT_EQ(merged[r].stats.counts, bins[r]) << merged[r].region;
  }
  EXPECT_GT(total[0] + total[1], 10);
  std::printf("ensemble of 3: %ld fibers below, %ld above\n", total[0], total[1]);
  // Determinism: seed 6 again, alone.
  ASSERT_EQ(run("run " + scene.string() + " --quiet --set seed=6 --out " + (dir / "again").string(), dir / "log2"), 0);
  EXPECT_EQ(read(dir / "again" / "orientation.csv"), read(out / "seed_6" / "orientation.csv"));
}

// --checkpoint-every reaches every run: each seed's folder has its checkpoint.
TEST_F(Ensemble, PassesCheckpointsToEveryRun) {
  const fs::path out = dir / "ens";
  ASSERT_EQ(run("ensemble " + scene.string() + " --runs 2 --jobs 2 --checkpoint-every 0.001 --out " + out.string(),
                dir / "log"), 0)
      << read(dir / "log");
  for (int seed : {1, 2}) EXPECT_TRUE(fs::exists(out / ("seed_" + std::to_string(seed)) / "checkpoint.bin")) << seed;
  EXPECT_EQ(run("ensemble " + scene.string() + " --runs 2 --checkpoint-every -1", dir / "log"), 2);
}

// Runs whose threads outnumber the cores get waiting threads that sleep (their spinning
// slows runs that share cores many times over); runs that fit the cores keep spinning, and
// a policy the user set is kept.
TEST_F(Ensemble, ThreadsBeyondTheCoresSleepWhileTheyWait) {
  ::unsetenv("OMP_WAIT_POLICY");
  const std::string jobs = std::to_string(std::max(1u, std::thread::hardware_concurrency()));
  const std::string note = "more than the cores: waiting threads sleep";
  ASSERT_EQ(run("ensemble " + scene.string() + " --runs 2 --jobs " + jobs + " --threads 2 --out " +
                    (dir / "shared").string(), dir / "log"), 0)
      << read(dir / "log");
  EXPECT_NE(read(dir / "log").find(note), std::string::npos) << read(dir / "log");
  ASSERT_EQ(run("ensemble " + scene.string() + " --runs 1 --jobs 1 --threads 1 --out " +
                    (dir / "alone").string(), dir / "log"), 0)
      << read(dir / "log");
  EXPECT_EQ(read(dir / "log").find(note), std::string::npos) << read(dir / "log");
  ::setenv("OMP_WAIT_POLICY", "active", 1);
  ASSERT_EQ(run("ensemble " + scene.string() + " --runs 2 --jobs " + jobs + " --threads 2 --out " +
                    (dir / "chosen").string(), dir / "log"), 0)
      << read(dir / "log");
  ::unsetenv("OMP_WAIT_POLICY");
  EXPECT_EQ(read(dir / "log").find(note), std::string::npos) << read(dir / "log");
}

TEST_F(Ensemble, MergeNamesARunWithoutStatisticsAndMergesTheRest) {
  const fs::path out = dir / "ens";
  ASSERT_EQ(run("ensemble " + scene.string() + " --runs 2 --out " + out.string(), dir / "log"), 0) << read(dir / "log");
  fs::create_directories(dir / "failed_run");
  const int code = run("merge " + (out / "seed_1").string() + " " + (out / "seed_2").string() + " " +
                           (dir / "failed_run").string() + " --out " + (dir / "merged.csv").string(),
                       dir / "log3");
  EXPECT_EQ(code, 1);
  const std::string log = read(dir / "log3");
  EXPECT_NE(log.find("failed_run: no orientation.csv"), std::string::npos) << log;
  EXPECT_NE(log.find("merged 2 of 3 runs"), std::string::npos) << log;
  EXPECT_EQ(read(dir / "merged.csv"), read(out / "orientation.csv"));
  // Each run and each merge draws its histograms beside its CSV.
  for (const fs::path& svg : {out / "seed_1" / "orientation.svg", out / "orientation.svg", dir / "merged.svg"}) {
    const std::string text = read(svg);
    EXPECT_NE(text.find(">lower</text>"), std::string::npos) << svg;
    EXPECT_NE(text.find(">upper</text>"), std::string::npos) << svg;
  }
}

#ifdef FIBERMPS_MPIEXEC
TEST_F(Ensemble, TwoMpiRanksShareTheSeedsAndRankZeroWritesTheSameMerge) {
  ASSERT_EQ(run("ensemble " + scene.string() + " --runs 3 --jobs 1 --out " + (dir / "serial").string(), dir / "log"), 0)
      << read(dir / "log");
  // Open MPI refuses root unless told; CI runs as root.
  const std::string mpirun = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " + std::string(FIBERMPS_MPIEXEC) +
                             " -np 2 --oversubscribe " + FIBERMPS_BINARY + " ensemble " + scene.string() +
                             " --runs 3 --jobs 1 --out " + (dir / "mpi").string() + " >" + (dir / "mpi.log").string() +
                             " 2>&1";
  const int status = std::system(mpirun.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read(dir / "mpi.log");
  const std::string log = read(dir / "mpi.log");
  EXPECT_NE(log.find("on each of 2 MPI ranks"), std::string::npos) << log;
  EXPECT_NE(log.find("merged 3 of 3 runs"), std::string::npos) << log;
  for (int seed = 1; seed <= 3; ++seed)
    EXPECT_TRUE(fs::exists(dir / "mpi" / ("seed_" + std::to_string(seed)) / "orientation.csv")) << seed;
  EXPECT_EQ(read(dir / "mpi" / "orientation.csv"), read(dir / "serial" / "orientation.csv"));
}
#endif

}  // namespace fibermps
