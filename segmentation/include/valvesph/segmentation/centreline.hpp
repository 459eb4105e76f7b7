// Lumen centreline of an aorta, from its inlet opening to its main outlet, with arc length,
// tangent and cross-section size per point (written as centreline.csv, core/centreline.hpp).
#pragma once
#include <string>
#include <vector>

#include "valvesph/core/centreline.hpp"
#include "valvesph/segmentation/aorta.hpp"
#include "valvesph/segmentation/mesh.hpp"

namespace vsph::seg {

struct Centreline {
  std::string from, to;               // opening names
  double voxel_mm = 0;                // grid of the distance map
  std::vector<CentrelineRow> points;  // LPS mm, from the inlet
};

/// Method (the minimal path over the inscribed-sphere radius, as vmtk computes centrelines,
/// Antiga et al. 2003, here on a voxel grid): the closed lumen is voxelised at `voxel_mm` and
/// its Euclidean distance map D to the wall computed (Felzenszwalb & Huttenlocher 2012; the
/// space just past each opening counts as lumen, so D stays centred up to the caps); the path
/// from openings[from] to openings[to] minimising the integral of ds / D^2 over 26-connected
/// voxels is found (Dijkstra), resampled every voxel and smoothed. Each point then moves to
/// the centroid of its cross-section (plane normal to the path) where that section is one
/// roughly round tube (centroid within D/4, farthest wall point within 1.6 x the nearest);
/// across branch ostia, where it is not, a cubic Hermite curve joins the centred points on
/// either side. Throws, naming `source`, when the voxelised lumen does not join the openings.
Centreline lumen_centreline(const TriMesh& lumen, const std::vector<Opening>& openings, size_t from,
                            size_t to, double voxel_mm, const std::string& source);

}  // namespace vsph::seg
