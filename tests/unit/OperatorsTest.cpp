// MPS operators on a perfect lattice: the gradient of a linear field and the Laplacian
// of a quadratic field are exact there (n0 and lambda come from the same lattice).
#include <gtest/gtest.h>

#include <cmath>

#include "core/CellGrid.h"
#include "mps/Operators.h"

namespace fibermps {
namespace {

struct Lattice {
  std::vector<Vec2> position;
  Domain domain;
  Kernel kernel;
  NeighbourList list;
  std::vector<int> centre;  // particles with full support

  explicit Lattice(double l0, int n = 15) : kernel(makeKernel(l0, 2.1)) {
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        position.emplace_back((i + 0.5) * l0 + 0.3, (j + 0.5) * l0 - 0.2);
        if (i >= 3 && i < n - 3 && j >= 3 && j < n - 3) centre.push_back(j * n + i);
      }
    CellGrid grid;
    grid.build(position, domain, kernel.re);
    grid.findNeighbours(position, domain, kernel.re, list);
  }
  Neighbourhood nb() const { return {position, list, kernel, domain}; }
};

}  // namespace

TEST(Operators, NumberDensityOfFullSupportIsN0) {
  const Lattice lat(0.25e-3);
  std::vector<double> pnd;
  std::vector<int> count;
  numberDensity(lat.nb(), pnd, count);
  for (int i : lat.centre) {
    EXPECT_NEAR(pnd[i], lat.kernel.n0, 1e-12 * lat.kernel.n0);
    EXPECT_EQ(count[i], lat.kernel.neighbours0);
  }
}

TEST(Operators, GradientOfLinearFieldIsExact) {
  const Lattice lat(0.25e-3);
  const Vec2 a(3.0e4, -1.7e4);
  std::vector<double> phi;
  for (const Vec2& p : lat.position) phi.push_back(5.0 + a.dot(p));
  for (int i : lat.centre) {
    const Vec2 g = gradientAt(lat.nb(), i, phi, phi[i]);
    EXPECT_LT((g - a).norm(), 1e-10 * a.norm()) << "particle " << i;
  }
}

TEST(Operators, LaplacianOfQuadraticFieldIsExact) {
  const Lattice lat(0.5e-3);
  // phi = 2 x^2 - x y + 3 y^2 + x: Laplacian 2*2 + 2*3 = 10.
  std::vector<double> phi;
  for (const Vec2& p : lat.position)
    phi.push_back(2 * p.x() * p.x() - p.x() * p.y() + 3 * p.y() * p.y() + p.x());
  for (int i : lat.centre) EXPECT_NEAR(laplacianAt(lat.nb(), i, phi), 10.0, 1e-6 * 10.0);
}

TEST(Operators, DivergenceOfLinearFieldIsExact) {
  const Lattice lat(0.25e-3);
  // u = (3x + y, 2x - 5y): divergence 3 - 5 = -2.
  std::vector<Vec2> u;
  for (const Vec2& p : lat.position) u.emplace_back(3 * p.x() + p.y(), 2 * p.x() - 5 * p.y());
  for (int i : lat.centre) EXPECT_NEAR(divergenceAt(lat.nb(), i, u), -2.0, 1e-10 * 2.0);
}

TEST(Operators, LaplacianOfVectorFieldActsPerComponent) {
  const Lattice lat(1.0);
  std::vector<Vec2> u;
  for (const Vec2& p : lat.position) u.emplace_back(p.x() * p.x(), -p.y() * p.y());
  for (int i : lat.centre) {
    const Vec2 l = laplacianAt(lat.nb(), i, u);
    EXPECT_NEAR(l.x(), 2.0, 1e-9);
    EXPECT_NEAR(l.y(), -2.0, 1e-9);
  }
}

// Across periodic seams every particle of a doubly periodic lattice has full support.
TEST(Operators, PeriodicSeamsGiveFullSupport) {
  const double l0 = 1e-3;
  Domain domain;
  domain.hi = Vec2(12 * l0, 9 * l0);
  domain.periodic[0] = domain.periodic[1] = true;
  std::vector<Vec2> position;
  for (int j = 0; j < 9; ++j)
    for (int i = 0; i < 12; ++i) position.emplace_back((i + 0.5) * l0, (j + 0.5) * l0);
  const Kernel kernel = makeKernel(l0, 2.1);
  CellGrid grid;
  NeighbourList list;
  grid.build(position, domain, kernel.re);
  grid.findNeighbours(position, domain, kernel.re, list);
  std::vector<double> pnd;
  std::vector<int> count;
  const Neighbourhood nb{position, list, kernel, domain};
  numberDensity(nb, pnd, count);
  // A lattice mode cos(k x) is an eigenfunction of the discrete Laplacian: the ratio
  // found in the middle of the box must hold on the seams too.
  const double k = 2 * M_PI / domain.length(0);
  std::vector<double> phi;
  for (const Vec2& p : position) phi.push_back(std::cos(k * p.x()));
  const int middle = 4 * 12 + 6;
  const double eigenvalue = laplacianAt(nb, middle, phi) / phi[middle];
  EXPECT_NEAR(eigenvalue, -k * k, 0.05 * k * k);  // and close to the continuum's
  for (std::size_t i = 0; i < position.size(); ++i) {
    EXPECT_NEAR(pnd[i], kernel.n0, 1e-12);
    EXPECT_EQ(count[i], 12);
    EXPECT_NEAR(laplacianAt(nb, int(i), phi), eigenvalue * phi[i], 1e-9 * k * k);
  }
}

// The solver searches with a skin and lets the operators at r* visit only the pairs
// within re (numberDensity's support list): they must give the same bits as over the
// whole list, on a shaken lattice across a periodic seam.
TEST(Operators, SupportListGivesTheSameBitsAsTheWholeList) {
  const double l0 = 0.25e-3;
  Domain domain;
  domain.lo = Vec2(0, 0);
  domain.hi = Vec2(12 * l0, 9 * l0);
  domain.periodic[0] = true;
  std::vector<Vec2> position;
  for (int j = 0; j < 9; ++j)
    for (int i = 0; i < 12; ++i) {
      const double shake = 0.3 * l0 * std::sin(7.0 * i + 3.0 * j);
      position.emplace_back((i + 0.5) * l0 + shake, (j + 0.5) * l0 - 0.5 * shake);
    }
  const Kernel kernel = makeKernel(l0, 2.1);
  CellGrid grid;
  NeighbourList wideList, support;
  RowBuffers<int> buffers;
  grid.build(position, domain, kernel.re + l0);
  grid.findNeighbours(position, domain, kernel.re + l0, wideList);
  const Neighbourhood wide{position, wideList, kernel, domain};
  std::vector<double> pndWide, pnd;
  std::vector<int> countWide, count;
  numberDensity(wide, pndWide, countWide);
  numberDensity(wide, pnd, count, support, buffers);
  const Neighbourhood tight{position, support, kernel, domain};
  std::vector<double> phi;
  for (const Vec2& p : position) phi.push_back(std::cos(900.0 * p.x()) + p.y() * 4e3);
  std::size_t skipped = 0;
  for (std::size_t i = 0; i < position.size(); ++i) {
    const int n = static_cast<int>(i);
    EXPECT_EQ(pnd[i], pndWide[i]);
    EXPECT_EQ(count[i], countWide[i]);
    EXPECT_EQ(support.end(n) - support.begin(n), count[i]);
    skipped += wideList.end(n) - wideList.begin(n) - count[i];
    const Vec2 g = gradientAt(tight, n, phi, phi[i]), gWide = gradientAt(wide, n, phi, phi[i]);
    EXPECT_EQ(g.x(), gWide.x());
    EXPECT_EQ(g.y(), gWide.y());
    EXPECT_EQ(laplacianAt(tight, n, phi), laplacianAt(wide, n, phi));
  }
  EXPECT_GT(skipped, position.size());  // the skin did hold pairs to leave out
}

}  // namespace fibermps
