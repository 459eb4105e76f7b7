// Deformation gradient and first Piola stress per particle (mitral SPH paper eq. 3-4).
#pragma once
#include "valvesph/structure/neo_hookean.hpp"
#include "valvesph/structure/solid_body.hpp"

namespace vsph::structure {

/// F_i for every particle and the products with B_i^-T that the force pass uses (body.PB =
/// P(F_i) B_i^-T, body.CB = J_i F_i^-T B_i^-T); throws naming the particle if det F_i <= 0 (the
/// body has inverted: time step too large or a load beyond the model).
void update_deformation(SolidBody& body, const NeoHookean& material);

/// cof F = J F^-T of a stored F_i, by the pass's operations (so the bits its CB came from);
/// inline: the pressure load and the contact normals call it per particle and step.
inline Mat3 cofactor(const Mat3& F) { return simd::matrix(simd::cofactor(simd::columns(F))); }
/// P(F) of the neo-Hookean law by the pass's operations (the stress its PB came from); F from
/// the pass, so det F > 0.
Mat3 first_piola(const NeoHookean& material, const Mat3& F);

}  // namespace vsph::structure
