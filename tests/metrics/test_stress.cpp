// Stress measures against closed forms: principal and von Mises stress of known tensors,
// Cauchy stress from F and P of a compressible neo-Hookean deformation.
#include <gtest/gtest.h>

#include <cmath>

#include "valvesph/core/check.hpp"
#include "valvesph/core/stress.hpp"
#include "valvesph/metrics/stress.hpp"

using namespace vsph::metrics;

namespace {
Mat3 rotation(double a, double b) {
  return (Eigen::AngleAxisd(a, Vec3::UnitZ()) * Eigen::AngleAxisd(b, Vec3::UnitX())).matrix();
}
}  // namespace

TEST(Stress, PrincipalOfRotatedDiagonal) {
  Mat3 R = rotation(0.7, -0.4);
  Mat3 s = R * Vec3(3e5, -2e5, 1e5).asDiagonal() * R.transpose();
  EXPECT_NEAR(vsph::max_principal_stress(s), 3e5, 1e-6);
  EXPECT_NEAR(vsph::max_principal_stress(-s), 2e5, 1e-6);
  // Only the symmetric part counts: a skew part adds nothing.
  Mat3 skew = Mat3::Zero();
  skew(0, 1) = 4e5, skew(1, 0) = -4e5;
  EXPECT_NEAR(vsph::max_principal_stress(s + skew), 3e5, 1e-6);
}

TEST(Stress, VonMisesClosedForms) {
  Mat3 uni = Mat3::Zero();
  uni(0, 0) = 120e3;  // uniaxial: sigma_vm = sigma
  EXPECT_NEAR(von_mises(uni), 120e3, 1e-9);
  Mat3 shear = Mat3::Zero();
  shear(0, 1) = shear(1, 0) = 50e3;  // pure shear: sigma_vm = sqrt(3) tau
  EXPECT_NEAR(von_mises(shear), std::sqrt(3.0) * 50e3, 1e-9);
  EXPECT_NEAR(von_mises(7e4 * Mat3::Identity()), 0.0, 1e-9);  // hydrostatic
  // Rotation leaves von Mises unchanged.
  Mat3 R = rotation(1.1, 0.3);
  EXPECT_NEAR(von_mises(R * shear * R.transpose()), std::sqrt(3.0) * 50e3, 1e-6);
  // Plane stress (s1, s2): sqrt(s1^2 - s1 s2 + s2^2).
  Mat3 ps = Vec3(200e3, 80e3, 0).asDiagonal();
  EXPECT_NEAR(von_mises(ps), std::sqrt(200e3 * 200e3 - 200e3 * 80e3 + 80e3 * 80e3), 1e-6);
}

TEST(Stress, CauchyFromFirstPiolaNeoHookean) {
  // Compressible neo-Hookean (Bonet & Wood, Nonlinear Continuum Mechanics for FEA): P = mu (F -
  // F^-T) + lambda ln J F^-T, sigma = mu/J (b - I) + lambda/J ln J I, b = F F^T.
  const double mu = 0.5e6, lambda = 24.5e6;
  Mat3 F;
  F << 1.12, 0.25, 0.0, 0.03, 0.93, 0.08, -0.02, 0.0, 1.05;
  const double J = F.determinant();
  Mat3 Finv_t = F.inverse().transpose();
  Mat3 P = mu * (F - Finv_t) + lambda * std::log(J) * Finv_t;
  Mat3 expected =
      mu / J * (F * F.transpose() - Mat3::Identity()) + lambda / J * std::log(J) * Mat3::Identity();
  Mat3 sigma = vsph::cauchy_stress(F, P);
  EXPECT_LT((sigma - expected).norm(), 1e-6 * expected.norm());
  EXPECT_LT((sigma - sigma.transpose()).norm(), 1e-6 * expected.norm());  // symmetric
  // Zero stress in the reference configuration.
  EXPECT_NEAR(vsph::cauchy_stress(Mat3::Identity(), Mat3::Zero()).norm(), 0.0, 0.0);
}

TEST(Stress, RowMajorAndInvertedElementRejected) {
  double v[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  Mat3 m = vsph::mat3_row_major(v);
  EXPECT_EQ(m(0, 1), 2);
  EXPECT_EQ(m(1, 0), 4);
  Mat3 F = Mat3::Identity();
  F(2, 2) = -1;
  EXPECT_THROW(vsph::cauchy_stress(F, Mat3::Identity()), vsph::Error);
}
