#include "valvesph/structure/hourglass_ganzenmueller.hpp"

#include "valvesph/solver/parallel.hpp"

namespace vsph::structure {

void add_hourglass_control(SolidBody& body, double alpha, double youngs_modulus) {
  if (alpha <= 0.0) return;
  const long n = long(body.size());
  solver::parallel_for(0, size_t(n), [&](size_t i) {
    Vec3 f = Vec3::Zero();
    for (int32_t k = body.offset[i]; k < body.offset[i + 1]; ++k) {
      const RefPair& p = body.pairs[k];
      const Vec3 xij = body.x[p.j] + p.shift - body.x[i];
      const double r = xij.norm();
      if (r <= 0.0) continue;
      const Vec3 e = xij / r;
      // Ganzenmueller (2015) eq. for the hourglass error of both particles along x_ij
      const double di = (body.F[i] * p.X - xij).dot(e);
      const double dj = (body.F[p.j] * p.X - xij).dot(e);
      f -=
          0.5 * alpha * body.volume[p.j] * p.w * youngs_modulus * (di + dj) / p.X.squaredNorm() * e;
    }
    body.force[i] += body.volume[i] * f;
  });
}

}  // namespace vsph::structure
