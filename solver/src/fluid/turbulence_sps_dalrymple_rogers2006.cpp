#include "valvesph/solver/fluid/turbulence_sps_dalrymple_rogers2006.hpp"

#include <cmath>
#include <vector>

#include "valvesph/solver/neighbour_list.hpp"
#include "valvesph/solver/parallel.hpp"

namespace vsph::solver::fluid {

void velocity_gradient(const CellGrid& grid, const WendlandC2& k, const SoaPositions& pos,
                       const double* vel, const double* mass, const double* rho, size_t begin,
                       size_t end, BodyMask mask, double* G) {
  parallel_for(
      begin, end,
      [&](size_t i) {
        double g[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
        const double* vi = vel + 3 * i;
        NeighbourList<double>& nl = thread_neighbour_list<double>();
        const double xi[3] = {pos.x[i], pos.y[i], pos.z[i]};
        gather_at(grid, pos, mask, xi, static_cast<uint32_t>(i), nl);
        // grad_i W_ij V_j first, in a loop without dependences (vectorised), then the sums.
        static thread_local std::vector<double> gw;
        if (gw.size() < 3 * nl.n) gw.resize(3 * nl.n);
        double *gx = gw.data(), *gy = gx + nl.n, *gz = gy + nl.n;
        const WendlandC2 kr = k;  // a local: the stores below cannot alias it
        const uint32_t* J = nl.j.data();
        const double *X = nl.dx.data(), *Y = nl.dy.data(), *Z = nl.dz.data(), *R2 = nl.r2.data();
#pragma GCC ivdep  // the stores do not alias the loads (separate arrays)
        for (size_t n = 0; n < nl.n; ++n) {
          const uint32_t j = J[n];
          const double f = kr.grad_factor(std::sqrt(R2[n])) * mass[j] / rho[j];
          gx[n] = f * X[n], gy[n] = f * Y[n], gz[n] = f * Z[n];
        }
        for (size_t n = 0; n < nl.n; ++n) {
          const size_t j = nl.j[n];
          const double gwn[3] = {gx[n], gy[n], gz[n]};
          for (int a = 0; a < 3; ++a) {
            const double du = vel[3 * j + a] - vi[a];
            for (int b = 0; b < 3; ++b) g[3 * a + b] += du * gwn[b];
          }
        }
        for (int q = 0; q < 9; ++q) G[9 * i + q] = g[q];
      },
      kParallelMinNeighbourLoop);
}

}  // namespace vsph::solver::fluid
