// The columns of a layered leaflet sheet: the particle stage writes each column's particles
// consecutively, layer 0 (the ventricular face) first (particle_gen/src/leaflets.cpp), so a
// column is a run of particles of one sheet with layers 0, 1, ..., layers - 1.
#pragma once
#include <cstdint>
#include <vector>

#include "valvesph/structure/neo_hookean.hpp"

namespace vsph::structure {

struct LeafletColumns {
  int layers = 0;              // particles per column (0: the particles are not in columns)
  std::vector<int32_t> first;  // index of each column's layer-0 particle
};

/// The columns of particles stacked as above; layers 0 if any particle is out of that order or
/// the sheet has a single layer.
LeafletColumns leaflet_columns(const std::vector<int32_t>& layer,
                               const std::vector<int32_t>& sheet);

/// Thickness of the column starting at `first` in positions x, along the column: its layer
/// centres sit (k + 1/2) t / layers from a face, so the outer two are (layers - 1) t / layers
/// apart.
double column_thickness(const std::vector<Vec3>& x, int32_t first, int layers);

}  // namespace vsph::structure
