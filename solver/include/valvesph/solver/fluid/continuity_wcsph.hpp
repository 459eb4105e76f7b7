// WCSPH continuity, aortic FSI paper eq. 5: drho_i/dt = rho_i sum_j (m_j/rho_j) u_ij . grad_i W_ij.
#pragma once

namespace vsph::solver::fluid {

struct ContinuityWcsph {
  /// Contribution of j to the sum, V_j = m_j / rho_j, vdotgw = u_ij . grad_i W_ij; the fluid
  /// model multiplies the sum by rho_i.
  template <class T>
  static T pair(T V_j, T vdotgw) {
    return V_j * vdotgw;
  }
};

}  // namespace vsph::solver::fluid
