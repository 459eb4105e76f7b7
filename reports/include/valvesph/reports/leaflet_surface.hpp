// The leaflets as surfaces for the pictures: each particle column (the layers through the
// thickness, particles stage order) becomes one mid-surface vertex at the mean of its layers,
// carrying the column's mean maximum principal stress (the membrane stress: the layers' bending
// parts cancel). The vertices are triangulated by the renderer in a chart of the reference
// (stress-free) shape, so a closed, folded valve keeps the triangles of its open shape.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "valvesph/core/particles.hpp"
#include "valvesph/reports/solver_data.hpp"

namespace vsph::reports {

/// One leaflet's mid-surface vertices.
struct SheetPart {
  int leaflet_id = 0;
  std::vector<double> chart;         // 2 per vertex: azimuth x mean radius, axial or radial (mm)
  std::vector<double> reference_mm;  // 3 per vertex, stress-free mid-surface
  std::vector<double> points_mm;     // 3 per vertex, at the picture's time
  std::vector<double> value;         // per vertex (kPa)
  std::vector<size_t> column;        // per vertex: its column (particles column*layers..+layers)
};

struct Sheets {
  std::vector<SheetPart> parts;
  double max_edge_mm = 0;  // a triangle with a longer reference edge spans a gap: dropped
  size_t columns = 0, layers = 0;
};

/// From the leaflet state (fields.h5 or results.h5, particles stage order) and the particles
/// stage's leaflets body (reference_position, layer, leaflet_id; attributes layers, spacing).
/// Empty with `why` when they do not match particle for particle.
std::optional<Sheets> leaflet_sheets(const LeafletState& s, const Body& particles,
                                     const std::array<double, 3>& valve_axis, double spacing_m,
                                     std::string& why);

}  // namespace vsph::reports
