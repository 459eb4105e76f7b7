// WCSPH continuity, aortic FSI paper eq. 5: drho_i/dt = rho_i sum_j (m_j/rho_j) u_ij . grad_i W_ij.
#pragma once

namespace vsph::solver::fluid {

struct ContinuityWcsph {
  /// Contribution of j; vdotgw = u_ij . grad_i W_ij.
  template <class T>
  static T pair(T rho_i, T m_j, T rho_j, T vdotgw) {
    return rho_i * m_j / rho_j * vdotgw;
  }
};

}  // namespace vsph::solver::fluid
