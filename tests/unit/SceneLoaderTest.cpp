// Scene validation: every class of error gives one line with its JSON path, the value
// found and what is allowed; a valid scene round-trips through its resolved form.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "linear/LinearSolver.h"
#include "scene/SceneLoader.h"

namespace fibermps {
namespace {

const char* kValid = R"({
  "name": "tank",
  "particles": { "spacing": 0.01 },
  "geometry": {
    "walls": [ { "polyline": [[0, 0.3], [0, 0], [0.2, 0], [0.2, 0.3]], "side": "right" } ],
    "fluid_blocks": [ { "box": [[0, 0], [0.2, 0.1]] } ]
  },
  "gravity": [0, -9.81],
  "time": { "end": 0.1 }
})";

// The valid scene with one value replaced (JSON pointer, e.g. "/time/end").
std::string with(const std::string& pointer, const nlohmann::json& value) {
  nlohmann::json j = nlohmann::json::parse(kValid);
  j[nlohmann::json::json_pointer(pointer)] = value;
  return j.dump();
}

std::string only(const LoadedScene& s) {
  EXPECT_EQ(s.errors.size(), 1u);
  std::string all;
  for (const auto& e : s.errors) all += e.line() + "\n";
  return all;
}

}  // namespace

TEST(SceneLoader, ValidSceneLoadsWithDefaults) {
  const LoadedScene s = loadSceneText(kValid);
  ASSERT_TRUE(s.ok()) << s.errors.front().line();
  EXPECT_EQ(s.scene.name, "tank");
  EXPECT_DOUBLE_EQ(s.scene.reOverL0, 2.1);
  EXPECT_DOUBLE_EQ(s.scene.solver.time.courant, 0.2);
  EXPECT_EQ(s.scene.solver.pressure.solver, LinearSolverKind::Auto);
  EXPECT_EQ(s.scene.solver.fluid.viscositySolver, LinearSolverKind::Auto);
  EXPECT_EQ(s.geometry.particles.count(ParticleKind::Fluid), 200u);  // 20 x 10
  EXPECT_GT(s.geometry.particles.count(ParticleKind::Wall), 0u);
  EXPECT_GT(s.geometry.particles.count(ParticleKind::DummyWall), 0u);
}

TEST(SceneLoader, ResolvedSceneRoundTrips) {
  const LoadedScene first = loadSceneText(kValid);
  ASSERT_TRUE(first.ok());
  const LoadedScene second = loadSceneText(first.scene.resolvedJson);
  ASSERT_TRUE(second.ok()) << second.errors.front().line();
  EXPECT_EQ(first.scene.resolvedJson, second.scene.resolvedJson);
  EXPECT_EQ(first.geometry.particles.position, second.geometry.particles.position);
}

TEST(SceneLoader, UnknownKeySuggestsClosest) {
  const std::string e = only(loadSceneText(with("/time/ennd", 1.0)));
  EXPECT_NE(e.find("time.ennd: unknown key (did you mean \"end\"?)"), std::string::npos) << e;
}

TEST(SceneLoader, WrongTypeNamesPathValueAndAllowed) {
  const std::string e = only(loadSceneText(with("/particles/spacing", "fine")));
  EXPECT_NE(e.find("particles.spacing: found \"fine\", expected a number > 0"), std::string::npos) << e;
}

TEST(SceneLoader, OutOfRangeValues) {
  EXPECT_NE(only(loadSceneText(with("/fluid/viscosity", -1.0))).find("fluid.viscosity: found -1.0, expected a number >= 0"),
            std::string::npos);
  EXPECT_NE(only(loadSceneText(with("/particles/spacing", 0))).find("particles.spacing: found 0"),
            std::string::npos);
  EXPECT_NE(only(loadSceneText(with("/pressure/solver", "lu"))).find("expected one of \"auto\", \"cg\", \"cholmod\""),
            std::string::npos);
}

// "amg" is a word of every build; one without hypre refuses it with the reason.
TEST(SceneLoader, MultigridNeedsHypre) {
  const LoadedScene s = loadSceneText(with("/pressure/solver", "amg"));
  if (multigridAvailable()) {
    EXPECT_TRUE(s.ok()) << s.errors.front().line();
    EXPECT_EQ(s.scene.solver.pressure.solver, LinearSolverKind::Multigrid);
  } else {
    EXPECT_NE(only(s).find("pressure.solver: \"amg\" needs hypre"), std::string::npos) << only(s);
  }
}

TEST(SceneLoader, MissingRequiredValue) {
  nlohmann::json j = nlohmann::json::parse(kValid);
  j["time"].erase("end");
  EXPECT_NE(only(loadSceneText(j.dump())).find("time.end: missing, expected a number > 0"), std::string::npos);
}

TEST(SceneLoader, FluidBlockOutsideTheWalls) {
  const std::string e = only(loadSceneText(with("/geometry/fluid_blocks/0/box", {{0.5, 0}, {0.6, 0.1}})));
  EXPECT_NE(e.find("geometry.fluid_blocks[0]: box [[0.5, 0], [0.6, 0.1]] lies outside the walls"),
            std::string::npos) << e;
}

TEST(SceneLoader, OverlappingFluidBlocks) {
  nlohmann::json j = nlohmann::json::parse(kValid);
  j["geometry"]["fluid_blocks"].push_back({{"box", {{0.1, 0.05}, {0.2, 0.2}}}});
  const std::string e = only(loadSceneText(j.dump()));
  EXPECT_NE(e.find("geometry.fluid_blocks[1]: box [[0.1, 0.05], [0.2, 0.2]] overlaps geometry.fluid_blocks[0]"),
            std::string::npos) << e;
}

TEST(SceneLoader, FluidBlockInsideAWall) {
  nlohmann::json j = nlohmann::json::parse(kValid);
  j["geometry"]["walls"].push_back({{"box", {{0.05, 0.05}, {0.1, 0.1}}}});
  const std::string e = only(loadSceneText(j.dump()));
  EXPECT_NE(e.find("geometry.fluid_blocks[0]: box [[0, 0], [0.2, 0.1]] overlaps the walls at 25 lattice sites"),
            std::string::npos) << e;
}

TEST(SceneLoader, InconsistentTimes) {
  EXPECT_NE(only(loadSceneText(with("/time/dt_max", 1.0))).find("time.dt_max"), std::string::npos);
}

TEST(SceneLoader, ARunShorterThanTheDefaultStepBoundTakesItsEndAsTheBound) {
  const LoadedScene s = loadSceneText(with("/time/end", 4e-4));  // the default dt_max is 1e-3
  ASSERT_TRUE(s.ok()) << s.errors.front().line();
  EXPECT_DOUBLE_EQ(s.scene.solver.time.dtMax, 4e-4);
  EXPECT_DOUBLE_EQ(loadSceneText(kValid).scene.solver.time.dtMax, 1e-3);
}

TEST(SceneLoader, AllProblemsAreReportedAtOnce) {
  nlohmann::json j = nlohmann::json::parse(kValid);
  j["fluid"] = {{"density", -5}, {"viscosty", 1}};
  j["time"]["courant"] = 3;
  EXPECT_EQ(loadSceneText(j.dump()).errors.size(), 3u);
}

TEST(SceneLoader, NotJson) {
  const LoadedScene s = loadSceneText("{ \"name\": ");
  ASSERT_EQ(s.errors.size(), 1u);
  EXPECT_NE(s.errors[0].line().find("not valid JSON"), std::string::npos);
}

// A number past double's range is a JSON error of one line, not an abort.
TEST(SceneLoader, NumberOutOfRangeIsAnErrorNotACrash) {
  const LoadedScene s = loadSceneText("{\"name\": 1e999}");
  ASSERT_EQ(s.errors.size(), 1u);
  EXPECT_NE(s.errors[0].line().find("not valid JSON"), std::string::npos) << s.errors[0].line();
  EXPECT_NE(s.errors[0].line().find("1e999"), std::string::npos) << s.errors[0].line();
  const LoadedScene o = loadSceneText(kValid, {"time.end=1e999"});
  ASSERT_EQ(o.errors.size(), 1u);
  EXPECT_NE(o.errors[0].line().find("time.end: found \"1e999\", expected a number > 0"), std::string::npos)
      << o.errors[0].line();
}

// A spacing at which nothing fits is one error naming the spacing in %g, not one per
// block and wall with sixty digits.
TEST(SceneLoader, HugeSpacingIsOneShortError) {
  const std::string e = only(loadSceneText(with("/particles/spacing", 1e60)));
  EXPECT_NE(e.find("particles.spacing: found 1e+60, at which no fluid block holds a particle (the widest is 0.1 m across)"),
            std::string::npos) << e;
}

TEST(SceneLoader, OverridesApplyBeforeValidation) {
  const LoadedScene s = loadSceneText(kValid, {"time.end=0.5", "geometry.fluid_blocks.0.velocity=[1,0]"});
  ASSERT_TRUE(s.ok()) << s.errors.front().line();
  EXPECT_DOUBLE_EQ(s.scene.solver.time.end, 0.5);
  EXPECT_DOUBLE_EQ(s.geometry.particles.velocity[0].x(), 1.0);
  EXPECT_EQ(loadSceneText(kValid, {"time.end"}).errors.size(), 1u);
  EXPECT_EQ(loadSceneText(kValid, {"geometry.fluid_blocks.7.box=1"}).errors.size(), 1u);
  EXPECT_NE(only(loadSceneText(kValid, {"time.end=-2"})).find("time.end: found -2"), std::string::npos);
}

TEST(SceneLoader, InflowNeedsSpeedAndDirection) {
  nlohmann::json j = nlohmann::json::parse(kValid);
  j["inflow"] = {{"piston", {{"box", {{0, 0.3}, {0.01, 0.31}}}}}, {"direction", {0, 0}}};
  const LoadedScene s = loadSceneText(j.dump());
  std::string all;
  for (const auto& e : s.errors) all += e.line() + "\n";
  EXPECT_NE(all.find("inflow.direction: expected a non-zero vector"), std::string::npos) << all;
  EXPECT_NE(all.find("inflow.speed: missing, expected a number > 0"), std::string::npos) << all;
}

TEST(SceneLoader, InflowPistonIsAMovingWall) {
  nlohmann::json j = nlohmann::json::parse(kValid);
  j["geometry"]["fluid_blocks"][0]["box"] = {{0, 0.02}, {0.2, 0.1}};
  j["inflow"] = {{"piston", {{"box", {{0, 0}, {0.2, 0.02}}}}}, {"direction", {0, 2}}, {"speed", 0.5}};
  const LoadedScene s = loadSceneText(j.dump());
  ASSERT_TRUE(s.ok()) << s.errors.front().line();
  EXPECT_TRUE(s.scene.solver.inflow.enabled);
  EXPECT_DOUBLE_EQ(s.scene.solver.inflow.direction.y(), 1.0);  // normalised
  EXPECT_EQ(s.scene.solver.inflow.pistonIds.size(), 40u);      // 20 x 2 sites
  for (int id : s.scene.solver.inflow.pistonIds)
    EXPECT_DOUBLE_EQ(s.geometry.particles.velocity[id].y(), 0.5);
  const LoadedScene again = loadSceneText(s.scene.resolvedJson);  // round trip keeps it
  ASSERT_TRUE(again.ok()) << again.errors.front().line();
  EXPECT_EQ(again.scene.resolvedJson, s.scene.resolvedJson);
}

TEST(SceneLoader, ProbeErrors) {
  nlohmann::json j = nlohmann::json::parse(kValid);
  j["analysis"]["probes"] = {{{"name", "p"}, {"line", {{0, 0}, {0, 0.1}}}, {"window", {0.05, 0.2}}},
                             {{"name", "p"}, {"line", {{0, 0}, {0, 0}}}, {"window", {0, 0}}, {"quantity", "heat"}}};
  const LoadedScene s = loadSceneText(j.dump());
  std::string all;
  for (const auto& e : s.errors) all += e.line() + "\n";
  EXPECT_NE(all.find("analysis.probes[0].window: expected [start, end] with 0 <= start <= end <= time.end"),
            std::string::npos) << all;
  EXPECT_NE(all.find("analysis.probes[1].name: \"p\" is used by another probe"), std::string::npos) << all;
  EXPECT_NE(all.find("analysis.probes[1].line: expected two distinct points"), std::string::npos) << all;
  EXPECT_NE(all.find("analysis.probes[1].quantity: found \"heat\""), std::string::npos) << all;
}

TEST(SceneLoader, SlipWallsAreMarked) {
  const LoadedScene noSlip = loadSceneText(kValid);
  const LoadedScene slip = loadSceneText(with("/geometry/walls/0/slip", true));
  ASSERT_TRUE(slip.ok() && noSlip.ok());
  std::size_t marked = 0;
  for (std::size_t i = 0; i < slip.geometry.particles.size(); ++i) {
    marked += slip.geometry.particles.wallSlip[i];
    EXPECT_EQ(noSlip.geometry.particles.wallSlip[i], 0);
  }
  EXPECT_EQ(marked, slip.geometry.particles.count(ParticleKind::Wall) +
                        slip.geometry.particles.count(ParticleKind::DummyWall));
}

TEST(SceneLoader, WallVelocityAndViscositySchemes) {
  const LoadedScene s = loadSceneText(with("/geometry/walls/0/velocity", {0.1, 0}));
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.scene.solver.fluid.viscosityScheme, ViscosityScheme::Auto);
  bool moving = false;
  for (std::size_t i = 0; i < s.geometry.particles.size(); ++i)
    moving |= s.geometry.particles.velocity[i].x() == 0.1;
  EXPECT_TRUE(moving);
  EXPECT_NE(only(loadSceneText(with("/fluid/viscosity_scheme", "semi"))).find("expected one of \"auto\", \"explicit\", \"implicit\""),
            std::string::npos);
}

TEST(SceneLoader, WallWithAStrokeBecomesAReciprocatingWall) {
  nlohmann::json j = nlohmann::json::parse(kValid);
  j["geometry"]["walls"].push_back({{"box", {{0.05, 0.2}, {0.15, 0.23}}}, {"velocity", {0, -0.1}}, {"stroke", 0.05}});
  const LoadedScene s = loadSceneText(j.dump());
  ASSERT_TRUE(s.ok()) << s.errors.front().line();
  ASSERT_EQ(s.scene.solver.reciprocatingWalls.size(), 1u);
  const ReciprocatingWall& w = s.scene.solver.reciprocatingWalls[0];
  EXPECT_EQ(w.ids.size(), 10u * 3u);  // a 0.1 m x 0.03 m box at l0 = 0.01
  EXPECT_DOUBLE_EQ(w.stroke, 0.05);
  j["geometry"]["walls"][1].erase("velocity");
  const std::string e = only(loadSceneText(j.dump()));
  EXPECT_NE(e.find("geometry.walls[1].stroke"), std::string::npos) << e;
  EXPECT_NE(e.find("needs a non-zero"), std::string::npos) << e;
}

// Orientation regions: rectangles of one name make one region; sample times default to
// the end and must lie in [0, time.end]; times without regions are refused.
TEST(SceneLoader, OrientationRegionsAndTimes) {
  nlohmann::json j = nlohmann::json::parse(kValid);
  j["analysis"]["regions"] = {{{"name", "skin"}, {"box", {{0, 0}, {0.2, 0.01}}}},
                              {{"name", "core"}, {"box", {{0, 0.01}, {0.2, 0.09}}}},
                              {{"name", "skin"}, {"box", {{0, 0.09}, {0.2, 0.1}}}}};
  const LoadedScene s = loadSceneText(j.dump());
  ASSERT_TRUE(s.ok()) << only(s);
  ASSERT_EQ(s.scene.orientation.regions.size(), 2u);
  EXPECT_EQ(s.scene.orientation.regions[0].boxes.size(), 2u);
  EXPECT_EQ(s.scene.orientation.times, std::vector<double>{0.1});
  j["analysis"]["orientation_at"] = {0.05, 0.2};
  EXPECT_NE(only(loadSceneText(j.dump())).find("analysis.orientation_at: found [0.05,0.2], expected an array of numbers"),
            std::string::npos);
  j["analysis"].erase("regions");
  j["analysis"]["orientation_at"] = {0.05};
  EXPECT_NE(only(loadSceneText(j.dump())).find("no \"regions\""), std::string::npos);
}

}  // namespace fibermps
