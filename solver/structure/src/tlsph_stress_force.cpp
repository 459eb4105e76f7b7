#include "valvesph/structure/tlsph_stress_force.hpp"

#include "valvesph/solver/parallel.hpp"

namespace vsph::structure {

void add_stress_force(SolidBody& body) {
  const long n = long(body.size());
  solver::parallel_for(0, size_t(n), [&](size_t i) {
    Vec3 f = Vec3::Zero();
    for (int32_t k = body.offset[i]; k < body.offset[i + 1]; ++k) {
      const RefPair& p = body.pairs[k];
      // Mitral SPH paper eq. (2): rho0 a_i = sum_j V_j (P_i g_ij - P_j g_ji) (stress part)
      f += body.volume[p.j] * (body.P[i] * p.g_ij - body.P[p.j] * p.g_ji);
    }
    body.force[i] += body.volume[i] * f;
  });
}

}  // namespace vsph::structure
