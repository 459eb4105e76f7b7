// Artificial viscosity (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30):
// du_i/dt -= sum_j m_j Pi_ij grad_i W_ij, Pi_ij = -alpha c_ij mu_ij / rho_ij for u_ij.x_ij < 0,
// mu_ij = h u_ij.x_ij / (r^2 + eta^2).
#pragma once
#include <algorithm>

namespace vsph::solver::fluid {

struct ViscosityArtificialMonaghan1992 {
  /// The factor s with du_i/dt += s grad_i W_ij; udotx = u_ij . x_ij (receding pairs give 0:
  /// the min keeps the pair loop branch-free), alpha_h = alpha h.
  template <class T>
  static T pair(T alpha_h, T c0, T m_j, T rho_i, T rho_j, T udotx, T r2, T eta2) {
    const T v = std::min(T(0), udotx);
    return m_j * alpha_h * c0 * v / ((r2 + eta2) * (T(0.5) * (rho_i + rho_j)));
  }
};

}  // namespace vsph::solver::fluid
