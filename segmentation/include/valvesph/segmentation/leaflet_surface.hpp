// Mid-surface of one thick segmented leaflet on a chart (azimuth about the valve axis,
// geodesic distance from the annulus inside the label): each chart cell's voxels average to a
// point of the medial sheet, whatever the phase (open leaflets hang, closed ones coapt).
#pragma once
#include <vector>

#include "valvesph/segmentation/curve.hpp"
#include "valvesph/segmentation/label_grid.hpp"
#include "valvesph/segmentation/mesh.hpp"

namespace vsph::seg {

struct ChartOptions {
  int columns = 120;              // azimuth bins around the annulus
  double row_mm = 1.0;            // geodesic-distance bin
  int smoothing_iterations = 10;  // Taubin smoothing passes on the chart grid
  double chart_shift = 0.6;       // chart axis moved from the annulus centre, away from the
                                  // leaflet's attachment, by at least this fraction of their
                                  // distance (further where the leaflet reaches past it)
  double arc_margin_mm = 10.0;    // charted past the ends of the leaflet's attachment arc:
                                  // commissural tissue, up to a commissural scallop's width
};

struct LeafletSurface {
  TriMesh mesh;                         // point data thickness_mm; normals towards the atrium
  std::vector<int> columns;             // chart azimuth columns used, increasing azimuth
  std::vector<std::vector<int>> nodes;  // per used column: mesh points, annulus to free edge
  std::vector<int> tri_column;          // per triangle: position in `columns` of its cell
  std::vector<double> annulus_contact;  // per azimuth column of the annulus frame (not the
                                        // leaflet's chart): voxels next to the annulus
  size_t voxels = 0;                    // voxels of the label reached from the annulus
  size_t uncharted_voxels = 0;          // of those, outside the leaflet's arc (not charted)
  size_t cells = 0, empty_cells = 0;    // chart cells of the surface; of those, without voxels
                                        // (holes in the label: their nodes are interpolated)
};

/// `annulus` must be fitted in `axis_frame` (normal = valve axis, atrium to ventricle).
/// `annulus_label` < 0 when the annulus comes from a landmark file instead of the label map.
LeafletSurface leaflet_mid_surface(const LabelGrid& g, int32_t label, int32_t annulus_label,
                                   const ClosedCurve& annulus, const ChartOptions& o);

}  // namespace vsph::seg
