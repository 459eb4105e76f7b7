// Internal elastic force of total-Lagrangian SPH (mitral SPH paper eq. 2, stress term).
#pragma once
#include "valvesph/structure/solid_body.hpp"

namespace vsph::structure {

/// Adds f_i = V_i sum_j V_j (P_i g_ij - P_j g_ji) to body.force (the variational, pairwise
/// antisymmetric form of eq. 2: conserves linear and angular momentum).
void add_stress_force(SolidBody& body);

}  // namespace vsph::structure
