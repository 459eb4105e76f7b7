// Total-Lagrangian SPH reference configuration: fixed neighbourhoods and corrected kernel
// gradients (mitral SPH paper eq. 2-3, correction after Bonet & Lok 1999).
#pragma once
#include <vector>

#include "valvesph/structure/solid_body.hpp"
#include "valvesph/structure/wendland_kernel.hpp"

namespace vsph::structure {

/// Finds every reference neighbour (|X_ij| < 2h, same bond group, images under the given
/// periodic lattice shifts) and stores the corrected gradients g_ij = B_i^-1 grad W_ij with
/// B_i = sum_j V_j grad W_ij (x) X_ij, so that sum_j V_j X_ij (x) g_ij = I exactly.
/// Throws if a particle has fewer than `min_neighbours` or a singular B_i.
void build_reference(SolidBody& body, const WendlandC2& kernel,
                     const std::vector<Vec3>& periodic_shifts = {}, int min_neighbours = 4);

}  // namespace vsph::structure
