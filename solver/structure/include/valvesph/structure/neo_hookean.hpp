// Compressible neo-Hookean solid as a pure function of the deformation gradient F.
#pragma once
#include <Eigen/Dense>

namespace vsph::structure {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

/// J^(-2/3) for J > 0 (Newton iteration near J = 1, std::pow elsewhere).
double pow_minus_two_thirds(double J);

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
  void piola_coefficients(double J, double trC, double& alpha, double& beta) const;
  /// Cauchy stress sigma = P F^T / J.
  Mat3 cauchy(const Mat3& F) const;
};

}  // namespace vsph::structure
