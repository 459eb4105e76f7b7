// Transvalvular pressure on the loaded (ventricular) surface particles along their current
// normals (mitral SPH paper sect. 2.3), with the area change from Nanson's formula.
#pragma once
#include "valvesph/structure/solid_body.hpp"

namespace vsph::structure {

/// Adds f_i = -dp A0_i J_i F_i^-T N_i to every particle with body.loaded[i] (N_i the reference
/// outward normal): a positive dp (ventricle above atrium) pushes the ventricular face inwards.
void add_pressure_load(SolidBody& body, double dp);

}  // namespace vsph::structure
