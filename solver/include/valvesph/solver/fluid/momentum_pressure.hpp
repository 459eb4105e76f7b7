// Symmetric pressure gradient, aortic FSI paper eq. 7: du_i/dt = -sum_j m_j (p_i + p_j)/(rho_i rho_j) grad_i W_ij.
#pragma once

namespace vsph::solver::fluid {

struct MomentumPressure {
  /// The factor s with du_i/dt += s grad_i W_ij.
  template <class T>
  static T pair(T p_i, T rho_i, T p_j, T rho_j, T m_j) {
    return -m_j * (p_i + p_j) / (rho_i * rho_j);
  }
};

}  // namespace vsph::solver::fluid
