// The per-particle loops run on OpenMP threads (core/Parallel.h) without changing a result:
// every parallel loop writes only its own particle's entries and whatever it gathers from
// many particles is concatenated in particle order, so sums run in the same order on any
// number of threads. The tolerance is therefore zero: the T-bifurcation's first 0.01 s
// (inflow, fibers from it, free surface, both CHOLMOD solves, Bullet) must give
// byte-identical particle and fiber frames with 1 and 2 threads, and with 2 threads twice.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include "core/Parallel.h"
#include "support/RunScene.h"

namespace fibermps {
namespace {

using Files = std::map<std::string, std::string>;  // path below the run folder -> bytes

Files runWithThreads(int threads, RunSummary& summary) {
  setThreadCount(threads);
  std::filesystem::path dir;
  summary = testing::runSceneFile(testing::sceneFile("t_bifurcation.json"),
                                  {"time.end=0.01", "output.every=0.005"}, dir);
  Files files;
  for (const char* folder : {"frames", "fibers"})
    for (const auto& entry : std::filesystem::directory_iterator(dir / folder)) {
      std::ifstream in(entry.path(), std::ios::binary);
      files[std::string(folder) + "/" + entry.path().filename().string()] =
          std::string(std::istreambuf_iterator<char>(in), {});
    }
  std::filesystem::remove_all(dir);
  return files;
}

TEST(Threads, OneAndTwoThreadsGiveByteIdenticalFrames) {
  RunSummary one, two, twoAgain;
  const Files serial = runWithThreads(1, one);
  const Files parallel = runWithThreads(2, two);
  const Files parallelAgain = runWithThreads(2, twoAgain);
  setThreadCount(0);
  ASSERT_EQ(one.status, "ok") << one.message;
  ASSERT_EQ(two.status, "ok") << two.message;
  EXPECT_EQ(one.threads, 1);
  EXPECT_EQ(two.threads, 2);
  EXPECT_GT(two.fibers, 0u) << "the window must include fibers from the inflow";
  ASSERT_GE(serial.size(), 6u);  // 3 frames of particles, 3 of fibers
  ASSERT_EQ(serial.size(), parallel.size());
  for (const auto& [name, bytes] : serial) {
    EXPECT_EQ(bytes, parallel.at(name)) << name << " differs between 1 and 2 threads";
    EXPECT_EQ(parallel.at(name), parallelAgain.at(name)) << name << " differs between two runs on 2 threads";
  }
  EXPECT_EQ(one.steps, two.steps);
}

}  // namespace
}  // namespace fibermps
