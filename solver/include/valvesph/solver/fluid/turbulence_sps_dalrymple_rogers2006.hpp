// Sub-particle-scale (Smagorinsky) turbulence (Dalrymple & Rogers 2006, Coast. Eng. 53; aortic
// FSI paper eqs. 15-16): tau/rho = 2 nu_t S - (2/3) C_I dl^2 |S|^2 I, nu_t = (C_s dl)^2 |S|,
// |S| = sqrt(2 S:S); momentum du_i/dt += sum_j m_j (tau_i/rho_i^2 + tau_j/rho_j^2) . grad_i W_ij.
#pragma once
#include <cmath>

#include "valvesph/solver/cell_grid.hpp"
#include "valvesph/solver/kernel.hpp"
#include "valvesph/solver/neighbour_list.hpp"

namespace vsph::solver::fluid {

struct TurbulenceSpsDalrympleRogers2006 {
  double cs = 0.12;    // Smagorinsky constant
  double ci = 0.0066;  // isotropic (Yoshizawa) constant
  double dl = 0.0;     // filter width: the particle spacing

  /// tau/rho (6 values xx yy zz xy yz zx) and nu_t from the velocity gradient G (row-major
  /// G_ab = du_a/dx_b).
  void stress(const double* G, double* tau_over_rho, double* nu_t) const {
    double S[6] = {G[0], G[4], G[8], 0.5 * (G[1] + G[3]), 0.5 * (G[5] + G[7]), 0.5 * (G[2] + G[6])};
    double SS =
        S[0] * S[0] + S[1] * S[1] + S[2] * S[2] + 2.0 * (S[3] * S[3] + S[4] * S[4] + S[5] * S[5]);
    double mag = std::sqrt(2.0 * SS);
    double nt = (cs * dl) * (cs * dl) * mag;
    double iso = (2.0 / 3.0) * ci * dl * dl * mag * mag;
    for (int k = 0; k < 6; ++k) tau_over_rho[k] = 2.0 * nt * S[k] - (k < 3 ? iso : 0.0);
    *nu_t = nt;
  }

  /// The pair term: a += m_j (tau_i/rho_i^2 + tau_j/rho_j^2) . grad_i W_ij, with `ti` = tau_i /
  /// rho_i^2 and tau_j / rho_j from the neighbour's stored tau / rho; `fm` = m_j for a fluid
  /// neighbour, 0 otherwise (walls carry no SPS stress).
  template <class T>
  static void pair(T fm, const T* ti, const double* tj, T inv_rho_j, T gx, T gy, T gz, T& ax, T& ay,
                   T& az) {
    T t[6];
    for (int e = 0; e < 6; ++e) t[e] = fm * (ti[e] + static_cast<T>(tj[e]) * inv_rho_j);
    ax += t[0] * gx + t[3] * gy + t[5] * gz;
    ay += t[3] * gx + t[1] * gy + t[4] * gz;
    az += t[5] * gx + t[4] * gy + t[2] * gz;
  }
};

/// Velocity gradient G_i = sum_j V_j (u_j - u_i) (x) grad_i W_ij for particles [begin, end)
/// over neighbours in `mask` (9 values per particle, row-major du_a/dx_b); `pos`: the store's
/// positions as x, y, z arrays.
void velocity_gradient(const CellGrid& grid, const WendlandC2& k, const SoaPositions& pos,
                       const double* vel, const double* mass, const double* rho, size_t begin,
                       size_t end, BodyMask mask, double* G);

}  // namespace vsph::solver::fluid
