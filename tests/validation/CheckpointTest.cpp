// Checkpoint and restart: a run stopped after a checkpoint and resumed from it must write
// byte-identical files to the same run made in one go (tolerance zero: every frame, the
// fiber frames, the orientation and Jeffery CSVs). The cases cover every state a step
// carries: the T-bifurcation (inflow piston, fibers from the inflow and their random
// generator, Stokes pressure, CHOLMOD, Bullet) and a dense fiber suspension in shear
// (Bullet contacts and periodic images across the checkpoint, the Jeffery tracker). A checkpoint that is
// missing, truncated, corrupt or not a checkpoint is refused with exit 2, one line that
// says which, and the run's files untouched.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <unistd.h>

#include "app/Runner.h"
#include "support/DensePackScene.h"
#include "support/RunScene.h"

namespace fibermps {
namespace {

using Files = std::map<std::string, std::string>;  // path below the run folder -> bytes

std::string bytesOf(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Every output file but the summary (wall times) and the checkpoint itself.
Files outputsOf(const std::filesystem::path& dir) {
  Files files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = std::filesystem::relative(entry.path(), dir).string();
    if (name == "summary.json" || name == "checkpoint.bin") continue;
    files[name] = bytesOf(entry.path());
  }
  return files;
}

struct Pieces {
  RunSummary whole, stopped, resumed;
  Files wholeFiles, resumedFiles;
};

// The scene in one go and, into another folder, stopped after `stopAfter` checkpoints and
// resumed from the last.
Pieces runInPieces(const std::string& scenePath, const std::vector<std::string>& overrides, double every,
                   int stopAfter) {
  Pieces p;
  RunOptions options;
  options.checkpointEvery = every;
  std::filesystem::path wholeDir, piecesDir;
  p.whole = testing::runSceneFile(scenePath, overrides, wholeDir, options);
  options.stopAfterCheckpoints = stopAfter;
  p.stopped = testing::runSceneFile(scenePath, overrides, piecesDir, options);
  RunOptions resume;
  resume.outputDir = piecesDir.string();
  resume.quiet = true;
  resumeRun(resume, p.resumed);
  p.wholeFiles = outputsOf(wholeDir);
  p.resumedFiles = outputsOf(piecesDir);
  std::filesystem::remove_all(wholeDir);
  std::filesystem::remove_all(piecesDir);
  return p;
}

void expectIdentical(const Pieces& p, std::size_t minimumFiles) {
  ASSERT_EQ(p.whole.status, "ok") << p.whole.message;
  ASSERT_EQ(p.stopped.status, "interrupted") << p.stopped.message;
  ASSERT_EQ(p.resumed.status, "ok") << p.resumed.message;
  EXPECT_GT(p.resumed.resumedFrom, 0.0);
  EXPECT_LT(p.stopped.steps, p.whole.steps) << "the run must have stopped before its end";
  EXPECT_EQ(p.resumed.steps, p.whole.steps);
  EXPECT_EQ(p.resumed.simulatedTime, p.whole.simulatedTime);
  EXPECT_EQ(p.resumed.framesWritten, p.whole.framesWritten);
  EXPECT_EQ(p.resumed.maxFiberContacts, p.whole.maxFiberContacts);
  ASSERT_GE(p.wholeFiles.size(), minimumFiles);
  ASSERT_EQ(p.wholeFiles.size(), p.resumedFiles.size());
  for (const auto& [name, bytes] : p.wholeFiles) {
    ASSERT_TRUE(p.resumedFiles.count(name)) << name << " missing after the resume";
    EXPECT_TRUE(bytes == p.resumedFiles.at(name)) << name << " differs between the run in one go and the resumed one";
  }
}

TEST(Checkpoint, TBifurcationResumedGivesByteIdenticalFrames) {
  // 0.02 s: about 40 columns from the piston and their fibers; stopped at t = 0.012 s.
  const Pieces p = runInPieces(testing::sceneFile("t_bifurcation.json"),
                               {"time.end=0.02", "output.every=0.004", "analysis.orientation_at=[0.01,0.02]"},
                               0.006, 2);
  EXPECT_GT(p.whole.fibers, 0u) << "the window must include fibers from the inflow";
  EXPECT_GT(p.stopped.fibers, 0u) << "fibers must be in Bullet at the checkpoint";
  expectIdentical(p, 12);  // 6 particle frames, 6 fiber frames, orientation CSV and SVG
  EXPECT_TRUE(p.wholeFiles.count("orientation.csv"));
}

TEST(Checkpoint, OrientationModelResumesExactly) {
  // The same window with the orientation model (issue 7) and its frame fields: its
  // distributions and the inflow's new particles must come back from the checkpoint.
  const Pieces p = runInPieces(
      testing::sceneFile("t_bifurcation.json"),
      {"time.end=0.02", "output.every=0.004", "analysis.orientation_at=[0.01,0.02]",
       R"(analysis.orientation_model={"interaction":[0,0.01],"cells":36})",
       R"(output.fields=["velocity","shear_rate","a11","orientation_angle"])"},
      0.006, 2);
  expectIdentical(p, 12);
  ASSERT_TRUE(p.wholeFiles.count("orientation.csv"));
  EXPECT_NE(p.wholeFiles.at("orientation.csv").find("model_a11_ci_0.01"), std::string::npos);
}

TEST(Checkpoint, FibersInContactResumedGiveByteIdenticalFrames) {
  const std::filesystem::path scene =
      std::filesystem::temp_directory_path() / ("fibermps_dense_pack_" + std::to_string(::getpid()) + ".json");
  std::ofstream(scene) << testing::kDensePackScene;
  // The dense pack of seed 1 (support/DensePackScene.h) with the Jeffery tracker, stopped at
  // t = 0.06 s: fibers in contact with each other, their periodic images and the plates.
  const Pieces p = runInPieces(scene.string(),
                               {"seed=1", "time.end=0.12", "output.every=0.01", "analysis.jeffery={\"shear_rate\":100}"},
                               0.03, 2);
  std::filesystem::remove(scene);
  EXPECT_GT(p.stopped.maxFiberContacts, 0) << "the fibers must touch, or Bullet's contacts are not tested";
  expectIdentical(p, 26);  // 13 particle frames, 13 fiber frames, the Jeffery CSV and SVG
  EXPECT_TRUE(p.wholeFiles.count("jeffery.csv"));
}

TEST(Checkpoint, WritingCheckpointsDoesNotChangeAFluidRun) {
  // Without fibers there is nothing to rebuild at a checkpoint: the same frames with and
  // without them.
  RunOptions with;
  with.checkpointEvery = 0.01;
  std::filesystem::path a, b;
  const RunSummary plain = testing::runSceneFile(testing::sceneFile("dam_break.json"), {"time.end=0.05"}, a);
  const RunSummary checked = testing::runSceneFile(testing::sceneFile("dam_break.json"), {"time.end=0.05"}, b, with);
  ASSERT_EQ(plain.status, "ok") << plain.message;
  ASSERT_EQ(checked.status, "ok") << checked.message;
  EXPECT_EQ(checked.checkpointsWritten, 4);  // 0.01 ... 0.04; none at the end
  EXPECT_TRUE(std::filesystem::exists(b / "checkpoint.bin"));
  EXPECT_EQ(outputsOf(a), outputsOf(b));
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

class BadCheckpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    RunOptions options;
    options.checkpointEvery = 0.01;
    options.stopAfterCheckpoints = 1;
    const RunSummary s =
        testing::runSceneFile(testing::sceneFile("dam_break.json"), {"time.end=0.05"}, dir_, options);
    ASSERT_EQ(s.status, "interrupted") << s.message;
    checkpoint_ = dir_ / "checkpoint.bin";
    good_ = bytesOf(checkpoint_);
    ASSERT_GT(good_.size(), 1000u);
    before_ = outputsOf(dir_);
    summaryBefore_ = bytesOf(dir_ / "summary.json");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Resumes from `bytes` as the checkpoint; the message, and checks nothing was touched.
  std::string refusal(const std::string& bytes) {
    std::ofstream(checkpoint_, std::ios::binary | std::ios::trunc) << bytes;
    RunOptions options;
    options.outputDir = dir_.string();
    options.quiet = true;
    RunSummary s;
    EXPECT_EQ(resumeRun(options, s), 2);
    EXPECT_EQ(s.status, "invalid");
    EXPECT_EQ(s.message.find('\n'), std::string::npos) << "one line: " << s.message;
    EXPECT_EQ(outputsOf(dir_), before_) << "a refused resume must not touch the frames";
    EXPECT_EQ(bytesOf(dir_ / "summary.json"), summaryBefore_) << "nor the summary";
    return s.message;
  }

  std::filesystem::path dir_, checkpoint_;
  std::string good_, summaryBefore_;
  Files before_;
};

TEST_F(BadCheckpoint, TruncatedIsRefused) {
  EXPECT_NE(refusal(good_.substr(0, good_.size() / 2)).find("truncated checkpoint"), std::string::npos);
  EXPECT_NE(refusal(good_.substr(0, 20)).find("truncated checkpoint"), std::string::npos);
}

TEST_F(BadCheckpoint, CorruptIsRefused) {
  std::string flipped = good_;
  flipped[flipped.size() / 2] ^= 0x10;
  EXPECT_NE(refusal(flipped).find("corrupt checkpoint"), std::string::npos);
}

TEST_F(BadCheckpoint, OtherFilesAreRefused) {
  EXPECT_NE(refusal("{\"name\": \"not a checkpoint\"}").find("not a fibermps checkpoint"), std::string::npos);
  std::string future = good_;
  future[8] = 99;  // format version
  EXPECT_NE(refusal(future).find("format version 99"), std::string::npos);
}

TEST_F(BadCheckpoint, MissingIsRefused) {
  std::filesystem::remove(checkpoint_);
  RunOptions options;
  options.outputDir = dir_.string();
  RunSummary s;
  EXPECT_EQ(resumeRun(options, s), 2);
  EXPECT_NE(s.message.find("cannot open the checkpoint"), std::string::npos) << s.message;
}

}  // namespace
}  // namespace fibermps
