// The opening caps of a closed lumen surface: the flat discs that close each opening carry no
// wall particles, and the lattice between a cap and its opening plane belongs to the buffer.
#pragma once
#include <vector>

#include "valvesph/particle_gen/geometry.hpp"
#include "valvesph/particle_gen/inputs.hpp"

namespace vsph::pgen {

struct LumenCaps {
  std::vector<bool> wall_face;    // per triangle: false on a cap
  std::vector<size_t> faces;      // cap triangles per opening
  std::vector<double> beyond;     // per opening: how far its cap reaches past the plane (m)
  std::vector<size_t> mistagged;  // per opening: tagged triangles not in its plane (now wall)
};

/// Cap triangles per opening: the segmentation's opening_id cell data where a tagged triangle
/// lies in its opening's plane (normal within 25 degrees of the opening normal, or corners
/// within dp / 10 of the plane: slivers and zero-area triangles of a flat cap); an opening
/// without such triangles gets the triangles parallel to its plane (within 18 degrees), within
/// 0.75 diameters of its centre and a quarter diameter (at least dp / 4) of its plane. An
/// opening with no cap at all is an error naming it ("plane does not cut").
LumenCaps find_caps(const SurfaceIndex& lumen, const std::vector<Opening>& openings, double dp);

}  // namespace vsph::pgen
