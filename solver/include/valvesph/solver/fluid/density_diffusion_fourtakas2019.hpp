// Density diffusion with the hydrostatic part removed (Fourtakas et al. 2019, Comput. Fluids 190):
// D_i = 2 delta h c0 sum_j (rho_ji^T - rho_ji^H) (x_ji . grad_i W_ij) / r^2 V_j,
// rho_ji^H = rho0 [(1 + rho0 g.x_ji / B)^(1/gamma) - 1] (the hydrostatic density difference).
// With dh = 0 it is the delta-SPH term of Molteni & Colagrossi 2009 (Comput. Phys. Commun. 180).
#pragma once

namespace vsph::solver::fluid {

struct DensityDiffusionFourtakas2019 {
  template <class T>
  static T pair(T k2dhc0, T rho_i, T rho_j, T dh, T F, T V_j) {
    return -k2dhc0 * ((rho_j - rho_i) - dh) * F * V_j;
  }
};

}  // namespace vsph::solver::fluid
