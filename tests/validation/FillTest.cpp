// Mold filling: a 5 mm x 5 mm cavity fed by a piston at 0.5 m/s through its 5 mm wide
// bottom; 2 mm of it start full, so the rest (15 mm^2) fills in 15e-6 / (0.5 x 5e-3) =
// 6 ms. The run stops when the cavity is full and reports when the front reached the lid
// and when the upper half was full.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "support/RunScene.h"

namespace fibermps {
namespace {

const char* kCavity = R"({
  "name": "cavity_fill",
  "particles": { "spacing": 0.25e-3 },
  "fluid": { "density": 900, "viscosity": 200, "viscosity_scheme": "implicit" },
  "geometry": {
    "walls": [ { "polyline": [[0, -2e-3], [0, 5e-3], [5e-3, 5e-3], [5e-3, -2e-3]], "layers": 3, "side": "left" } ],
    "fluid_blocks": [ { "box": [[0, 0], [5e-3, 2e-3]], "velocity": [0, 0.5] } ]
  },
  "inflow": { "piston": { "box": [[0, -0.75e-3], [5e-3, 0]] }, "direction": [0, 1], "speed": 0.5 },
  "time": { "end": 0.02, "stop_when_full": true },
  "pressure": { "pnd_relaxation": 0.01 },
  "stability": { "max_pnd_ratio": 3 },
  "output": { "every": 0.001 },
  "analysis": { "fill_events": [
    { "name": "front_at_lid", "box": [[0, 4.5e-3], [5e-3, 5e-3]] },
    { "name": "upper_half_full", "box": [[0, 2.5e-3], [5e-3, 5e-3]], "when": "full" } ] }
})";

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
  const RunSummary s = runText(kCavity, dir);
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
  nlohmann::json j = nlohmann::json::parse(kCavity);
  j.erase("inflow");
  std::filesystem::path dir;
  const RunSummary s = runText(j.dump(), dir);
  EXPECT_EQ(s.status, "invalid");
  EXPECT_NE(s.message.find("time.stop_when_full"), std::string::npos) << s.message;
}

}  // namespace fibermps
