#include "valvesph/structure/neo_hookean.hpp"

#include <cmath>

#include "valvesph/core/check.hpp"
#include "valvesph/core/stress.hpp"

namespace vsph::structure {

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

Mat3 NeoHookean::cauchy(const Mat3& F) const { return cauchy_stress(F, first_piola(F)); }

}  // namespace vsph::structure
