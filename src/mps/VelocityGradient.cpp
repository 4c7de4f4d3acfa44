#include "mps/VelocityGradient.h"

#include <cmath>

namespace fibermps {

int velocityGradients(const Neighbourhood& nb, const ParticleSet& particles, const std::vector<std::uint8_t>& which,
                      std::vector<Mat2>& out) {
  const int n = static_cast<int>(particles.size());
  out.assign(n, Mat2::Zero());
  const auto counts = [&](int j) { return particles.wallSlip[j] == 0; };
  int plain = 0;
#pragma omp parallel for schedule(static) reduction(+ : plain)
  for (int i = 0; i < n; ++i) {
    if (!which[i]) continue;
    Mat2 du = Mat2::Zero(), moment = Mat2::Zero();
    forEachNeighbour(nb, i, counts, [&](int j, const Vec2& r, double r2, double w) {
      const double s = w / r2;
      du.noalias() += s * (particles.velocity[j] - particles.velocity[i]) * r.transpose();
      moment.noalias() += s * r * r.transpose();
    });
    const double trace = moment.trace();
    if (moment.determinant() > 1e-6 * trace * trace) {
      out[i] = du * moment.inverse();
    } else {
      out[i] = (Kernel::dim / nb.kernel.n0) * du;
      ++plain;
    }
  }
  return plain;
}

}  // namespace fibermps
