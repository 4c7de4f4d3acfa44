#include "linear/GraphBisection.h"

#include <algorithm>
#include <cmath>

namespace fibermps {
namespace {

// A separator unknown costs the parallel solve about as much as this many unknowns of the
// larger part: it joins the dense Schur complement and the dense ends of both factors.
constexpr double kSeparatorWeight = 4.0;

// Breadth-first search from start over the unknowns not yet stamped with stamp; order
// lists them as visited, level k being order[levelStart[k] .. levelStart[k + 1]).
struct Search {
  std::vector<int> order, levelStart;
};

void search(const SparseMatrix& A, int start, int stamp, std::vector<int>& mark, Search& s) {
  const int* columnStart = A.outerIndexPtr();
  const int* rows = A.innerIndexPtr();
  s.order.clear();
  s.levelStart.clear();
  s.order.push_back(start);
  mark[start] = stamp;
  std::size_t head = 0;
  while (head < s.order.size()) {
    s.levelStart.push_back(static_cast<int>(head));
    for (const std::size_t end = s.order.size(); head < end; ++head) {
      const int c = s.order[head];
      for (int k = columnStart[c]; k < columnStart[c + 1]; ++k)
        if (mark[rows[k]] != stamp) {
          mark[rows[k]] = stamp;
          s.order.push_back(rows[k]);
        }
    }
  }
  s.levelStart.push_back(static_cast<int>(s.order.size()));
}

}  // namespace

int BisectionLimits::separatorLimit(int n) const {
  return std::max(maxSeparator, static_cast<int>(separatorPerRootUnknown * std::sqrt(static_cast<double>(n))));
}

Bisection bisectByLevels(const SparseMatrix& A, const BisectionLimits& limits) {
  Bisection cut;
  const int n = static_cast<int>(A.cols());
  if (n < 3 || !A.isCompressed()) return cut;

  // The components; the largest is the one cut. Its search from an arbitrary unknown ends
  // at a far one, from which the levels are taken.
  std::vector<int> mark(n, -1), component(n, -1);
  std::vector<int> componentSize;
  Search s;
  int largest = -1, far = -1;
  for (int i = 0; i < n; ++i) {
    if (component[i] >= 0) continue;
    const int id = static_cast<int>(componentSize.size());
    search(A, i, id, mark, s);
    for (int u : s.order) component[u] = id;
    componentSize.push_back(static_cast<int>(s.order.size()));
    if (largest < 0 || componentSize[id] > componentSize[largest]) {
      largest = id;
      far = s.order.back();
    }
  }
  search(A, far, n + 1, mark, s);
  const int levels = static_cast<int>(s.levelStart.size()) - 1;
  const int size = componentSize[largest], others = n - size;

  // A part's factor is estimated to cost in proportion to its unknowns, the first part's
  // weighted by limits.firstWeight (a solver measures it on the cuts it made before: the
  // fill per unknown differs between the parts, by up to 2.5 times in the T-bifurcation,
  // and the levels' widths did not predict it).
  const double othersWork = others;
  const int maxSeparator = limits.separatorLimit(n);
  int best = -1;
  double bestCost = 0.0;
  for (int k = 1; k + 1 < levels; ++k) {
    const int before = s.levelStart[k], separator = s.levelStart[k + 1] - before;
    const int after = size - before - separator;
    if (separator > maxSeparator) continue;
    // The other components fill the smaller part first.
    const int larger = std::max({before, after, (before + after + others + 1) / 2});
    if (before + after + others - larger < limits.minShare * n) continue;
    const double workBefore = limits.firstWeight * before, workAfter = after;
    const double cost = std::max({workBefore, workAfter, 0.5 * (workBefore + workAfter + othersWork)}) +
                        kSeparatorWeight * separator;
    if (best < 0 || cost < bestCost) {
      best = k;
      bestCost = cost;
    }
  }
  if (best < 0) return cut;

  cut.side.assign(n, Side::first);
  for (int u = s.levelStart[best]; u < s.levelStart[best + 1]; ++u) cut.side[s.order[u]] = Side::separator;
  for (int u = s.levelStart[best + 1]; u < size; ++u) cut.side[s.order[u]] = Side::second;
  cut.count[0] = s.levelStart[best];
  cut.count[1] = size - s.levelStart[best + 1];
  cut.count[2] = s.levelStart[best + 1] - s.levelStart[best];
  // Other components, largest first, each to the smaller part.
  std::vector<int> byDecreasingSize;
  for (int id = 0; id < static_cast<int>(componentSize.size()); ++id)
    if (id != largest) byDecreasingSize.push_back(id);
  std::sort(byDecreasingSize.begin(), byDecreasingSize.end(),
            [&](int a, int b) { return componentSize[a] != componentSize[b] ? componentSize[a] > componentSize[b] : a < b; });
  std::vector<Side> sideOf(componentSize.size(), Side::first);
  for (int id : byDecreasingSize) {
    sideOf[id] = cut.count[0] <= cut.count[1] ? Side::first : Side::second;
    cut.count[sideOf[id] == Side::first ? 0 : 1] += componentSize[id];
  }
  if (others > 0)
    for (int i = 0; i < n; ++i)
      if (component[i] != largest) cut.side[i] = sideOf[component[i]];
  if (std::min(cut.count[0], cut.count[1]) < limits.minShare * n) return Bisection{};
  return cut;
}

}  // namespace fibermps
