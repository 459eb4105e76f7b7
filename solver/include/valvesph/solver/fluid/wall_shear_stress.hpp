// Wall shear stress per wall particle (aortic FSI paper eqs. 13-17), from the fluid next to it.
// Laminar part: tau_w = mu du_t/dn at the wall (= 2 mu S n, tangential, eq. 13-14), with du_t/dn
// from a kernel-weighted least-squares fit u_t(d) = a d + b d^2 over the fluid neighbours, d the
// distance from the wall surface (half a spacing in front of the first wall layer). SPS part
// (eqs. 15-17): the tangential traction rho (tau/rho) n of the neighbouring fluid, Shepard-averaged.
#pragma once

#include "valvesph/solver/system.hpp"

namespace vsph::solver::fluid {

struct WallShearParams {
  double viscosity = 3e-3;  // dynamic, Pa s
  int min_neighbours = 3;   // fewer fluid neighbours: wss = 0 (not facing the lumen)
};

/// Fills `wss` (3 per particle, indexed like the store) for the particles of `walls` from the
/// fluid bodies in `fluid`; uses the store's "normal" and "layer" fields when present and the
/// "sps_tau" field when present. Only the wall layer facing the fluid (layer 0, or without a
/// layer field the particles within 1.5 dp of the fluid) gets a value; the others get 0.
void wall_shear_stress(const System& s, BodyMask walls, BodyMask fluid, const WallShearParams& p,
                       double* wss);

}  // namespace vsph::solver::fluid
