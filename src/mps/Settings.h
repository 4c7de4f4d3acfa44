#pragma once
// Numerical settings of the fluid step, with the defaults a scene gets when it says
// nothing (scenes/README.md documents each one).
#include <string>

#include "core/FiberSet.h"
#include "core/ParticleSet.h"
#include "core/Vec2.h"
#include "mps/InflowEmitter.h"
#include "mps/SolverChoices.h"
#include "mps/WallMotion.h"

namespace fibermps {

struct FluidSettings {
  double density = 1000.0;   // kg/m^3
  double viscosity = 1e-3;   // dynamic, Pa s
  ViscosityScheme viscosityScheme = ViscosityScheme::Auto;
  ViscousTerm viscousTerm = ViscousTerm::Laplacian;  // implicit steps
  LinearSolverKind viscositySolver = LinearSolverKind::Auto;  // implicit steps
  // Implicit steps: Uzawa updates of the Stokes pressure per step, and their relaxation
  // (see StokesPressure.h). 0 iterations: the plain implicit predictor.
  int stokesIterations = 0;
  double stokesRelaxation = 0.8;
  // Relative residual of the viscous solves before a step's last one, for the iterative
  // solvers (the last one takes pressure.tolerance; see StokesPressure.h).
  double stokesTolerance = 1e-6;
  // Particle shifting (mps/ParticleShifting.h): A of D = A re |u| dt, 0 off; and the
  // largest shift in one step, in l0.
  double shifting = 0.0;
  double shiftingCap = 0.1;
  double kinematicViscosity() const { return viscosity / density; }
};

enum class PressureSource { Mixed, NumberDensity };

struct PressureSettings {
  LinearSolverKind solver = LinearSolverKind::Auto;
  PressureGradient gradient = PressureGradient::Minimum;
  SurfacePressure surface = SurfacePressure::AtParticles;
  double tolerance = 1e-8;          // relative residual of the iterative solvers (cg, amg), both systems
  int maxIterations = 2000;
  double freeSurfaceBeta = 0.97;    // surface if n < beta n0 ...
  double surfaceNeighbourRatio = 0.85;  // ... and fewer than this times N0 neighbours
  double surfaceAsymmetry = 0.0;    // ... and (when > 0) its neighbours' centre this many l0 away (Khayyer et al. 2009: 0.2),
  double surfaceBetaDepleted = 0.8; // unless n < this x n0 (too depleted to carry pressure)
  double compressibility = 1e-9;    // 1/Pa, Tanaka & Masunaga (2010)
  PressureSource source = PressureSource::Mixed;
  double pndRelaxation = 0.05;      // gamma: weight of the number-density term
  bool clampNegative = true;
  // A pressure correction never moves a particle further than this many l0 in one step (0:
  // no limit). The time step keeps the flow's own displacement below courant * l0; a larger
  // correction is a Poisson solution gone local (a depleted particle beside resin at MPa),
  // and applying it throws the particle through its neighbours or into a wall.
  double maxCorrection = 0.2;
};

struct CollisionSettings {
  // Pairs closer than this times l0 ... (0.5 is Koshizuka's value; at 0.5 the dam break
  // collapsed particle pairs, at 0.8 it ran clean, see scenes/README.md)
  double distanceRatio = 0.8;
  double restitution = 0.2;    // ... lose their approach velocity down to this fraction
};

struct TimeSettings {
  double end = 0.0;
  double courant = 0.2;
  double dtMax = 1e-3;
  double dtMin = 1e-10;
  double diffusionNumber = 0.2;  // explicit viscosity: dt <= this * l0^2 / nu
};

struct StabilitySettings {
  double maxPndRatio = 2.0;  // n / n0 beyond this is treated as a blow-up
  // Resin particles that leave the domain are removed; more than this share of all the
  // resin there has been (present plus removed) gone ends the run as unstable.
  double maxLostShare = 0.05;
};

struct SolverSettings {
  FluidSettings fluid;
  PressureSettings pressure;
  CollisionSettings collision;
  TimeSettings time;
  StabilitySettings stability;
  InflowSettings inflow;
  std::vector<ReciprocatingWall> reciprocatingWalls;  // walls with a stroke
  Vec2 gravity = Vec2::Zero();
  double fiberDensity = FiberMaterial{}.density;  // kg/m^3, of the particles of ParticleKind::Fiber
  // Density of a movable particle of this kind.
  double densityOf(ParticleKind kind) const {
    return kind == ParticleKind::Fiber ? fiberDensity : fluid.density;
  }
};

}  // namespace fibermps
