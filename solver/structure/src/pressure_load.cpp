#include "valvesph/structure/pressure_load.hpp"

#include "valvesph/solver/parallel.hpp"
#include "valvesph/structure/tlsph_deformation.hpp"

namespace vsph::structure {

void add_pressure_load(SolidBody& body, double dp) {
  if (dp == 0.0) return;
  const long n = long(body.size());
  solver::parallel_for(0, size_t(n), [&](size_t i) {
    if (!body.loaded[i]) return;
    // Nanson: n da = J F^-T N dA; traction -dp n on the loaded face
    body.force[i] -= dp * body.area0[i] * (cofactor(body.F[i]) * body.normal0[i]);
  });
}

}  // namespace vsph::structure
