// delta-SPH density diffusion (Molteni & Colagrossi 2009, Comput. Phys. Commun. 180):
// D_i = 2 delta h c0 sum_j (rho_j - rho_i) (x_ji . grad_i W_ij) / r_ij^2 V_j.
#pragma once

namespace vsph::solver::fluid {

struct DensityDiffusionMolteni2009 {
  /// With grad_i W_ij = F x_ij: x_ji . grad_i W_ij / r^2 = -F. `dh` is the hydrostatic part
  /// (unused here, see Fourtakas2019).
  template <class T>
  static T pair(T k2dhc0, T rho_i, T rho_j, T /*dh*/, T F, T V_j) {
    return -k2dhc0 * (rho_j - rho_i) * F * V_j;
  }
};

}  // namespace vsph::solver::fluid
