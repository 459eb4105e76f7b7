// Neo-Hookean law (mitral SPH paper eq. 4) against closed forms of its strain energy
// Psi = mu/2 (J^-2/3 I1 - 3) + K/2 (J - 1)^2. Tolerance 0.1 % (issue 6).
#include <gtest/gtest.h>

#include <cmath>

#include "valvesph/core/check.hpp"
#include "valvesph/structure/neo_hookean.hpp"

using namespace vsph::structure;

namespace {

NeoHookean leaflet() { return NeoHookean{}; }  // E 1.5 MPa, nu 0.49, rho 1100

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

double energy(const NeoHookean& m, const Mat3& F) {
  const double J = F.determinant();
  return 0.5 * m.shear_modulus() * (std::pow(J, -2.0 / 3.0) * F.squaredNorm() - 3.0) +
         0.5 * m.bulk_modulus() * (J - 1.0) * (J - 1.0);
}

}  // namespace

TEST(NeoHookean, DefaultsAreLeafletValues) {
  const NeoHookean m = leaflet();
  EXPECT_DOUBLE_EQ(m.youngs_modulus, 1.5e6);
  EXPECT_DOUBLE_EQ(m.poisson_ratio, 0.49);
  EXPECT_DOUBLE_EQ(m.density, 1100.0);
  EXPECT_NEAR(m.bulk_modulus(), 25.0e6, 1.0);
  EXPECT_NEAR(m.sound_speed(), std::sqrt((25.0e6 + 4.0 / 3.0 * 1.5e6 / 2.98) / 1100.0), 1e-6);
}

TEST(NeoHookean, ZeroStressAtIdentity) {
  const Mat3 P = leaflet().first_piola(Mat3::Identity());
  EXPECT_LT(P.norm(), 1e-9);
}

TEST(NeoHookean, ObjectiveUnderRotation) {
  const NeoHookean m = leaflet();
  Mat3 F;
  F << 1.1, 0.2, -0.05, 0.03, 0.95, 0.1, 0.0, -0.07, 1.02;
  const Mat3 Q = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  // P(QF) = Q P(F) and sigma(QF) = Q sigma(F) Q^T
  EXPECT_LT((m.first_piola(Q * F) - Q * m.first_piola(F)).norm(), 1e-9 * m.first_piola(F).norm());
  EXPECT_LT((m.cauchy(Q * F) - Q * m.cauchy(F) * Q.transpose()).norm(), 1e-9 * m.cauchy(F).norm());
}

TEST(NeoHookean, MatchesEnergyDerivative) {
  const NeoHookean m = leaflet();
  Mat3 F;
  F << 1.2, 0.1, 0.0, -0.1, 0.9, 0.05, 0.02, 0.0, 1.05;
  const Mat3 P = m.first_piola(F);
  const double eps = 1e-7;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      Mat3 Fp = F, Fm = F;
      Fp(a, b) += eps;
      Fm(a, b) -= eps;
      const double dpsi = (energy(m, Fp) - energy(m, Fm)) / (2 * eps);
      EXPECT_LT(std::abs(dpsi - P(a, b)), 1e-3 * P.norm()) << a << b;
    }
}

TEST(NeoHookean, UniaxialStrainClosedForm) {
  const NeoHookean m = leaflet();
  const double mu = m.shear_modulus(), K = m.bulk_modulus();
  for (double l : {0.8, 0.95, 1.05, 1.3}) {
    const Mat3 P = m.first_piola(Eigen::Vector3d(l, 1, 1).asDiagonal());
    // F = diag(l,1,1): J = l, I1 = l^2 + 2
    const double p11 = mu * std::pow(l, -2.0 / 3.0) * (l - (l * l + 2) / (3 * l)) + K * (l - 1);
    const double p22 = mu * std::pow(l, -2.0 / 3.0) * (1 - (l * l + 2) / 3) + K * (l - 1) * l;
    EXPECT_LT(rel(P(0, 0), p11), 1e-3) << l;
    EXPECT_LT(rel(P(1, 1), p22), 1e-3) << l;
    EXPECT_LT(std::abs(P(0, 1)) + std::abs(P(1, 2)), 1e-6 * std::abs(p11));
  }
}

TEST(NeoHookean, UniaxialStressClosedForm) {
  const NeoHookean m = leaflet();
  const double mu = m.shear_modulus(), K = m.bulk_modulus();
  for (double l : {0.9, 1.1, 1.4}) {
    // lateral stretch t with sigma_22 = 0, by bisection on the closed form
    auto s22 = [&](double t) {
      const double J = l * t * t, I1 = l * l + 2 * t * t;
      return mu * std::pow(J, -5.0 / 3.0) * (t * t - I1 / 3) + K * (J - 1);
    };
    double lo = 0.5, hi = 1.5;
    for (int k = 0; k < 200; ++k) ((s22(0.5 * (lo + hi)) > 0) ? hi : lo) = 0.5 * (lo + hi);
    const double t = 0.5 * (lo + hi), J = l * t * t, I1 = l * l + 2 * t * t;
    const double s11 = mu * std::pow(J, -5.0 / 3.0) * (l * l - I1 / 3) + K * (J - 1);
    const Mat3 S = m.cauchy(Eigen::Vector3d(l, t, t).asDiagonal());
    EXPECT_LT(rel(S(0, 0), s11), 1e-3) << l;
    EXPECT_LT(std::abs(S(1, 1)), 1e-3 * std::abs(s11)) << l;
    // small strain: sigma_11 = E (l - 1), lateral contraction nu
    if (std::abs(l - 1) < 0.15) {
      EXPECT_NEAR(1 - t, m.poisson_ratio * (l - 1), 0.2 * std::abs(l - 1));
    }
  }
}

TEST(NeoHookean, SimpleShearClosedForm) {
  const NeoHookean m = leaflet();
  const double mu = m.shear_modulus();
  for (double g : {0.05, 0.3, 1.0}) {
    Mat3 F = Mat3::Identity();
    F(0, 1) = g;
    const Mat3 S = m.cauchy(F);
    // isochoric: sigma = mu (B - I1/3 I), B = F F^T: s12 = mu g, s11 - s22 = mu g^2
    EXPECT_LT(rel(S(0, 1), mu * g), 1e-3) << g;
    EXPECT_LT(rel(S(0, 0) - S(1, 1), mu * g * g), 1e-3) << g;
    EXPECT_LT(rel(S(0, 0), mu * (1 + g * g - (3 + g * g) / 3)), 1e-3) << g;
  }
}

TEST(NeoHookean, RejectsInvertedAndBadConstants) {
  EXPECT_THROW(leaflet().first_piola(-Mat3::Identity()), vsph::Error);
  NeoHookean m;
  m.poisson_ratio = 0.5;
  EXPECT_THROW(m.validate(), vsph::Error);
  m = NeoHookean{};
  m.youngs_modulus = -1;
  EXPECT_THROW(m.validate(), vsph::Error);
}

// The law's J^(-2/3) (a Newton iteration near J = 1) against std::pow: within 1e-15.
TEST(NeoHookean, PowMinusTwoThirdsEqualsStdPow) {
  for (double J = 0.4; J < 2.5; J += 1.3e-4)
    ASSERT_LT(rel(pow_minus_two_thirds(J), std::pow(J, -2.0 / 3.0)), 1e-15) << J;
  // finely across the switch from two Newton steps to three (|J - 1| = 0.02) and near 1
  for (double J = 0.97; J < 1.03; J += 1.1e-6)
    ASSERT_LT(rel(pow_minus_two_thirds(J), std::pow(J, -2.0 / 3.0)), 1e-15) << J;
}

// P = alpha F + beta cof F (the TL-SPH loop's form) is eq. (4) as first_piola writes it.
TEST(NeoHookean, PiolaCoefficientsGiveTheFirstPiolaStress) {
  const NeoHookean m = leaflet();
  Mat3 F;
  F << 1.08, 0.05, -0.02, 0.01, 0.95, 0.04, -0.03, 0.02, 1.01;
  const double J = F.determinant();
  const Mat3 cof = J * F.inverse().transpose();
  double alpha = 0.0, beta = 0.0;
  m.piola_coefficients(J, F.squaredNorm(), alpha, beta);
  const Mat3 P = m.first_piola(F);
  EXPECT_LT((alpha * F + beta * cof - P).norm(), 1e-12 * P.norm());
}
