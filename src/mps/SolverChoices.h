#pragma once
// The choices of the fluid step's methods, parsed once from the scene's strings
// (scene/SceneLoader.cpp); nameOf gives the scene's word back for messages and summaries.
#include "linear/SolverKind.h"  // the linear solvers' choice

namespace fibermps {

// Viscosity in the predictor: the paper's explicit scheme, implicit, or explicit only
// when its limit does not shrink dt.
enum class ViscosityScheme { Auto, Explicit, Implicit };
// The viscous term of the implicit predictor: the paper's Laplacian (Eq. 4), or the pair
// term along each pair's direction, 4 w (u_ij . e_ij) e_ij in place of w u_ij, whose
// continuum limit is lap u + 2 grad div u (the same flow where div u = 0) and which leaves
// a free surface free of viscous traction (mps/ViscosityImplicit.h).
enum class ViscousTerm { Laplacian, Stress };
// The pressure gradient of the correction: Koshizuka's minimum-pressure form (the paper's),
// or its consistent part through the correction matrix (exact for a linear pressure on
// any arrangement) with the minimum-pressure repulsion kept (mps/PressureCorrection.h).
enum class PressureGradient { Minimum, Corrected };
// Where the free surface's P = 0 lies: at the surface particles (the paper's), or half a
// spacing outside them, where the resin ends (mps/SurfacePressure.h).
enum class SurfacePressure { AtParticles, Extrapolated };

inline const char* nameOf(ViscosityScheme s) {
  return s == ViscosityScheme::Explicit ? "explicit" : s == ViscosityScheme::Implicit ? "implicit" : "auto";
}
inline const char* nameOf(ViscousTerm t) { return t == ViscousTerm::Stress ? "stress" : "laplacian"; }
inline const char* nameOf(PressureGradient g) { return g == PressureGradient::Corrected ? "corrected" : "minimum"; }
inline const char* nameOf(SurfacePressure s) { return s == SurfacePressure::Extrapolated ? "extrapolated" : "particles"; }

}  // namespace fibermps
