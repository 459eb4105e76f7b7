// VTK at the edges of the stage: reading surfaces, writing VTP, label map -> lumen surface.
#pragma once
#include <filesystem>

#include "valvesph/segmentation/label_grid.hpp"
#include "valvesph/segmentation/mesh.hpp"

namespace vsph::seg {

/// Reads .stl, .vtp, .vtk (polydata) or .obj; triangulates and merges duplicate points.
/// Coordinates are returned as stored in the file (the caller applies unit and frame); the
/// name is the file stem. Single-component fields are kept (point: double, cell: int).
/// Throws, naming the file, if it is missing, unreadable, empty or not finite.
TriMesh read_surface(const std::filesystem::path& path);
/// Writes VTK XML PolyData (binary, compressed) with the mesh's fields.
void write_vtp(const TriMesh& m, const std::filesystem::path& path);
void write_vtp(const Polyline& p, const std::filesystem::path& path);

struct SurfaceOptions {
  int smoothing_iterations = 20;  // windowed-sinc iterations
  double passband = 0.1;          // windowed-sinc pass band (0..2, smaller: smoother)
};
/// Closed surface of the voxels of `label` (the largest connected piece): discrete flying
/// edges on the label padded by one voxel, windowed-sinc smoothing, in LPS mm, outward normals.
TriMesh label_surface(const LabelGrid& g, int32_t label, const SurfaceOptions& o);

}  // namespace vsph::seg
