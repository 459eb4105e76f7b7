#include "valvesph/structure/tlsph_stress_force.hpp"

namespace vsph::structure {

void add_stress_force(SolidBody& body) {
  const long n = long(body.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    Vec3 f = Vec3::Zero();
    for (int32_t k = body.offset[i]; k < body.offset[i + 1]; ++k) {
      const RefPair& p = body.pairs[k];
      // Mitral SPH paper eq. (2): rho0 a_i = sum_j V_j (P_i g_ij - P_j g_ji) (stress part)
      f += body.volume[p.j] * (body.P[i] * p.g_ij - body.P[p.j] * p.g_ji);
    }
    body.force[i] += body.volume[i] * f;
  }
}

}  // namespace vsph::structure
