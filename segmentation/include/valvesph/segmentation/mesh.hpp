// Triangle meshes and polylines with named per-point and per-cell fields, and the plain
// geometry measured on them (no VTK here). The one mesh type of the pipeline: segmentation
// works in mm, particle generation in m (see each stage's reader).
#pragma once
#include <Eigen/Core>
#include <array>
#include <map>
#include <string>
#include <vector>

namespace vsph::seg {

using Eigen::Vector3d;

struct TriMesh {
  std::string name;  // what it is, for messages (the file stem when read)
  std::vector<Vector3d> points;
  std::vector<std::array<int, 3>> tris;
  std::map<std::string, std::vector<double>> point_data;  // one value per point
  std::map<std::string, std::vector<int>> cell_data;      // one value per triangle
};

/// A closed (last point joins the first) or open ordered polyline.
struct Polyline {
  std::vector<Vector3d> points;
  bool closed = true;
};

double triangle_area(const TriMesh& m, size_t t);
double surface_area(const TriMesh& m);
/// Enclosed volume by the divergence theorem (positive for outward-oriented closed meshes).
double signed_volume(const TriMesh& m);
/// Number of edges used by exactly one triangle, and by more than two.
struct EdgeStats {
  size_t boundary = 0, non_manifold = 0;
};
EdgeStats edge_stats(const TriMesh& m);
bool is_closed(const TriMesh& m);
/// Boundary edges chained into loops (point indices, ordered).
std::vector<std::vector<int>> boundary_loops(const TriMesh& m);
/// Closes each boundary loop with a fan around its centroid; returns the loops' centroids.
std::vector<Vector3d> cap_loops(TriMesh& m, const std::vector<std::vector<int>>& loops);
/// Per triangle, the triangles sharing one of its edges.
std::vector<std::vector<int>> triangle_neighbours(const TriMesh& m);
void flip_orientation(TriMesh& m);
Eigen::Matrix<double, 3, 2> bounds(const TriMesh& m);  // columns: min, max
/// The mesh restricted to the triangles with keep[t] true (points renumbered, fields kept).
TriMesh submesh(const TriMesh& m, const std::vector<bool>& keep);

/// Point-in-closed-mesh test by ray parity along +z (ray jittered off degeneracies).
class InsideTest {
 public:
  explicit InsideTest(const TriMesh& m, int bins = 64);
  bool inside(const Vector3d& p) const;
  /// Number of mesh crossings of the +z ray from (x,y,z0) for every z in a column: fills
  /// `inside` for the samples z0 + k*dz, k < n.
  void column(double x, double y, double z0, double dz, int n, std::vector<char>& inside) const;

 private:
  void crossings(double x, double y, std::vector<double>& z) const;
  const TriMesh& m_;
  Eigen::Vector2d lo_, cell_;
  int bins_;
  std::vector<std::vector<int>> grid_;
};

/// Volume of the region inside a closed mesh by counting grid points at spacing h (mm^3):
/// an estimate that does not use the divergence theorem.
double voxelised_volume(const TriMesh& m, double h);

/// Cross-section of a mesh by a plane: closed loops of the intersection, ordered.
std::vector<Polyline> plane_section(const TriMesh& m, const Vector3d& point,
                                    const Vector3d& normal);
/// Area and centroid of a planar closed loop (area of its projection on the plane).
double loop_area(const Polyline& loop, const Vector3d& normal, Vector3d* centroid = nullptr);
double polyline_length(const Polyline& p);

}  // namespace vsph::seg

namespace vsph::seg {
/// Distance from each point to the nearest point of the mesh's triangles (uniform-grid search).
std::vector<double> distances_to_mesh(const TriMesh& target, const std::vector<Vector3d>& pts);
}  // namespace vsph::seg
