#pragma once
// The pressure Poisson equation of the semi-implicit step, as a symmetric positive-
// definite sparse system A p = b over the unknown pressures:
//   -<lap P>_i + (alpha rho / dt^2) P_i = source_i
// Unknowns are fluid, fiber and wall-layer particles not on the free surface; free-
// surface particles are Dirichlet P = 0; dummy walls, and wall-layer particles with no
// movable particle near them, are left out of the stencil (a zero-gradient wall). The alpha term (quasi-compressibility, Tanaka & Masunaga 2010)
// keeps A definite even where no Dirichlet particle is reachable.
// Sources: Mixed = -(rho/dt) <div u*> + gamma (rho/dt^2) (n* - n0)/n0 (Tanaka & Masunaga),
//          NumberDensity = (rho/dt^2) (n* - n0)/n0 (Koshizuka 1998).
#include <vector>

#include <Eigen/Sparse>

#include "core/Parallel.h"
#include "core/ParticleSet.h"
#include "linear/LinearSolver.h"
#include "mps/Operators.h"
#include "mps/Settings.h"
#include "linear/SparseAssembly.h"

namespace fibermps {

struct PressureSystem {
  SparseMatrix matrix;
  Eigen::VectorXd rhs;
  Eigen::VectorXd solution;              // initial guess on entry to the solve
  std::vector<int> particleOfUnknown;
  std::vector<int> unknownOfParticle;    // -1 for particles that are not unknowns
  SparseAssemblyBuffers assembly;
  RowBuffers<MatrixEntry> rowBuffers;  // the assembly's per-thread rows
};

inline bool isPressureUnknown(const ParticleSet& p, int i) {
  return p.carriesPressure[i] && !p.freeSurface[i];
}

void assemblePressureSystem(const ParticleSet& particles, const Neighbourhood& nb,
                            const PressureSettings& settings, double density, double dt,
                            PressureSystem& system);

// Writes the solution back: P = solution on unknowns, 0 elsewhere (clamped at 0 if asked).
void scatterPressure(const PressureSystem& system, bool clampNegative, ParticleSet& particles);

}  // namespace fibermps
