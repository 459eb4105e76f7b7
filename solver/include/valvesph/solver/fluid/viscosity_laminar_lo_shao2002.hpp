// Laminar viscosity (Lo & Shao 2002, Appl. Ocean Res. 24; Morris et al. 1997):
// du_i/dt += sum_j m_j 4 nu (x_ij . grad_i W_ij) / ((rho_i + rho_j)(r^2 + eta^2)) u_ij.
#pragma once

namespace vsph::solver::fluid {

struct ViscosityLaminarLoShao2002 {
  /// The factor s with du_i/dt += s u_ij; xdotgw = x_ij . grad_i W_ij = F r^2.
  template <class T>
  static T pair(T nu4, T m_j, T rho_i, T rho_j, T xdotgw, T r2, T eta2) {
    return m_j * nu4 * xdotgw / ((rho_i + rho_j) * (r2 + eta2));
  }
};

}  // namespace vsph::solver::fluid
