// Leaflet stress measures from the solid's deformation gradient and first Piola-Kirchhoff stress.
#pragma once
#include <Eigen/Dense>
#include <array>
#include <vector>

namespace vsph::metrics {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

/// A row-major 9-vector (results layout) as a matrix.
Mat3 mat3_row_major(const double* v);

/// Cauchy stress sigma = P F^T / J, J = det F (Bonet & Wood, Nonlinear Continuum Mechanics
/// for FEA); throws if J <= 0.
Mat3 cauchy_from_first_piola(const Mat3& F, const Mat3& P);

/// Principal stresses of the symmetric part of sigma, descending.
Vec3 principal_stresses(const Mat3& sigma);

/// von Mises stress sqrt(3/2 s:s), s the deviator of the symmetric part of sigma.
double von_mises(const Mat3& sigma);

}  // namespace vsph::metrics
