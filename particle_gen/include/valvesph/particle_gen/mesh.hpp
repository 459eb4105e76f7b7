// A plain triangle mesh (SI metres) with the per-point / per-cell data the stage reads.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace vsph::pgen {

using Vec3 = Eigen::Vector3d;

struct TriMesh {
  std::string name;  // structure name, for messages ("anterior_leaflet")
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> tris;
  std::vector<double> point_thickness;  // m, per point (empty: none in the file)
  std::vector<int> cell_region;         // RegionTag per triangle (empty: none)
  std::vector<int> cell_opening;        // lumen: opening index of cap triangles, -1 wall (or empty)
};

/// Total triangle area (m^2).
double mesh_area(const TriMesh& m);
/// Volume enclosed by a closed mesh (m^3, either orientation).
double mesh_volume(const TriMesh& m);

/// The mesh restricted to the triangles with keep[f] true (points renumbered, data kept).
TriMesh submesh(const TriMesh& m, const std::vector<bool>& keep);

}  // namespace vsph::pgen
