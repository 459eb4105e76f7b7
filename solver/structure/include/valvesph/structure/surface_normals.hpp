// Outward surface normals of a particle body from its reference configuration, and their
// current directions (Nanson's formula n da = J F^-T N dA).
#pragma once
#include "valvesph/structure/solid_body.hpp"
#include "valvesph/structure/tlsph_deformation.hpp"

namespace vsph::structure {

/// Sets body.normal0 to the outward unit normal -s/|s|, s = sum_j V_j W_ij X_ij/|X_ij|, where
/// |s| >= threshold (a particle missing neighbours on one side is on the surface; |s| is ~0
/// inside and ~0.3 on a flat face); interior particles get a zero normal. Build pairs first.
void estimate_reference_normals(SolidBody& body, double threshold = 0.1);

/// Current unit normal of particle i (zero if it has no reference normal).
inline Vec3 current_normal(const SolidBody& body, size_t i) {
  const Vec3 n = cofactor(body.F[i]) * body.normal0[i];
  const double len = n.norm();
  return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
}

}  // namespace vsph::structure
