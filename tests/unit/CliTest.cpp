// The command line: exit codes, and nothing written for an invalid scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "support/Cli.h"

namespace {

namespace fs = std::filesystem;

int run(const std::string& args, const fs::path& log) { return fibermps::testing::runCli(args, log); }
std::string read(const fs::path& p) { return fibermps::testing::readFile(p); }

struct Cli : ::testing::Test {
  fs::path dir = fs::temp_directory_path() / ("fibermps_cli_" + std::to_string(::getpid()));
  fs::path log = dir / "log.txt";
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  fs::path scene(const std::string& text) {
    const fs::path p = dir / "scene.json";
    std::ofstream(p) << text;
    return p;
  }
};

const char* kTank = R"({"name": "cli_tank", "particles": {"spacing": 0.01},
  "geometry": {"walls": [{"polyline": [[0, 0.2], [0, 0], [0.1, 0], [0.1, 0.2]], "side": "right"}],
               "fluid_blocks": [{"box": [[0, 0], [0.1, 0.05]]}]},
  "gravity": [0, -9.81], "time": {"end": 0.01, "dt_max": 1e-3}, "output": {"every": 0.005}})";

}  // namespace

TEST_F(Cli, HelpAndVersion) {
  EXPECT_EQ(run("--help", log), 0);
  EXPECT_NE(read(log).find("fibermps run SCENE.json"), std::string::npos);
  EXPECT_EQ(run("--version", log), 0);
  EXPECT_NE(read(log).find("fibermps "), std::string::npos);
}

// Every command answers --help with its own usage line and exits 0.
TEST_F(Cli, EveryCommandHasHelp) {
  for (const char* command : {"run", "resume", "check", "ensemble", "merge", "fit-ci"}) {
    EXPECT_EQ(run(std::string(command) + " --help", log), 0) << command;
    const std::string text = read(log);
    EXPECT_EQ(text.rfind("usage: fibermps " + std::string(command) + " ", 0), 0u) << text;
  }
  EXPECT_EQ(run("fly --help", log), 2);
}

// A number past double's range in a scene: one line, exit 2, no abort.
TEST_F(Cli, NumberOutOfRangeInASceneExitsWith2) {
  EXPECT_EQ(run("check " + scene(R"({"name": 1e999})").string(), log), 2);
  EXPECT_NE(read(log).find("not valid JSON"), std::string::npos) << read(log);
}

TEST_F(Cli, BadArgumentsExitWith2) {
  EXPECT_EQ(run("", log), 2);
  EXPECT_EQ(run("fly scene.json", log), 2);
  EXPECT_EQ(run("run", log), 2);
  EXPECT_EQ(run("run " + scene(kTank).string() + " --bogus", log), 2);
  EXPECT_EQ(run("run " + (dir / "missing.json").string(), log), 2);
}

TEST_F(Cli, InvalidSceneExitsWith2AndWritesNothing) {
  const fs::path out = dir / "out";
  const fs::path s = scene(kTank);
  EXPECT_EQ(run("run " + s.string() + " --out " + out.string() + " --set fluid.viscosity=-1", log), 2);
  EXPECT_NE(read(log).find("fluid.viscosity: found -1, expected a number >= 0"), std::string::npos) << read(log);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, CheckDescribesTheScene) {
  EXPECT_EQ(run("check " + scene(kTank).string(), log), 0);
  EXPECT_NE(read(log).find("50 fluid"), std::string::npos) << read(log);
  EXPECT_NE(read(log).find("Correction: minimum pressure gradient"), std::string::npos) << read(log);
  EXPECT_EQ(run("check " + scene(kTank).string() + " --print-scene", log), 0);
  EXPECT_NE(read(log).find("\"courant\": 0.2"), std::string::npos) << read(log);
  EXPECT_EQ(run("check " + scene(kTank).string() + " --print-keys", log), 0);
  EXPECT_NE(read(log).find("| `time.courant` | 0.2 | (0, 1] |"), std::string::npos) << read(log);
}

// check names the stages a run of the scene times, in its order: with a free surface, and
// in a closed box filled to the lid, without.
TEST_F(Cli, CheckListsTheStagesARunTimes) {
  std::string closed = kTank;
  const std::string open = "[[0, 0.2], [0, 0], [0.1, 0], [0.1, 0.2]]";
  closed.replace(closed.find(open), open.size(), "[[0, 0.05], [0, 0], [0.1, 0], [0.1, 0.05], [0, 0.05]]");
  for (const bool lid : {false, true}) {
    const fs::path out = dir / "out";
    const std::string file = scene(lid ? closed : kTank).string();
    ASSERT_EQ(run("run " + file + " --quiet --out " + out.string(), log), 0) << read(log);
    const nlohmann::json summary = nlohmann::json::parse(read(out / "summary.json"));
    std::string stages;
    for (const auto& stage : summary["stages"])
      stages += (stages.empty() ? "" : ", ") + stage.get<std::string>();
    EXPECT_EQ(stages.find("free surface") == std::string::npos, lid) << stages;
    ASSERT_EQ(run("check " + file, log), 0) << read(log);
    EXPECT_NE(read(log).find("Stages: " + stages + "."), std::string::npos) << read(log) << "\n" << stages;
    fs::remove_all(out);
  }
}

TEST_F(Cli, RunWritesFramesSeriesAndSummary) {
  const fs::path out = dir / "out";
  EXPECT_EQ(run("run " + scene(kTank).string() + " --quiet --out " + out.string(), log), 0) << read(log);
  EXPECT_TRUE(fs::exists(out / "frames.pvd"));
  EXPECT_TRUE(fs::exists(out / "frames/frame_000002.vtp"));
  const std::string summary = read(out / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"ok\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"pressure solve\""), std::string::npos);
  EXPECT_EQ(summary.find("\"rigid\""), std::string::npos);  // no fibers, no rigid stage
}

// Without --threads a run takes OMP_NUM_THREADS (as any OpenMP program would), with it
// the flag; summary.json records the count the run used.
TEST_F(Cli, ThreadsComeFromTheFlagOrOmpNumThreads) {
  const fs::path s = scene(kTank);
  const auto threadsOf = [&](const std::string& extra, const char* environment) {
    if (environment)
      ::setenv("OMP_NUM_THREADS", environment, 1);
    else
      ::unsetenv("OMP_NUM_THREADS");
    const fs::path out = dir / "threads";
    const int status = run("run " + s.string() + " --quiet --out " + out.string() + extra, log);
    ::unsetenv("OMP_NUM_THREADS");
    EXPECT_EQ(status, 0) << read(log);
    return nlohmann::json::parse(read(out / "summary.json")).at("threads").get<int>();
  };
  EXPECT_EQ(threadsOf("", "3"), 3);
  EXPECT_EQ(threadsOf(" --threads 2", "3"), 2);
  EXPECT_EQ(threadsOf("", "1"), 1);
  EXPECT_EQ(threadsOf("", nullptr), static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  EXPECT_EQ(threadsOf("", "many"), static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
}

// A run (or a resume) of kHugePageParticles or more restarts itself with glibc's heap on
// transparent huge pages where the kernel gives them only when asked (core/HeapPolicy.h);
// a small run and a user's own GLIBC_TUNABLES are left alone. summary.json says which it
// got.
TEST_F(Cli, LargeRunsPutTheHeapOnHugePages) {
  std::string line;
  std::getline(std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"), line);
  const bool always = line.find("[always]") != std::string::npos;
  const bool madvise = line.find("[madvise]") != std::string::npos;
  const fs::path s = scene(kTank);
  const auto hugePages = [&](const std::string& extra) {
    const fs::path out = dir / "pages";
    EXPECT_EQ(run("run " + s.string() + " --quiet --out " + out.string() + extra, log), 0) << read(log);
    const nlohmann::json summary = nlohmann::json::parse(read(out / "summary.json"));
    return std::make_pair(summary.at("huge_pages").get<bool>(), summary.at("particles").at("fluid").get<long>());
  };
  // 55 611 resin particles, two steps.
  const std::string large = " --set particles.spacing=3e-4 --set time.end=2e-5 --set time.dt_max=1e-5 --set output.every=1e-5";
  ::unsetenv("GLIBC_TUNABLES");
  const auto [largeOnPages, largeCount] = hugePages(large + " --checkpoint-every 1e-5");
  EXPECT_GE(largeCount, 50000);
  EXPECT_EQ(largeOnPages, always || madvise);
  // resume decides by the checkpoint's scene.
  const fs::path pages = dir / "pages";
  ASSERT_TRUE(fs::exists(pages / "checkpoint.bin"));
  EXPECT_EQ(run("resume " + pages.string() + " --end 3e-5 --quiet", log), 0) << read(log);
  EXPECT_EQ(nlohmann::json::parse(read(pages / "summary.json")).at("huge_pages").get<bool>(), always || madvise);
  EXPECT_EQ(hugePages("").first, always);
  ::setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=0", 1);
  EXPECT_EQ(hugePages(large).first, always);
  ::unsetenv("GLIBC_TUNABLES");
}

// A run leaves the scene it ran, every default filled in, as DIR/scene.json; running
// that file again gives byte-identical frames.
TEST_F(Cli, RunWritesTheResolvedSceneThatRepeatsIt) {
  const fs::path first = dir / "first", again = dir / "again";
  ASSERT_EQ(run("run " + scene(kTank).string() + " --quiet --out " + first.string(), log), 0) << read(log);
  const nlohmann::json resolved = nlohmann::json::parse(read(first / "scene.json"));
  EXPECT_EQ(resolved.at("pressure").at("tolerance").get<double>(), 1e-8);  // a default the tank does not set
  EXPECT_EQ(resolved.at("time").at("end").get<double>(), 0.01);
  ASSERT_EQ(run("run " + (first / "scene.json").string() + " --quiet --out " + again.string(), log), 0) << read(log);
  for (const char* frame : {"frames/frame_000000.vtp", "frames/frame_000002.vtp"})
    EXPECT_EQ(read(first / frame), read(again / frame)) << frame;
}

TEST_F(Cli, UnstableRunExitsWith3WithDiagnosisAndLastGoodFrame) {
  const fs::path out = dir / "out";
  // A tiny number-density bound makes the first compressed step count as a blow-up.
  EXPECT_EQ(run("run " + scene(kTank).string() + " --quiet --out " + out.string() +
                    " --set stability.max_pnd_ratio=1.0000001",
                log), 3) << read(log);
  EXPECT_NE(read(log).find("exceeds stability.max_pnd_ratio"), std::string::npos) << read(log);
  EXPECT_TRUE(fs::exists(out / "frames/frame_000000.vtp"));
  EXPECT_NE(read(out / "summary.json").find("\"status\": \"unstable\""), std::string::npos);
}

// A run killed outright (out of memory, kill -9) still leaves jeffery.csv up to its last
// frame: the file is rewritten with every frame, not only when the run ends.
TEST_F(Cli, KilledJefferyRunKeepsItsAnglesToTheLastFrame) {
  const fs::path out = dir / "out";
  const std::string scenePath = std::string(FIBERMPS_SCENES_DIR) + "/jeffery_ar4.json";
  std::vector<std::string> args = {FIBERMPS_BINARY, "run", scenePath, "--quiet", "--threads", "1", "--set",
                                   "time.end=1", "--set", "output.every=0.0005", "--out", out.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  // Frame 2 exists only after frame 1 and everything written with it.
  const fs::path second = out / "frames" / "frame_000002.vtp";
  for (int i = 0; i < 1200 && !fs::exists(second); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const bool reached = fs::exists(second);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(reached) << read(log);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed: " << read(log);
  EXPECT_FALSE(fs::exists(out / "summary.json"));  // it never reached its end
  std::ifstream csv(out / "jeffery.csv");
  ASSERT_TRUE(csv) << "no jeffery.csv after a killed run";
  std::string line, last;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("time", 0), 0u) << line;
  int rows = 0;
  while (std::getline(csv, line)) last = line, ++rows;
  ASSERT_GT(rows, 0);
  EXPECT_GE(std::stod(last), 0.0005 - 1e-12) << "the angles stop before frame 1: " << last;
  EXPECT_TRUE(fs::exists(out / "jeffery.svg"));
}

TEST_F(Cli, CheckpointAndResume) {
  const fs::path out = dir / "run";
  const std::string tank = scene(kTank).string();
  EXPECT_EQ(run("run " + tank + " --out " + out.string() + " --checkpoint-every 0", log), 2);
  EXPECT_NE(read(log).find("--checkpoint-every needs a time in simulated seconds > 0"), std::string::npos) << read(log);
  EXPECT_EQ(run("run " + tank + " --out " + out.string() + " --checkpoint-every 0.004 --quiet", log), 0) << read(log);
  ASSERT_TRUE(fs::exists(out / "checkpoint.bin"));
  // The run is over; resuming its last checkpoint (t = 0.008 s) finishes it once more.
  EXPECT_EQ(run("resume " + out.string() + " --threads 1", log), 0) << read(log);
  EXPECT_NE(read(log).find("fibermps: ok"), std::string::npos) << read(log);
  EXPECT_NE(read(out / "summary.json").find("\"resumed_from\""), std::string::npos);
  // --end runs it on past the scene's end: to 0.016 s, frames at 0.015 too.
  EXPECT_EQ(run("resume " + out.string() + " --end 0.016 --threads 1 --quiet", log), 0) << read(log);
  EXPECT_NE(read(out / "summary.json").find("\"simulated_time\": 0.016"), std::string::npos) << read(out / "summary.json");
  EXPECT_TRUE(fs::exists(out / "frames" / "frame_000003.vtp"));
  EXPECT_EQ(run("resume " + out.string() + " --end -1", log), 2);
  // A folder without a checkpoint: exit 2 and one line that names the file.
  EXPECT_EQ(run("resume " + dir.string(), log), 2);
  const std::string message = read(log);
  EXPECT_NE(message.find((dir / "checkpoint.bin").string() + ": cannot open the checkpoint"), std::string::npos)
      << message;
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
  EXPECT_EQ(run("resume", log), 2);
}
