// Artificial viscosity (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30):
// du_i/dt -= sum_j m_j Pi_ij grad_i W_ij, Pi_ij = -alpha c_ij mu_ij / rho_ij for u_ij.x_ij < 0,
// mu_ij = h u_ij.x_ij / (r^2 + eta^2).
#pragma once

namespace vsph::solver::fluid {

struct ViscosityArtificialMonaghan1992 {
  /// The factor s with du_i/dt += s grad_i W_ij.
  template <class T>
  static T pair(T alpha_h, T cbar, T m_j, T rho_i, T rho_j, T vdotx, T r2, T eta2) {
    if (vdotx >= T(0)) return T(0);
    T mu = vdotx / (r2 + eta2);  // times h, folded into alpha_h
    return m_j * alpha_h * cbar * mu / (T(0.5) * (rho_i + rho_j));
  }
};

}  // namespace vsph::solver::fluid
