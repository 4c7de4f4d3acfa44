// Fibers in scenes: explicit ones replace the fluid under them, generated ones reach their
// target fraction without overlap and repeat with the seed, bad fibers are refused with
// their JSON path.
#include <gtest/gtest.h>

#include <random>

#include <nlohmann/json.hpp>

#include "core/Jeffery.h"
#include "core/Segment.h"
#include "scene/FiberPlacement.h"
#include "scene/SceneLoader.h"

namespace fibermps {
namespace {

// A 5 mm x 3 mm box of resin at rest between two plates, l0 = 0.25 mm.
nlohmann::json box() {
  return nlohmann::json::parse(R"({
    "name": "box",
    "particles": { "spacing": 0.25e-3 },
    "fluid": { "density": 900, "viscosity": 200 },
    "geometry": {
      "walls": [
        { "polyline": [[0, 0], [5e-3, 0]], "layers": 3, "side": "right" },
        { "polyline": [[0, 3e-3], [5e-3, 3e-3]], "layers": 3, "side": "left" }
      ],
      "fluid_blocks": [ { "box": [[0, 0], [5e-3, 3e-3]], "velocity_gradient": [[0, 100], [0, 0]] } ],
      "periodic": { "x": [0, 5e-3] }
    },
    "time": { "end": 0.01 }
  })");
}

std::string errors(const LoadedScene& s) {
  std::string all;
  for (const auto& e : s.errors) all += e.line() + "\n";
  return all;
}

}  // namespace

// The clearance index looks at the cells around a fiber only: its answers must be those of
// a check of every particle and every fiber, across the periodic seam and at the plates.
TEST(FiberPlacement, ClearanceIndexAnswersAsACheckOfEveryParticle) {
  const LoadedScene loaded = loadSceneText(box().dump());
  ASSERT_TRUE(loaded.ok()) << errors(loaded);
  const ParticleSet& particles = loaded.geometry.particles;
  const Domain& domain = loaded.geometry.domain;
  FiberSet shape;
  shape.spacing = 0.25e-3;
  const double l0 = shape.spacing;
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> x(-1e-3, 6e-3), y(-0.5e-3, 3.5e-3), angle(0.0, M_PI);
  const auto randomFiber = [&] {
    Fiber f;
    f.count = 4;
    f.centre = Vec2(x(random), y(random));
    domain.wrap(f.centre);
    f.angle = angle(random);
    return f;
  };
  std::vector<Fiber> placed;
  for (int k = 0; k < 12; ++k) placed.push_back(randomFiber());
  const FiberClearanceIndex index(particles, domain, shape, placed, 4);
  int free = 0, blocked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Fiber f = randomFiber();
    const Vec2 a = f.centre + shape.offset(f, 0), b = f.centre + shape.offset(f, 3);
    bool clear = true;
    for (const Fiber& g : placed) {
      const Vec2 c = f.centre + domain.minimumImage(g.centre - f.centre);
      clear = clear && segmentSegmentDistance(a, b, c + shape.offset(g, 0), c + shape.offset(g, 3)) >= l0;
    }
    for (int k = 0; k < 4 && clear; ++k) {
      const Vec2 q = f.centre + shape.offset(f, k);
      bool inFluid = false;
      for (std::size_t i = 0; i < particles.size(); ++i) {
        const double d = domain.minimumImage(particles.position[i] - q).norm();
        if (!isMovable(particles.kind[i]) && d < 0.99 * l0) clear = false;
        if (isMovable(particles.kind[i]) && d < 0.75 * l0) inFluid = true;
      }
      clear = clear && inFluid;
    }
    EXPECT_EQ(index.problemWith(f).empty(), clear) << "fiber at " << f.centre.transpose() << ", " << f.angle;
    (clear ? free : blocked)++;
    std::vector<bool> fast(particles.size(), false), every(particles.size(), false);
    index.markFluidUnder(f, fast);
    for (std::size_t i = 0; i < particles.size(); ++i)
      every[i] = particles.kind[i] == ParticleKind::Fluid &&
                 segmentDistance(f.centre + domain.minimumImage(particles.position[i] - f.centre), a, b) < 0.55 * l0;
    EXPECT_EQ(fast, every) << "fiber at " << f.centre.transpose();
  }
  EXPECT_GT(free, 50);  // both answers occur often enough to be tested
  EXPECT_GT(blocked, 50);
}

TEST(FiberPlacement, ExplicitFiberReplacesTheFluidUnderIt) {
  nlohmann::json j = box();
  const LoadedScene plain = loadSceneText(j.dump());
  j["fibers"] = {{"particles_per_fiber", 4}, {"explicit", {{{"center", {2.625e-3, 1.5e-3}}, {"angle_deg", 90}}}}};
  const LoadedScene s = loadSceneText(j.dump());
  ASSERT_TRUE(s.ok()) << errors(s);
  const ParticleSet& p = s.geometry.particles;
  EXPECT_EQ(p.count(ParticleKind::Fiber), 4u);
  EXPECT_EQ(p.count(ParticleKind::Fluid), plain.geometry.particles.count(ParticleKind::Fluid) - 4);
  ASSERT_EQ(s.geometry.fibers.size(), 1u);
  const Fiber& f = s.geometry.fibers.fibers[0];
  EXPECT_NEAR(f.angle, M_PI / 2, 1e-12);
  // The rigid fit of u = (100 y, 0) on a vertical fiber: v = 100 y_c, omega = -100.
  EXPECT_NEAR(f.velocity.x(), 100 * 1.5e-3, 1e-12);
  EXPECT_NEAR(f.angularVelocity, -100.0, 1e-9);
  // Nothing is left within half a spacing of a fiber particle.
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::Fiber) continue;
    for (std::size_t k = 0; k < p.size(); ++k)
      if (k != i) {
        EXPECT_GT((p.position[k] - p.position[i]).norm(), 0.5 * 0.25e-3);
      }
  }
  EXPECT_EQ(s.geometry.wallSlabs.size(), 2u);
}

TEST(FiberPlacement, OverlappingOrMisplacedFibersAreRefusedWithTheirPath) {
  nlohmann::json j = box();
  j["fibers"] = {{"explicit", {{{"center", {2.5e-3, 1.5e-3}}, {"angle_deg", 0}},
                               {{"center", {2.6e-3, 1.5e-3}}, {"angle_deg", 90}},
                               {{"center", {2.5e-3, 0.2e-3}}, {"angle_deg", 90}}}}};
  const LoadedScene s = loadSceneText(j.dump());
  const std::string e = errors(s);
  EXPECT_NE(e.find("fibers.explicit[1]"), std::string::npos) << e;
  EXPECT_NE(e.find("overlaps the fiber"), std::string::npos) << e;
  EXPECT_NE(e.find("fibers.explicit[2]"), std::string::npos) << e;
  EXPECT_NE(e.find("inside a wall"), std::string::npos) << e;
}

TEST(FiberPlacement, FibersOverlappingAcrossThePeriodicSeamAreRefused) {
  nlohmann::json j = box();
  // Horizontal fibers of 4 at x = 0.1 mm and 4.85 mm: 0.75 mm long, their ends 0.5 l0
  // apart through the seam at x = 0 = 5 mm.
  j["fibers"] = {{"explicit", {{{"center", {0.1e-3, 1.5e-3}}, {"angle_deg", 0}},
                               {{"center", {4.85e-3, 1.5e-3}}, {"angle_deg", 0}}}}};
  const std::string e = errors(loadSceneText(j.dump()));
  EXPECT_NE(e.find("fibers.explicit[1]"), std::string::npos) << e;
  EXPECT_NE(e.find("overlaps the fiber"), std::string::npos) << e;
}

TEST(FiberPlacement, GeneratedFibersReachTheirFractionWithoutOverlapAndRepeatWithTheSeed) {
  nlohmann::json j = box();
  j["fibers"] = {{"particles_per_fiber", 4},
                 {"generate", {{{"region", {{0, 0}, {5e-3, 3e-3}}}, {"volume_fraction", 0.2}}}}};
  const LoadedScene a = loadSceneText(j.dump()), b = loadSceneText(j.dump());
  ASSERT_TRUE(a.ok()) << errors(a);
  const std::size_t fluid = 20 * 12;  // particles of the box before fibers
  EXPECT_EQ(a.geometry.fibers.size(), static_cast<std::size_t>(std::lround(0.2 * fluid / 4)));
  ASSERT_EQ(a.geometry.particles.position.size(), b.geometry.particles.position.size());
  for (std::size_t f = 0; f < a.geometry.fibers.size(); ++f)
    EXPECT_EQ(a.geometry.fibers.fibers[f].centre, b.geometry.fibers.fibers[f].centre);
  // No two axes closer than a diameter, across the periodic seam too.
  const FiberSet& set = a.geometry.fibers;
  for (const Fiber& f : set.fibers)
    for (const Fiber& g : set.fibers) {
      if (&f == &g) continue;
      const Vec2 centre = f.centre + a.geometry.domain.minimumImage(g.centre - f.centre);
      const double d = segmentSegmentDistance(f.centre + set.offset(f, 0), f.centre + set.offset(f, f.count - 1),
                                              centre + set.offset(g, 0), centre + set.offset(g, g.count - 1));
      EXPECT_GE(d, 0.25e-3 * (1 - 1e-12)) << "fibers at " << f.centre.transpose() << " and " << g.centre.transpose();
    }
  j["seed"] = 2;
  const LoadedScene c = loadSceneText(j.dump());
  EXPECT_NE(a.geometry.fibers.fibers[0].centre, c.geometry.fibers.fibers[0].centre);
}

TEST(FiberPlacement, ImpossibleFractionIsRefused) {
  nlohmann::json j = box();
  j["fibers"] = {{"generate", {{{"region", {{0, 0}, {5e-3, 3e-3}}}, {"volume_fraction", 0.59}}}}};
  const std::string e = errors(loadSceneText(j.dump()));
  EXPECT_NE(e.find("fibers.generate[0]"), std::string::npos) << e;
  EXPECT_NE(e.find("placed only"), std::string::npos) << e;
}

// What fibers collide with: a slab per wall segment, reaching a wall thickness past its
// ends to close the corners, except where the wall turns towards its layers (the entrance
// of the T-bifurcation's branches): there the reach would stand in the fluid, and a fiber
// beside the corner stuck on it while the resin piled up (seed 2, n = 3 n0 at 0.072 s).
TEST(FiberPlacement, WallSlabsReachPastTheirEndsOnlyWhereThatStaysInTheWall) {
  GeometrySpec spec;
  WallSpec w;
  // The inlet's lower wall and the -y branch's left wall, travelled towards the inlet: the
  // layers on the left are below the inlet and left of the branch.
  w.polyline = {Vec2(15e-3, -60e-3), Vec2(15e-3, -2.5e-3), Vec2(0, -2.5e-3)};
  spec.walls.push_back(w);
  WallSpec cap;  // a closed end: from the branch's left wall round to its right wall
  cap.polyline = {Vec2(15e-3, 25e-3), Vec2(20e-3, 25e-3), Vec2(20e-3, 0)};
  spec.walls.push_back(cap);
  const double l0 = 0.25e-3, t = 3 * l0;
  const std::vector<WallSlab> slabs = wallSlabs(spec, l0);
  ASSERT_EQ(slabs.size(), 4u);
  // The branch entrance (15, -2.5) mm: the wall turns towards its layers.
  EXPECT_DOUBLE_EQ(slabs[0].reachA, t);
  EXPECT_DOUBLE_EQ(slabs[0].reachB, 0.0);
  EXPECT_DOUBLE_EQ(slabs[1].reachA, 0.0);
  EXPECT_DOUBLE_EQ(slabs[1].reachB, t);
  // The closed end's corner (20, 25) mm turns towards the fluid: both reach into the wall.
  EXPECT_DOUBLE_EQ(slabs[2].reachB, t);
  EXPECT_DOUBLE_EQ(slabs[3].reachA, t);
  EXPECT_GT(slabs[0].normal.x(), 0.0);  // the branch's fluid is at x > 15 mm
  EXPECT_GT(slabs[1].normal.y(), 0.0);  // the inlet's fluid is above y = -2.5 mm
}

}  // namespace fibermps

namespace fibermps {
namespace {

// The box with one 4-particle fiber, its "fibers" section extended by extra.
LoadedScene loadWithFiberKeys(const nlohmann::json& extra) {
  nlohmann::json j = box();
  j["fibers"] = {{"particles_per_fiber", 4}, {"explicit", {{{"center", {2.625e-3, 1.5e-3}}, {"angle_deg", 90}}}}};
  j["fibers"].update(extra);
  return loadSceneText(j.dump());
}

}  // namespace

// The rotation model's keys: r_e defaults to a cylinder's of fibers.aspect_ratio (itself
// particles_per_fiber by default), takes a number >= 1 or "infinite", and the retired
// lever key is refused with a pointer to its replacement.
TEST(FiberPlacement, EquivalentAspectRatioKeys) {
  const LoadedScene plain = loadWithFiberKeys(nlohmann::json::object());
  ASSERT_TRUE(plain.ok()) << errors(plain);
  EXPECT_NEAR(plain.geometry.fibers.equivalentAspectRatio, cylinderEquivalentAspectRatio(4.0), 1e-12);
  const LoadedScene real = loadWithFiberKeys({{"aspect_ratio", 50}});
  ASSERT_TRUE(real.ok()) << errors(real);
  EXPECT_NEAR(real.geometry.fibers.equivalentAspectRatio, cylinderEquivalentAspectRatio(50.0), 1e-12);
  EXPECT_EQ(real.geometry.particles.count(ParticleKind::Fiber), 4u);  // still 4 particles long
  const LoadedScene set = loadWithFiberKeys({{"equivalent_aspect_ratio", 10}});
  ASSERT_TRUE(set.ok()) << errors(set);
  EXPECT_DOUBLE_EQ(set.geometry.fibers.equivalentAspectRatio, 10.0);
  const LoadedScene line = loadWithFiberKeys({{"equivalent_aspect_ratio", "infinite"}});
  ASSERT_TRUE(line.ok()) << errors(line);
  EXPECT_TRUE(std::isinf(line.geometry.fibers.equivalentAspectRatio));
  EXPECT_NE(line.scene.resolvedJson.find("\"equivalent_aspect_ratio\": \"infinite\""), std::string::npos);
  EXPECT_TRUE(loadSceneText(line.scene.resolvedJson).ok());  // the resolved scene reads back

  const std::string low = errors(loadWithFiberKeys({{"equivalent_aspect_ratio", 0.5}}));
  EXPECT_NE(low.find("fibers.equivalent_aspect_ratio: found 0.5, expected a number >= 1 or \"infinite\""),
            std::string::npos) << low;
  const std::string word = errors(loadWithFiberKeys({{"equivalent_aspect_ratio", "huge"}}));
  EXPECT_NE(word.find("fibers.equivalent_aspect_ratio: found \"huge\""), std::string::npos) << word;
  const std::string lever = errors(loadWithFiberKeys({{"hydrodynamic_lever", 0.06}}));
  EXPECT_NE(lever.find("fibers.hydrodynamic_lever: is no longer a scene key; fibers turn by Jeffery's equation with "
                       "\"equivalent_aspect_ratio\""),
            std::string::npos) << lever;
  EXPECT_EQ(std::count(lever.begin(), lever.end(), '\n'), 1) << lever;
}

// rotation "particle_fit" (the paper's Eq. 11-12 as printed) has no r_e: it resolves to
// "infinite", refuses a finite one, and its resolved scene reads back.
TEST(FiberPlacement, ParticleFitRotationKeys) {
  EXPECT_EQ(loadWithFiberKeys(nlohmann::json::object()).geometry.fibers.rotation, FiberRotation::Jeffery);
  const LoadedScene fit = loadWithFiberKeys({{"rotation", "particle_fit"}});
  ASSERT_TRUE(fit.ok()) << errors(fit);
  EXPECT_EQ(fit.geometry.fibers.rotation, FiberRotation::ParticleFit);
  EXPECT_TRUE(std::isinf(fit.geometry.fibers.equivalentAspectRatio));
  EXPECT_NE(fit.scene.resolvedJson.find("\"rotation\": \"particle_fit\""), std::string::npos);
  EXPECT_TRUE(loadSceneText(fit.scene.resolvedJson).ok());
  EXPECT_TRUE(loadWithFiberKeys({{"rotation", "particle_fit"}, {"equivalent_aspect_ratio", "infinite"}}).ok());

  const std::string finite = errors(loadWithFiberKeys({{"rotation", "particle_fit"}, {"equivalent_aspect_ratio", 10}}));
  EXPECT_NE(finite.find("fibers.equivalent_aspect_ratio: found 10, but rotation \"particle_fit\""), std::string::npos)
      << finite;
  EXPECT_EQ(std::count(finite.begin(), finite.end(), '\n'), 1) << finite;
  const std::string word = errors(loadWithFiberKeys({{"rotation", "paper"}}));
  EXPECT_NE(word.find("fibers.rotation: found \"paper\", expected one of \"jeffery\", \"particle_fit\""),
            std::string::npos) << word;
}

}  // namespace fibermps
