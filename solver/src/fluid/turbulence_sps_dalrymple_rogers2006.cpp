#include "valvesph/solver/fluid/turbulence_sps_dalrymple_rogers2006.hpp"

#include "valvesph/solver/parallel.hpp"

namespace vsph::solver::fluid {

void velocity_gradient(const CellGrid& grid, const WendlandC2& k, const double* pos,
                       const double* vel, const double* mass, const double* rho, size_t begin,
                       size_t end, BodyMask mask, double* G) {
  parallel_for(begin, end, [&](size_t i) {
    double g[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    const double* vi = vel + 3 * i;
    grid.for_each_neighbour(pos + 3 * i, pos, mask, i,
                            [&](size_t j, double dx, double dy, double dz, double r2) {
                              double f = k.grad_factor(std::sqrt(r2)) * mass[j] / rho[j];
                              double gw[3] = {f * dx, f * dy, f * dz};
                              for (int a = 0; a < 3; ++a) {
                                double du = vel[3 * j + a] - vi[a];
                                for (int b = 0; b < 3; ++b) g[3 * a + b] += du * gw[b];
                              }
                            });
    for (int q = 0; q < 9; ++q) G[9 * i + q] = g[q];
  });
}

}  // namespace vsph::solver::fluid
