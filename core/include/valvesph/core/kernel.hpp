// The one smoothing kernel, as a value: Wendland C2 with its smoothing length inside (the
// solver, the solid, the particle generator's checks and the metrics' line probes).
#pragma once
#include <cmath>

namespace vsph {

/// Wendland (1995) C2 kernel, aortic FSI paper eq. 3: W = a_d (1 - q/2)^4 (2q + 1), q = r/h <= 2.
struct WendlandC2 {
  double h = 0.0;
  int dim = 3;
  double alpha = 0.0;  // a_d: 3/(4h), 7/(4 pi h^2), 21/(16 pi h^3)

  WendlandC2() = default;
  WendlandC2(double h_, int dim_ = 3) : h(h_), dim(dim_) {
    const double pi = 3.14159265358979323846;
    alpha = dim == 1   ? 3.0 / (4.0 * h)
            : dim == 2 ? 7.0 / (4.0 * pi * h * h)
                       : 21.0 / (16.0 * pi * h * h * h);
  }
  /// Radius of the support (2h).
  double support() const { return 2.0 * h; }

  // Without a branch (a select), so that loops over neighbours calling it vectorise.
  template <class T = double>
  T w(T r) const {
    T q = r / static_cast<T>(h);
    T a = T(1) - T(0.5) * q;
    T a2 = a * a;
    const T v = static_cast<T>(alpha) * a2 * a2 * (T(2) * q + T(1));
    return q >= T(2) ? T(0) : v;
  }
  /// F(r) with grad_i W_ij = F(r_ij) (x_i - x_j): F = (dW/dr)/r = -5 a_d (1 - q/2)^3 / h^2.
  template <class T = double>
  T grad_factor(T r) const {
    T q = r / static_cast<T>(h);
    T a = T(1) - T(0.5) * q;
    const T v = static_cast<T>(-5.0 * alpha / (h * h)) * a * a * a;
    return q >= T(2) ? T(0) : v;
  }
};

}  // namespace vsph
