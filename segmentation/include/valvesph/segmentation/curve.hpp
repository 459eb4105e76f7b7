// Planes and smooth closed curves fitted to point clouds (annulus rings).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "valvesph/segmentation/mesh.hpp"

namespace vsph::seg {

/// A plane with an in-plane orthonormal basis (e1, e2, normal right-handed); azimuth() is
/// the angle of a point about the normal through the centre, measured from e1 towards e2.
struct PlaneFrame {
  Vector3d centre = Vector3d::Zero(), normal = Vector3d::UnitZ();
  Vector3d e1 = Vector3d::UnitX(), e2 = Vector3d::UnitY();
  double azimuth(const Vector3d& p) const;
  double height(const Vector3d& p) const { return (p - centre).dot(normal); }
  /// Same plane with the normal reversed (e2 reversed too, keeping it right-handed).
  PlaneFrame flipped() const;
};

/// Least-squares plane (principal axes) of a point cloud.
PlaneFrame fit_plane(const std::vector<Vector3d>& pts);

/// A closed curve r(theta) = sum of Fourier harmonics up to `harmonics`, fitted by least
/// squares to points binned by azimuth in `frame`; sampled at n uniform azimuths.
struct ClosedCurve {
  PlaneFrame frame;
  Eigen::MatrixXd coef;  // (2*harmonics+1) x 3
  Vector3d at(double theta) const;
  Polyline sample(int n) const;
};
ClosedCurve fit_closed_curve(const std::vector<Vector3d>& pts, const PlaneFrame& frame,
                             int harmonics);

/// Annular (saddle) height: max minus min of the signed distances of the annulus curve's
/// points to their own least-squares plane (every point given enters; pass the fitted curve
/// sampled uniformly around it).
double annular_height(const std::vector<Vector3d>& curve);

}  // namespace vsph::seg
