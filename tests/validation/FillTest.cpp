// Mold filling in the cavity of support/CavityScene.h (6 ms to fill by volume): the run
// stops when it is full and reports when the front reached the lid and when the upper
// half was full.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "support/CavityScene.h"
#include "support/RunScene.h"

namespace fibermps {
namespace {

// The cavity with two fill events: the front at the lid, the upper half full.
std::string cavityWithEvents() {
  nlohmann::json j = testing::cavityScene();
  j["analysis"] = nlohmann::json::parse(R"({ "fill_events": [
    { "name": "front_at_lid", "box": [[0, 4.5e-3], [5e-3, 5e-3]] },
    { "name": "upper_half_full", "box": [[0, 2.5e-3], [5e-3, 5e-3]], "when": "full" } ] })");
  return j.dump();
}

RunSummary runText(const std::string& text, std::filesystem::path& dir) {
  const std::filesystem::path scene = std::filesystem::temp_directory_path() / ("fibermps_fill_" + std::to_string(::getpid()) + ".json");
  std::ofstream(scene) << text;
  const RunSummary s = testing::runSceneFile(scene.string(), {}, dir);
  std::filesystem::remove(scene);
  return s;
}

}  // namespace

TEST(Fill, CavityStopsWhenFullWithItsEventsInOrder) {
  std::filesystem::path dir;
  const RunSummary s = runText(cavityWithEvents(), dir);
  ASSERT_EQ(s.status, "ok") << s.message;
  ASSERT_EQ(s.fillEvents.size(), 2u);
  const double lid = s.fillEvents[0].second, upper = s.fillEvents[1].second;
  std::printf("cavity: front at the lid %.4f s, upper half full %.4f s, full %.4f s (volume: 0.006 s), %ld steps\n",
              lid, upper, s.fullAt, s.steps);
  EXPECT_NE(s.message.find("full"), std::string::npos) << s.message;
  EXPECT_NEAR(s.simulatedTime, s.fullAt, 1e-12);
  // Full within 10 % of the volume estimate: the fountain front leaves the corners last.
  EXPECT_NEAR(s.fullAt, 0.006, 0.0006);
  EXPECT_GT(lid, 0.0);
  EXPECT_LE(lid, upper);
  EXPECT_LE(upper, s.fullAt);
  std::filesystem::remove_all(dir);
}

TEST(Fill, StopWhenFullNeedsAnInflow) {
  nlohmann::json j = nlohmann::json::parse(cavityWithEvents());
  j.erase("inflow");
  std::filesystem::path dir;
  const RunSummary s = runText(j.dump(), dir);
  EXPECT_EQ(s.status, "invalid");
  EXPECT_NE(s.message.find("time.stop_when_full"), std::string::npos) << s.message;
}

}  // namespace fibermps
