// Hourglass (zero-energy mode) control for total-Lagrangian SPH after Ganzenmueller 2015
// (CMAME 286, "An hourglass control algorithm for Lagrangian SPH").
#pragma once
#include "valvesph/structure/solid_body.hpp"

namespace vsph::structure {

/// Adds the pairwise force that penalises the part of x_ij not predicted by F:
/// f_i = -alpha/2 V_i V_j W_ij E (delta_i + delta_j) / |X_ij|^2 x_ij/|x_ij|, with
/// delta_i = (F_i X_ij - x_ij).x_ij/|x_ij| (and delta_j likewise with F_j).
void add_hourglass_control(SolidBody& body, double alpha, double youngs_modulus);

}  // namespace vsph::structure
