// Reading surfaces (VTK XML PolyData, STL) into TriMesh; the only VTK translation unit.
#pragma once
#include <filesystem>

#include "valvesph/particle_gen/mesh.hpp"

namespace vsph::pgen {

namespace fs = std::filesystem;

/// Reads a .vtp or .stl surface; coordinates are multiplied by `to_metres` (1e-3 for mm).
/// Polygons are triangulated; point data "thickness_mm" and cell data "region" are kept.
TriMesh read_surface(const fs::path& path, double to_metres);

/// Writes a TriMesh as VTK XML PolyData in mm (with thickness_mm / region when present).
/// Used by tests to synthesise segmentation outputs.
void write_surface_vtp(const fs::path& path, const TriMesh& mesh);

}  // namespace vsph::pgen
