#include "valvesph/solver/fluid/wall_mdbc.hpp"

#include <cmath>
#include <vector>

#include "valvesph/core/check.hpp"
#include "valvesph/solver/boundary/ghost_extrapolation.hpp"
#include "valvesph/solver/fluid/wall_leak.hpp"
#include "valvesph/solver/parallel.hpp"

namespace vsph::solver::fluid {

BodyMask mdbc_walls(const ParticleStore& st, BodyMask boundary) {
  const BodyMask with_normals = leak_check_walls(st);
  BodyMask m = 0;
  for (size_t b = 0; b < st.bodies().size(); ++b) {
    const BodyMask bit = body_bit(static_cast<int>(b));
    const BodyRange& br = st.body(static_cast<int>(b));
    if (!(boundary & bit) || br.kind != "boundary") continue;
    VSPH_CHECK(with_normals & bit, "solver.fluid.wall_boundary mdbc: body "
                                       << br.name
                                       << " (boundary) carries no 'normal' and 'layer' fields");
    m |= bit;
  }
  return m;
}

void mdbc_ghost_node(const double* x, const double* n, int layer, double dp, double* xg) {
  // The lumen surface lies (layer + 1/2) dp out along n (docs/contracts.md): mirror through it.
  const double d = 2.0 * (layer + 0.5) * dp;
  for (int a = 0; a < 3; ++a) xg[a] = x[a] - d * n[a];
}

MdbcStats mdbc_wall_density(System& s, BodyMask fluid, BodyMask walls, double rho0) {
  ParticleStore& st = s.store;
  const double* x = st.real("position");
  const double* m = st.real("mass");
  const double* normal = st.real("normal");
  const int32_t* layer = st.ints("layer");
  double* rho = st.real("density");
  SoaPositions xs;  // for the fits' vectorised neighbour search
  xs.assign(x, st.size());
  std::vector<signed char> order(st.size(), -1);
  for (size_t b = 0; b < st.bodies().size(); ++b) {
    if (!(walls & body_bit(static_cast<int>(b)))) continue;
    const BodyRange& br = st.body(static_cast<int>(b));
    parallel_for(
        br.begin, br.end,
        [&](size_t i) {
          double xg[3], xq[3];
          mdbc_ghost_node(x + 3 * i, normal + 3 * i, layer[i], s.spacing, xg);
          // The grid is searched at the ghost node wrapped into the periodic box; the
          // extrapolation uses the unwrapped node (x_w - x_g = 2 (layer + 1/2) dp n).
          for (int a = 0; a < 3; ++a) {
            xq[a] = xg[a];
            if (s.domain.periodic[a]) {
              const double L = s.domain.length(a);
              xq[a] -= L * std::floor((xq[a] - s.domain.lo[a]) / L);
            }
          }
          double value = rho0, grad[3] = {0, 0, 0};
          // Density and gradient at the ghost node from the fluid only (first-order consistent
          // fit, Liu & Liu 2006; Shepard average where the system is ill-conditioned).
          const boundary::FitResult fit =
              boundary::fit_linear(s.grid, s.kernel, xs, m, rho, fluid, xq, rho, 1, &value, grad);
          order[i] = static_cast<signed char>(fit.order);
          if (fit.order < 0) {
            rho[i] = rho0;  // no fluid near: the wall rests at the reference density
            return;
          }
          // English et al. 2022 (DualSPHysics wiki eq. 42): rho_b = rho_g + (x_b - x_g).grad rho_g
          boundary::extrapolate(xg, x + 3 * i, 1, &value, grad, rho + i);
        },
        kParallelMinNeighbourLoop);
  }
  MdbcStats stats;
  for (size_t b = 0; b < st.bodies().size(); ++b) {
    if (!(walls & body_bit(static_cast<int>(b)))) continue;
    const BodyRange& br = st.body(static_cast<int>(b));
    for (size_t i = br.begin; i < br.end; ++i)
      (order[i] == 1 ? stats.linear : order[i] == 0 ? stats.shepard : stats.dry)++;
  }
  return stats;
}

}  // namespace vsph::solver::fluid
