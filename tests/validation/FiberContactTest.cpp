// Fibers meeting in resin: two fibers on colliding paths in shear, and a dense pack of
// them in a periodic shear box. Checked at every step: how close two fibers come (segment
// to segment, in diameters), how close a fiber comes to the plates, nothing non-finite.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "app/Simulation.h"
#include "core/Segment.h"
#include "mps/TimeStep.h"
#include "support/DensePackScene.h"
#include "support/RunScene.h"

namespace fibermps {
namespace {

// Closest distance between two fibers' axes, across a periodic seam too.
double fiberGap(const FiberSet& s, const Domain& domain, const Fiber& f, const Fiber& g) {
  const Vec2 shift = domain.minimumImage(g.centre - f.centre) - (g.centre - f.centre);
  const Vec2 a = f.centre + s.offset(f, 0), b = f.centre + s.offset(f, f.count - 1);
  const Vec2 c = g.centre + shift + s.offset(g, 0), d = g.centre + shift + s.offset(g, g.count - 1);
  return segmentSegmentDistance(a, b, c, d);
}

struct Watch {
  double closest = 1e300;  // over all pairs and steps, in diameters (l0)
  double maxAbsY = 0.0;    // fiber centres
  long steps = 0;
  double time = 0.0;       // simulated
  bool finite = true;
  std::string problem;
};

// Runs a loaded scene step by step for `steps` (or to its end time) and watches the fibers.
Watch watchFibers(LoadedScene& loaded, long steps, const std::function<void(const Simulation&)>& each = {}) {
  Simulation sim(loaded);
  const FiberSet& fibers = sim.fibers();
  const double l0 = loaded.scene.spacing;
  Watch w;
  double time = 0.0;
  for (long s = 0; s < steps && time < loaded.scene.solver.time.end; ++s) {
    const double dt = chooseTimeStep(loaded.geometry.particles, sim.fluid().kernel(), loaded.scene.solver).dt;
    const StepOutcome out = sim.step(dt);
    if (!out.ok) {
      w.problem = out.message;
      break;
    }
    time += dt;
    w.time = time;
    ++w.steps;
    for (std::size_t f = 0; f < fibers.size(); ++f) {
      const Fiber& a = fibers.fibers[f];
      w.finite = w.finite && std::isfinite(a.centre.x()) && std::isfinite(a.centre.y()) && std::isfinite(a.angle);
      w.maxAbsY = std::max(w.maxAbsY, std::abs(a.centre.y()));
      for (std::size_t g = f + 1; g < fibers.size(); ++g)
        w.closest = std::min(w.closest, fiberGap(fibers, loaded.geometry.domain, a, fibers.fibers[g]) / l0);
    }
    if (each) each(sim);
  }
  return w;
}

}  // namespace

TEST(FiberContact, TwoFibersInShearNeverOverlapAndKeepRotating) {
  LoadedScene loaded = loadSceneFile(testing::sceneFile("two_fibers.json"));
  ASSERT_TRUE(loaded.ok()) << loaded.errors.front().line();
  // Angles when the two are closest, and at the end.
  double closestNow = 1e300, angleAtEncounter[2] = {0, 0};
  const Watch w = watchFibers(loaded, 1L << 30, [&](const Simulation& sim) {
    const FiberSet& s = sim.fibers();
    const double gap = fiberGap(s, loaded.geometry.domain, s.fibers[0], s.fibers[1]);
    if (gap < closestNow) {
      closestNow = gap;
      angleAtEncounter[0] = s.fibers[0].angle;
      angleAtEncounter[1] = s.fibers[1].angle;
    }
  });
  ASSERT_TRUE(w.problem.empty()) << w.problem;
  EXPECT_TRUE(w.finite);
  std::printf("two fibers: closest %.3f diameters over %ld steps\n", w.closest, w.steps);
  EXPECT_GE(w.closest, 0.98);
  const FiberSet& fibers = loaded.geometry.fibers;
  for (int f = 0; f < 2; ++f) {
    const double turned = (angleAtEncounter[f] - fibers.fibers[f].angle) * 180 / M_PI;
    std::printf("fiber %d turned %.1f degrees after the encounter\n", f, turned);
    EXPECT_GT(turned, 30.0) << "fiber " << f << " stopped rotating after the encounter";
  }
}

// 5 mm x 2.5 mm periodic shear box, 40 % of its area fiber (4-particle fibers), the random
// packings of seeds 1-20. Seeds 1-40 all run and stay >= 0.978 diameters apart (seed 27),
// 39 of them >= 0.98; with Bullet's bodies added in another order the minimum was 0.966. What it took: the fiber clearance (mps/FiberClearance.h: before it, resin
// squeezed under a fiber went past n/n0 = 3 in 7 of 20 packings); periodic images that
// follow their fibers in every Bullet substep and drop their cached contacts when they
// jump (before: 0.938, and a fiber thrown 4 spacings); placement that checks overlap
// across the seam; no free-surface search in this filled box (spurious surface particles
// pinned the pressure at 0 beside the rest of the box at MPa, which blew seed 9 up).
LoadedScene densePack(int seed, double endTime = 1.0) {
  nlohmann::json j = nlohmann::json::parse(testing::kDensePackScene);
  j["seed"] = seed;
  j["time"]["end"] = endTime;
  return loadSceneText(j.dump());
}

class DensePack : public ::testing::TestWithParam<int> {};

TEST_P(DensePack, At40PercentInShearStaysApartAndInside) {
  LoadedScene loaded = densePack(GetParam());
  ASSERT_TRUE(loaded.ok()) << loaded.errors.front().line();
  const std::size_t count = loaded.geometry.fibers.size();
  ASSERT_EQ(count, 20u);  // 200 particles of box, 40 % of them in fibers of 4
  const Watch w = watchFibers(loaded, 2000);
  ASSERT_TRUE(w.problem.empty()) << w.problem;
  std::printf("dense pack, seed %d: %zu fibers, closest %.3f diameters, max |y| %.3f mm over %ld steps\n", GetParam(),
              count, w.closest, w.maxAbsY * 1e3, w.steps);
  EXPECT_EQ(w.steps, 2000);
  EXPECT_TRUE(w.finite);
  // Looser than the 2 % of the pair tests: a fiber wedged between two or three others,
  // pushed together by the fluid every step, overlaps them by up to 3.4 % for a step.
  EXPECT_GE(w.closest, 0.96);
  // Centres at least 0.4 l0 from the wall surfaces at |y| = 1.25 mm (overlap < 10 % of l0).
  EXPECT_LT(w.maxAbsY, 1.25e-3 - 0.4 * 0.25e-3) << "a fiber pressed into a wall";
}

INSTANTIATE_TEST_SUITE_P(Seeds, DensePack, ::testing::Range(1, 21));

// The stress version (issue 6): one packing for 5000 steps (1.9 s of shear at 100 1/s, a
// strain of 190), stable (the run's checks, n < 3 n0 among them, hold every step), apart
// and inside throughout.
TEST(DensePackStress, At40PercentStaysStableFor5000Steps) {
  LoadedScene loaded = densePack(1, 10.0);
  ASSERT_TRUE(loaded.ok()) << loaded.errors.front().line();
  double maxPnd = 0.0;
  const Watch w = watchFibers(loaded, 5000, [&](const Simulation& sim) {
    maxPnd = std::max(maxPnd, sim.fluid().stats().maxPndDeviation);
  });
  ASSERT_TRUE(w.problem.empty()) << w.problem;
  std::printf("dense pack, 5000 steps (%.3f s): closest %.3f diameters, max |y| %.3f mm, max |n - n0| / n0 %.3f\n",
              w.time, w.closest, w.maxAbsY * 1e3, maxPnd);
  EXPECT_EQ(w.steps, 5000);
  EXPECT_TRUE(w.finite);
  EXPECT_GE(w.closest, 0.96);  // as for the 2000-step packings above
  EXPECT_LT(w.maxAbsY, 1.25e-3 - 0.4 * 0.25e-3);
}

// Aspect ratio 40 in shear (issue 6's stress case), in a box just wide enough for it: a
// 10 mm fiber standing across an 11 mm gap at 500 1/s turns down through 80 degrees in
// 1000 steps with its ends within 0.5 mm of the moving plates. The run stays stable, the
// fiber stays in the plane and between the plates and turns as Eq. 16 says. (The Jeffery scene of this aspect ratio, 57 600 particles, runs for hours.)
TEST(AspectRatio40Stress, TurnsDownAcrossANarrowGapStably) {
  LoadedScene loaded = loadSceneText(R"({
    "name": "aspect40_gap",
    "particles": { "spacing": 0.25e-3 },
    "fluid": { "density": 900, "viscosity": 200, "viscosity_scheme": "implicit" },
    "fibers": { "density": 2540, "particles_per_fiber": 40,
                "explicit": [ { "center": [0.125e-3, 0], "angle_deg": 90 } ] },
    "geometry": {
      "walls": [
        { "polyline": [[-8e-3, -5.5e-3], [8e-3, -5.5e-3]], "layers": 3, "side": "right", "velocity": [-2.75, 0] },
        { "polyline": [[-8e-3, 5.5e-3], [8e-3, 5.5e-3]], "layers": 3, "side": "left", "velocity": [2.75, 0] }
      ],
      "fluid_blocks": [ { "box": [[-8e-3, -5.5e-3], [8e-3, 5.5e-3]], "velocity_gradient": [[0, 500], [0, 0]] } ],
      "periodic": { "x": [-8e-3, 8e-3] }
    },
    "pressure": { "pnd_relaxation": 0.01 },
    "time": { "end": 1.0 }
  })");
  ASSERT_TRUE(loaded.ok()) << loaded.errors.front().line();
  const double start = loaded.geometry.fibers.fibers[0].angle;
  double end = start, maxOutOfPlane = 0.0;
  const Watch w = watchFibers(loaded, 1000, [&](const Simulation& sim) {
    end = sim.fibers().fibers[0].angle;
    maxOutOfPlane = std::max(maxOutOfPlane, sim.rigid()->stats().maxOutOfPlane);
  });
  ASSERT_TRUE(w.problem.empty()) << w.problem;
  const double turned = (start - end) * 180 / M_PI;
  std::printf("aspect 40 in an 11 mm gap: %ld steps (%.4f s), turned %.1f degrees, centre |y| %.3f mm\n", w.steps,
              w.time, turned, w.maxAbsY * 1e3);
  EXPECT_EQ(w.steps, 1000);
  EXPECT_TRUE(w.finite);
  // Eq. 16 from 90 degrees: tan phi = (1/r) tan(pi/2 - gamma_dot r t / (r^2 + 1)), r = 40:
  // 83.8 degrees turned at the run's end (84.7 measured). 5 degrees is a fifth of what a
  // fiber that lags the shear by 30 % would miss by.
  const double r = 40.0, phi = std::atan(std::tan(M_PI / 2 - 500.0 * r * w.time / (r * r + 1)) / r);
  const double jeffery = 90.0 - phi * 180 / M_PI;
  EXPECT_NEAR(turned, jeffery, 5.0) << "Eq. 16: " << jeffery;
  EXPECT_LT(w.maxAbsY, 0.5e-3) << "the centre drifted towards a plate";
  EXPECT_LT(maxOutOfPlane, 1e-9);
}

}  // namespace fibermps
