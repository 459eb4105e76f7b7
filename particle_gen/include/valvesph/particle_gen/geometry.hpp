// Geometric queries on triangle meshes, backed by CGAL (AABB trees, Side_of_triangle_mesh,
// Polygon Mesh Processing). CGAL headers stay inside geometry.cpp.
#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "valvesph/segmentation/mesh.hpp"

namespace vsph::pgen {

using Vec3 = Eigen::Vector3d;
using seg::TriMesh;  // in m in this stage (read_structure converts)
/// Per-point leaflet thickness (m); the segmentation writes it as thickness_mm.
inline const std::string kThicknessField = "thickness_m";

struct SurfaceHit {
  Vec3 point;     // closest point on the surface
  int face = -1;  // triangle index in the source TriMesh
  Vec3 bary;      // barycentric coordinates of `point` in that triangle
  double distance = 0;
};

/// AABB tree over a triangle mesh: closest points, interpolated normals, inside tests.
class SurfaceIndex {
 public:
  explicit SurfaceIndex(const TriMesh& mesh);
  ~SurfaceIndex();
  SurfaceIndex(const SurfaceIndex&) = delete;
  SurfaceIndex& operator=(const SurfaceIndex&) = delete;

  SurfaceHit closest(const Vec3& p) const;
  /// The same, starting from an earlier hit near p (cheaper; hint.face < 0: no hint).
  SurfaceHit closest(const Vec3& p, const SurfaceHit& hint) const;
  /// Unit normal at a hit, interpolated from area-weighted vertex normals (mesh orientation).
  Vec3 normal_at(const SurfaceHit& hit) const;
  /// Unit normal of one triangle (mesh orientation).
  Vec3 face_normal(int face) const;
  double face_area(int face) const;
  double area() const;
  /// True when the mesh is closed (no border edges).
  bool closed() const;
  /// Enclosed volume (closed meshes; positive when the normals point outwards).
  double volume() const;
  /// Point-in-mesh test (closed meshes only): CGAL Side_of_triangle_mesh.
  bool inside(const Vec3& p) const;
  /// Sorted parameters t where the line origin + t dir crosses the surface.
  std::vector<double> line_crossings(const Vec3& origin, const Vec3& dir) const;
  /// First crossing of the ray origin + t dir (t > 0); negative if none.
  double ray_distance(const Vec3& origin, const Vec3& dir) const;
  /// Border edges of the mesh as polylines (one per border loop).
  std::vector<std::vector<Vec3>> border_loops() const;
  /// Connected components: component index per triangle; returns the count.
  int components(std::vector<int>& face_component) const;
  const TriMesh& mesh() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// AABB tree over polyline segments: distances to curves (annulus, free edges, borders).
class PolylineIndex {
 public:
  /// `closed`: also join the last point to the first.
  PolylineIndex(const std::vector<std::vector<Vec3>>& lines, bool closed);
  ~PolylineIndex();
  PolylineIndex(const PolylineIndex&) = delete;
  PolylineIndex& operator=(const PolylineIndex&) = delete;
  bool empty() const;
  double distance(const Vec3& p) const;
  Vec3 closest(const Vec3& p) const;
  /// Arc length of the closest point, measured along the polyline it lies on.
  double arclength(const Vec3& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsph::pgen
