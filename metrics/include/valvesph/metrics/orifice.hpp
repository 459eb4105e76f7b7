// Areas on a plane: the interior of a ring (annulus) or disc rasterised in the plane, with
// particles projected onto it as discs (footprints). Gives the open (uncovered) area of an
// orifice and the volume of a surface lying beyond the plane.
#pragma once
#include <utility>
#include <vector>

#include "valvesph/metrics/stress.hpp"

namespace vsph::metrics {

/// A plane through `origin` with unit normal `normal`.
struct PlaneFrame {
  Vec3 origin = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  Vec3 e1 = Vec3::UnitX(), e2 = Vec3::UnitY();  // in-plane orthonormal basis
  static PlaneFrame make(const Vec3& origin, const Vec3& normal);
  Eigen::Vector2d project(const Vec3& p) const;
  double height(const Vec3& p) const { return (p - origin).dot(normal); }
};

/// Least-squares plane of points (centroid, smallest principal axis), its normal turned to
/// agree with `orient`; throws if fewer than 3 points.
PlaneFrame fit_plane(const std::vector<Vec3>& points, const Vec3& orient);

/// Ring points ordered by angle about their centroid in the plane.
std::vector<Eigen::Vector2d> ordered_ring(const PlaneFrame& f, const std::vector<Vec3>& ring);

/// The saddle-shaped annulus as a height over the plane by azimuth: the ring's heights
/// interpolated linearly in the angle about the ring's in-plane centroid. Leaflet prolapse is
/// measured beyond this surface, not beyond the plane: the saddle's high points lie 1-3 mm
/// atrial of its least-squares plane (annular height ~ 0.15-0.2 of the diameter, Salgo et al.
/// 2002, Circulation 106:711), which would count as prolapse in a healthy valve.
class AnnulusSaddle {
 public:
  AnnulusSaddle(const PlaneFrame& frame, const std::vector<Vec3>& ring);
  /// Height (along the plane normal) of the annulus at the azimuth of p.
  double height_at(const Vec3& p) const;

 private:
  PlaneFrame frame_;
  Eigen::Vector2d centre_;
  std::vector<std::pair<double, double>> ring_;  // (angle, height), sorted by angle
};

class PlaneRaster {
 public:
  /// Cells of size `cell` inside the polygon `ring` (in-plane coordinates).
  PlaneRaster(const PlaneFrame& frame, const std::vector<Eigen::Vector2d>& ring, double cell);
  /// A disc of radius `radius` about the plane origin.
  static PlaneRaster disc(const PlaneFrame& frame, double radius, double cell);

  double interior_area() const;
  /// Area of the interior not covered by the points' projected discs of radius r.
  double open_area(const std::vector<Vec3>& points, double r) const;
  /// Volume between the plane and the points on the side of -normal, over the interior:
  /// per cell, the largest (-height) of the points whose footprint covers it.
  double volume_beyond(const std::vector<Vec3>& points, double r) const;
  /// The same with each point's distance beyond a reference surface given (`beyond`, > 0:
  /// on the side of -normal).
  double volume_beyond(const std::vector<Vec3>& points, const std::vector<double>& beyond,
                       double r) const;

 private:
  template <class F>
  void for_cells_within(const Eigen::Vector2d& c, double r, F&& f) const;
  PlaneFrame frame_;
  double cell_ = 0;
  Eigen::Vector2d lo_;
  int nx_ = 0, ny_ = 0;
  std::vector<char> inside_;
};

}  // namespace vsph::metrics
