// Symmetric pressure gradient, aortic FSI paper eq. 7: du_i/dt = -sum_j m_j (p_i + p_j)/(rho_i
// rho_j) grad_i W_ij.
#pragma once

namespace vsph::solver::fluid {

struct MomentumPressure {
  /// The factor s with du_i/dt += s grad_i W_ij, V_j = m_j / rho_j.
  template <class T>
  static T pair(T V_j, T p_i, T p_j, T inv_rho_i) {
    return -V_j * (p_i + p_j) * inv_rho_i;
  }
};

}  // namespace vsph::solver::fluid
