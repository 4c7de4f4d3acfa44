#include "mps/Operators.h"

namespace fibermps {

void numberDensity(const Neighbourhood& nb, std::vector<double>& pnd, std::vector<int>& count) {
  const int n = static_cast<int>(nb.position.size());
  pnd.assign(n, 0.0);
  count.assign(n, 0);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    double sum = 0.0;
    int c = 0;
    forEachNeighbour(nb, i, AllNeighbours{}, [&](int, const Vec2&, double, double w) {
      sum += w;
      ++c;
    });
    pnd[i] = sum;
    count[i] = c;
  }
}

}  // namespace fibermps
