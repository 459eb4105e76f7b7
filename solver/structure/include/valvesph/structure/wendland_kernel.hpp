// Wendland C2 kernel in 3D (support 2h) with its gradient; the kernel is a value, h inside it.
#pragma once
#include <cmath>
#include <numbers>

#include "valvesph/structure/neo_hookean.hpp"

namespace vsph::structure {

struct WendlandC2 {
  double h = 1.0;

  double support() const { return 2.0 * h; }
  // Wendland 1995, C2 in 3D: W = 21/(16 pi h^3) (1 - q/2)^4 (2q + 1), q = r/h <= 2
  double value(double r) const {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    const double a = 1.0 - 0.5 * q;
    return norm() * a * a * a * a * (2.0 * q + 1.0);
  }
  /// dW/dr.
  double derivative(double r) const {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    const double a = 1.0 - 0.5 * q;
    return -5.0 * norm() / h * q * a * a * a;
  }
  /// Gradient with respect to x_i of W(|x_i - x_j|), given d = x_i - x_j.
  Vec3 gradient(const Vec3& d) const {
    const double r = d.norm();
    if (r <= 0.0) return Vec3::Zero();
    return derivative(r) / r * d;
  }

 private:
  double norm() const { return 21.0 / (16.0 * std::numbers::pi * h * h * h); }
};

}  // namespace vsph::structure
