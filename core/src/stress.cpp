#include "valvesph/core/stress.hpp"

#include <Eigen/Eigenvalues>

#include "valvesph/core/check.hpp"

namespace vsph {

Eigen::Matrix3d mat3_row_major(const double* v) {
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = v[3 * r + c];
  return m;
}

Eigen::Matrix3d cauchy_stress(const Eigen::Matrix3d& F, const Eigen::Matrix3d& P) {
  const double J = F.determinant();
  VSPH_CHECK(J > 0.0, "Cauchy stress: det F = " << J << " is not positive");
  return P * F.transpose() / J;
}

double max_principal_stress(const Eigen::Matrix3d& sigma) {
  const Eigen::Matrix3d s = 0.5 * (sigma + sigma.transpose());
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(s, Eigen::EigenvaluesOnly)
      .eigenvalues()
      .maxCoeff();
}

}  // namespace vsph
