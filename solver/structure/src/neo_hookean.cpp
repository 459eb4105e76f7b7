#include "valvesph/structure/neo_hookean.hpp"

#include <cmath>

#include "valvesph/core/check.hpp"

namespace vsph::structure {

double pow_minus_two_thirds(double J) {
  const double e = J - 1.0;
  if (!(std::abs(e) < 0.3)) return std::pow(J, -2.0 / 3.0);
  // y = J^(-1/3) from its Taylor series to e^2 (relative error r <= (14/81) |e|^3), then
  // Newton on y^-3 = J, r -> -2 r^2 each step: at |e| < 0.02 (r 1.4e-6) two steps reach 3e-23,
  // up to |e| = 0.3 (r 4.7e-3) three reach 3e-17; J^(-2/3) = y^2, within 1e-15 of std::pow.
  // Multiplications only: the chain's latency, not its operations, is what a particle waits for.
  double y = 1.0 + e * (-1.0 / 3.0 + e * (2.0 / 9.0));
  const int steps = std::abs(e) < 0.02 ? 2 : 3;
  for (int k = 0; k < steps; ++k) y = y * (4.0 - J * y * y * y) * (1.0 / 3.0);
  return y * y;
}

double NeoHookean::sound_speed() const {
  return std::sqrt((bulk_modulus() + 4.0 / 3.0 * shear_modulus()) / density);
}

void NeoHookean::validate() const {
  VSPH_CHECK(youngs_modulus > 0.0, "youngs_modulus must be > 0, got " << youngs_modulus);
  VSPH_CHECK(poisson_ratio > -1.0 && poisson_ratio < 0.5,
             "poisson_ratio must be in (-1, 0.5), got " << poisson_ratio);
  VSPH_CHECK(density > 0.0, "density must be > 0, got " << density);
}

Mat3 NeoHookean::first_piola(const Mat3& F) const {
  const double J = F.determinant();
  VSPH_CHECK(J > 0.0, "neo-Hookean: det F = " << J << " <= 0 (particle inverted)");
  return first_piola(F, J, F.inverse().transpose());
}

Mat3 NeoHookean::first_piola(const Mat3& F, double J, const Mat3& FinvT) const {
  const double mu = shear_modulus(), K = bulk_modulus();
  // Mitral SPH paper eq. (4): P = mu J^(-2/3) (F - tr(F F^T)/3 F^-T) + K (J - 1) J F^-T
  return mu * pow_minus_two_thirds(J) * (F - (F.squaredNorm() / 3.0) * FinvT) +
         K * (J - 1.0) * J * FinvT;
}

void NeoHookean::piola_coefficients(double J, double trC, double& alpha, double& beta) const {
  // eq. (4) with F^-T = cof F / J
  alpha = shear_modulus() * pow_minus_two_thirds(J);
  // tr(C) / 3J first: the division runs beside J^(-2/3) instead of after it
  beta = bulk_modulus() * (J - 1.0) - alpha * (trC / (3.0 * J));
}

Mat3 NeoHookean::cauchy(const Mat3& F) const {
  return first_piola(F) * F.transpose() / F.determinant();
}

}  // namespace vsph::structure
