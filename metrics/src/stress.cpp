#include "valvesph/metrics/stress.hpp"

#include <cmath>

#include "valvesph/core/check.hpp"

namespace vsph::metrics {

Mat3 mat3_row_major(const double* v) {
  Mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = v[3 * r + c];
  return m;
}

Mat3 cauchy_from_first_piola(const Mat3& F, const Mat3& P) {
  double J = F.determinant();
  VSPH_CHECK(J > 0.0, "Cauchy stress: det F = " << J << " is not positive");
  // sigma = J^-1 P F^T (Bonet & Wood, Nonlinear Continuum Mechanics for FEA: P = J sigma F^-T).
  return P * F.transpose() / J;
}

Vec3 principal_stresses(const Mat3& sigma) {
  Mat3 s = 0.5 * (sigma + sigma.transpose());
  Eigen::SelfAdjointEigenSolver<Mat3> es(s, Eigen::EigenvaluesOnly);
  Vec3 ev = es.eigenvalues();  // ascending
  return Vec3(ev(2), ev(1), ev(0));
}

double von_mises(const Mat3& sigma) {
  Mat3 s = 0.5 * (sigma + sigma.transpose());
  // sigma_vm = sqrt(3/2 dev(s):dev(s)) (von Mises 1913 distortion-energy criterion).
  Mat3 dev = s - s.trace() / 3.0 * Mat3::Identity();
  return std::sqrt(1.5 * (dev.array() * dev.array()).sum());
}

}  // namespace vsph::metrics
