#include "mps/FiberAmbientFlow.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace fibermps {
namespace {

// The sums of one fiber's fit, positions relative to its centre.
struct Moments {
  double w = 0.0;  // the number of points
  Vec2 x = Vec2::Zero(), u = Vec2::Zero();
  Mat2 xx = Mat2::Zero(), ux = Mat2::Zero();

  void add(const Vec2& position, const Vec2& velocity) {
    w += 1.0;
    x += position;
    u += velocity;
    xx.noalias() += position * position.transpose();
    ux.noalias() += velocity * position.transpose();
  }
  // L of the fit; false when the points do not span the plane.
  bool gradient(Mat2& L) const {
    if (!(w > 0.0)) return false;
    const Vec2 xm = x / w, um = u / w;
    const Mat2 spread = xx / w - xm * xm.transpose();
    const double trace = spread.trace();
    if (!(spread.determinant() > 1e-6 * trace * trace)) return false;
    L = (ux / w - um * xm.transpose()) * spread.inverse();
    return true;
  }
};

struct FitPoint {
  Vec2 position, velocity;  // relative to the fiber's centre
};

// The two-shell fit of FiberAmbientFlow.h: the points split at their mean squared distance
// from the centre, each shell fitted alone, and the fits extrapolated to 1 / <rho^2> = 0.
// One fit over all points where a shell does not span the plane.
bool extrapolatedGradient(const std::vector<FitPoint>& points, Mat2& L) {
  Moments all;
  double meanSquare = 0.0;
  for (const FitPoint& p : points) {
    all.add(p.position, p.velocity);
    meanSquare += p.position.squaredNorm();
  }
  if (!all.gradient(L)) return false;
  meanSquare /= static_cast<double>(points.size());
  Moments shell[2];
  double squares[2] = {0.0, 0.0};
  for (const FitPoint& p : points) {
    const double r2 = p.position.squaredNorm();
    const int k = r2 < meanSquare ? 0 : 1;
    shell[k].add(p.position, p.velocity);
    squares[k] += r2;
  }
  Mat2 inner, outer;
  if (!shell[0].gradient(inner) || !shell[1].gradient(outer)) return true;
  const double r2Inner = squares[0] / shell[0].w, r2Outer = squares[1] / shell[1].w;
  L = (r2Outer * outer - r2Inner * inner) / (r2Outer - r2Inner);
  return true;
}

// Distance from p to the segment [a, b].
double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

}  // namespace

int fiberAmbientFlow(const Neighbourhood& nb, const ParticleSet& particles, const FiberSet& fibers,
                     std::vector<AmbientFlow>& out) {
  const int n = static_cast<int>(particles.size());
  const int count = static_cast<int>(fibers.size());
  // Each fiber's particles, in particle order.
  std::vector<int> start(count + 1, 0), members;
  for (int i = 0; i < n; ++i)
    if (particles.fiberId[i] >= 0 && particles.fiberId[i] < count) ++start[particles.fiberId[i] + 1];
  for (int f = 0; f < count; ++f) start[f + 1] += start[f];
  members.resize(start[count]);
  std::vector<int> next(start.begin(), start.end() - 1);
  for (int i = 0; i < n; ++i)
    if (particles.fiberId[i] >= 0 && particles.fiberId[i] < count) members[next[particles.fiberId[i]]++] = i;

  const double l0 = nb.kernel.l0, inner = kFitInner * l0;
  out.assign(count, AmbientFlow{});
  int unfitted = 0;
#pragma omp parallel reduction(+ : unfitted)
  {
    std::vector<int> queue;
    std::vector<FitPoint> points;
    std::vector<int> seen(n, -1);  // the fiber that last visited a particle (this thread's)
#pragma omp for schedule(dynamic, 4)
    for (int f = 0; f < count; ++f) {
      if (start[f] == start[f + 1]) {
        ++unfitted;
        continue;
      }
      const Fiber& fiber = fibers.fibers[f];
      // The axis at the particles' provisional positions, relative to the centre at r^k.
      const Vec2 a = nb.domain.minimumImage(particles.position[members[start[f]]] - fiber.centre);
      const Vec2 b = nb.domain.minimumImage(particles.position[members[start[f + 1] - 1]] - fiber.centre);
      const double axis = double(start[f + 1] - start[f] - 1);  // (N - 1) l0, end centre to end centre
      const double radius = std::max(kFitRadius, kFitRadiusPerAxis * axis) * l0;
      points.clear();
      // A flood fill over the neighbour list from the fiber's particles, through the
      // particles within the fit radius of its axis; the movable ones beyond kFitInner
      // (other than the fiber's own) enter the fit.
      queue.assign(members.begin() + start[f], members.begin() + start[f + 1]);
      for (int i : queue) seen[i] = f;
      for (std::size_t head = 0; head < queue.size(); ++head) {
        const int i = queue[head];
        for (int p = nb.list.begin(i); p < nb.list.end(i); ++p) {
          const int k = nb.list.index[p];
          if (seen[k] == f) continue;
          seen[k] = f;
          const Vec2 x = nb.domain.minimumImage(particles.position[k] - fiber.centre);
          const double d = distanceToSegment(x, a, b);
          if (d >= radius) continue;
          queue.push_back(k);
          if (isMovable(particles.kind[k]) && particles.fiberId[k] != f && d >= inner)
            points.push_back({x, particles.velocity[k]});
        }
      }
      out[f].fitted = extrapolatedGradient(points, out[f].gradient);
      if (!out[f].fitted) ++unfitted;
    }
  }
  return unfitted;
}

}  // namespace fibermps
