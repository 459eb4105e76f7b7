// Wall shear stress per wall particle (aortic FSI paper eqs. 13-17), from the fluid next to it.
// Laminar part: the traction the SPH momentum equation itself transmits between the last fluid
// layers and the wall, i.e. the discrete 2 mu S n of eqs. 13-14: each fluid particle's laminar
// (Lo & Shao) friction with the wall particles is handed to the wall-surface particles facing
// it (kernel-weighted partition of unity), divided by their surface area and projected on the
// wall's tangent plane. The wall takes exactly the momentum the fluid loses, so the stress is
// free of the velocity-fit errors of dynamic boundaries (the slip at the wall surface, a Stokes
// layer only a few particles thick). SPS part (eqs. 15-17): the tangential traction rho (tau /
// rho) n of the neighbouring fluid, Shepard-averaged.
#pragma once

#include "valvesph/solver/system.hpp"

namespace vsph::solver::fluid {

struct WallShearParams {
  double viscosity = 3e-3;  // dynamic, Pa s (FluidParams::viscosity)
  double density = 1060.0;  // reference density rho0, kg/m^3 (FluidParams::eos.rho0)
  int min_neighbours = 3;   // fewer fluid neighbours: wss = 0 (not facing the lumen)
};

/// Fills `wss` (3 per particle, indexed like the store, Pa) for the particles of `walls` from
/// the fluid bodies in `fluid`. Needs the fields a FluidModel registers and fills in its last
/// evaluation (mass, density, viscous_velocity, laplacian_norm); uses "normal", "layer" and
/// "volume" when present and "sps_tau" when present. Only the wall layer facing the fluid
/// (layer 0, or without a layer field the particles within 1.5 dp of the fluid) gets a value;
/// the others get 0. A facing particle's area is that of the lumen surface behind it: volume /
/// dp (the shell's area at its centre) times the offset-surface ratio det(I - t grad n),
/// t = (layer + 1/2) dp, with normal and volume fields; dp^2 without a volume field.
void wall_shear_stress(const System& s, BodyMask walls, BodyMask fluid, const WallShearParams& p,
                       double* wss);

}  // namespace vsph::solver::fluid
