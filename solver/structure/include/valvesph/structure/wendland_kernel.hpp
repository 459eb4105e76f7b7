// The one Wendland C2 kernel (valvesph/core/kernel.hpp) with the vector gradient the
// total-Lagrangian terms use.
#pragma once
#include "valvesph/core/kernel.hpp"
#include "valvesph/structure/neo_hookean.hpp"

namespace vsph::structure {

using vsph::WendlandC2;

/// grad_i W(|d|), d = x_i - x_j.
inline Vec3 kernel_gradient(const WendlandC2& k, const Vec3& d) {
  return k.grad_factor(d.norm()) * d;
}

}  // namespace vsph::structure
