// The corrected MPS gradient differentiates a linear velocity field exactly (issue 7:
// 1e-10) at interior particles of a shaken lattice, where the plain model is off; and
// the flow quantities read off the gradient.
#include <gtest/gtest.h>

#include <cmath>

#include "core/CellGrid.h"
#include "mps/VelocityGradient.h"

namespace fibermps {
namespace {

struct ShakenLattice {
  ParticleSet particles;
  Domain domain;
  Kernel kernel;
  NeighbourList list;
  std::vector<int> interior;

  ShakenLattice(double l0, const Mat2& G, const Vec2& u0) : kernel(makeKernel(l0, 2.1)) {
    const int n = 16;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double shake = 0.25 * l0 * std::sin(7.0 * i + 3.0 * j);
        const Vec2 p((i + 0.5) * l0 + shake, (j + 0.5) * l0 - 0.6 * shake);
        particles.add(p, ParticleKind::Fluid, u0 + G * p);
        if (i >= 3 && i < n - 3 && j >= 3 && j < n - 3) interior.push_back(j * n + i);
      }
    CellGrid grid;
    grid.build(particles.position, domain, kernel.re);
    grid.findNeighbours(particles.position, domain, kernel.re, list);
  }
  Neighbourhood nb() const { return {particles.position, list, kernel, domain}; }
};

TEST(VelocityGradient, LinearFieldIsDifferentiatedExactlyWithTheCorrection) {
  Mat2 G;
  G << 120.0, -340.0, 75.0, -120.0;
  const ShakenLattice lat(0.25e-3, G, Vec2(0.3, -0.1));
  std::vector<std::uint8_t> all(lat.particles.size(), 1);
  std::vector<Mat2> L;
  const int plain = velocityGradients(lat.nb(), lat.particles, all, L);
  EXPECT_EQ(plain, 0);
  double plainError = 0.0;
  for (int i : lat.interior) {
    EXPECT_LT((L[i] - G).norm(), 1e-10 * G.norm()) << "particle " << i;
    // The plain model on the same particles, to show what the correction is for.
    Mat2 du = Mat2::Zero();
    forEachNeighbour(lat.nb(), i, AllNeighbours{}, [&](int j, const Vec2& r, double r2, double w) {
      du += (w / r2) * (lat.particles.velocity[j] - lat.particles.velocity[i]) * r.transpose();
    });
    plainError = std::max(plainError, ((Kernel::dim / lat.kernel.n0) * du - G).norm() / G.norm());
  }
  EXPECT_GT(plainError, 1e-3);  // without the correction the shaken lattice shows
}

TEST(VelocityGradient, ParticlesNotAskedForGetZero) {
  Mat2 G;
  G << 0.0, 10.0, 0.0, 0.0;
  const ShakenLattice lat(0.25e-3, G, Vec2::Zero());
  std::vector<std::uint8_t> none(lat.particles.size(), 0);
  none[lat.interior.front()] = 1;
  std::vector<Mat2> L;
  velocityGradients(lat.nb(), lat.particles, none, L);
  EXPECT_LT((L[lat.interior.front()] - G).norm(), 1e-10 * G.norm());
  EXPECT_EQ(L[0].norm(), 0.0);
}

TEST(VelocityGradient, ShearRateAndVorticityOfSimpleShear) {
  Mat2 L;
  L << 0.0, 500.0, 0.0, 0.0;  // u = 500 y
  EXPECT_NEAR(shearRate(L), 500.0, 1e-12);
  EXPECT_NEAR(vorticity(L), -500.0, 1e-12);
  Mat2 rotation;
  rotation << 0.0, -3.0, 3.0, 0.0;  // rigid rotation at 3 rad/s: no shear, vorticity 6
  EXPECT_NEAR(shearRate(rotation), 0.0, 1e-12);
  EXPECT_NEAR(vorticity(rotation), 6.0, 1e-12);
}

}  // namespace
}  // namespace fibermps
