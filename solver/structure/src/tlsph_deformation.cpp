#include "valvesph/structure/tlsph_deformation.hpp"

#include "valvesph/core/check.hpp"

namespace vsph::structure {

void update_deformation(SolidBody& body, const NeoHookean& material) {
  const long n = long(body.size());
  long bad = -1;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    Mat3 F = Mat3::Zero();
    for (int32_t k = body.offset[i]; k < body.offset[i + 1]; ++k) {
      const RefPair& p = body.pairs[k];
      // Mitral SPH paper eq. (3): F_i = sum_j V_j x_ij (x) grad~W_ij (corrected gradient)
      F += body.volume[p.j] * (body.x[p.j] + p.shift - body.x[i]) * p.g_ij.transpose();
    }
    const double J = F.determinant();
    body.F[i] = F;
    if (!(J > 0.0)) {
#pragma omp critical
      bad = i;
      continue;
    }
    body.cofactor[i] = J * F.inverse().transpose();
    body.P[i] = material.first_piola(F);
  }
  VSPH_CHECK(bad < 0, "TL-SPH: particle "
                          << bad << " inverted (det F = " << body.F[std::max(bad, 0L)].determinant()
                          << "); reduce the time step or the load");
}

}  // namespace vsph::structure
