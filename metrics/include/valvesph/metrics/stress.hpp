// The metrics stage's Mat3 / Vec3 and the von Mises stress (Cauchy stress and maximum
// principal stress: valvesph/core/stress.hpp).
#pragma once
#include <Eigen/Dense>

namespace vsph::metrics {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

/// von Mises stress sqrt(3/2 s:s), s the deviator of the symmetric part of sigma.
double von_mises(const Mat3& sigma);

}  // namespace vsph::metrics
