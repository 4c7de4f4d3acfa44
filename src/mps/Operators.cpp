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

void numberDensity(const Neighbourhood& wide, std::vector<double>& pnd, std::vector<int>& count,
                   NeighbourList& support, RowBuffers<int>& buffers) {
  const int n = static_cast<int>(wide.position.size());
  pnd.resize(n);
  count.resize(n);
  support.index.clear();
  appendRows(n, buffers, support.index, &support.offset, [&](int i, std::vector<int>& row) {
    const std::size_t first = row.size();
    double sum = 0.0;
    forEachNeighbour(wide, i, AllNeighbours{}, [&](int j, const Vec2&, double, double w) {
      sum += w;
      row.push_back(j);
    });
    pnd[i] = sum;
    count[i] = static_cast<int>(row.size() - first);
  });
}

}  // namespace fibermps
