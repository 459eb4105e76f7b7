// Compressible neo-Hookean solid as a pure function of the deformation gradient F.
#pragma once
#include <Eigen/Dense>
#include <cmath>

namespace vsph::structure {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

/// J^(-2/3) for J > 0 (Newton iteration near J = 1, std::pow elsewhere). Inline, as the law
/// below: the TL-SPH deformation pass evaluates them per particle and step.
inline double pow_minus_two_thirds(double J) {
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

/// Material constants; shear and bulk moduli follow from E and nu (isotropic linear limit).
struct NeoHookean {
  double youngs_modulus = 1.5e6;  // Pa, leaflets (mitral SPH paper, sect. 2.3)
  double poisson_ratio = 0.49;    // nearly incompressible leaflet tissue (same source)
  double density = 1100.0;        // kg/m^3

  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
  double bulk_modulus() const { return youngs_modulus / (3.0 * (1.0 - 2.0 * poisson_ratio)); }
  /// Longitudinal (P-wave) sound speed sqrt((K + 4/3 mu) / rho), the stiffest signal speed.
  double sound_speed() const;
  /// Throws vsph::Error unless E > 0, -1 < nu < 0.5 and rho > 0.
  void validate() const;

  /// First Piola-Kirchhoff stress P(F); throws if det F <= 0.
  Mat3 first_piola(const Mat3& F) const;
  /// The same from J = det F > 0 and F^-T already at hand (the TL-SPH loop has them).
  Mat3 first_piola(const Mat3& F, double J, const Mat3& FinvT) const;
  /// The same law as P = alpha F + beta cof F (cof F = J F^-T): alpha = mu J^(-2/3) and
  /// beta = K (J - 1) - alpha tr(F^T F) / (3 J), from J and tr(F^T F) = |F|^2 (the TL-SPH
  /// loop's form: no inverse).
  void piola_coefficients(double J, double trC, double& alpha, double& beta) const {
    // eq. (4) with F^-T = cof F / J; tr(C) / 3J first: the division runs beside J^(-2/3)
    alpha = shear_modulus() * pow_minus_two_thirds(J);
    beta = bulk_modulus() * (J - 1.0) - alpha * (trC / (3.0 * J));
  }
  /// Cauchy stress sigma = P F^T / J.
  Mat3 cauchy(const Mat3& F) const;
};

}  // namespace vsph::structure
