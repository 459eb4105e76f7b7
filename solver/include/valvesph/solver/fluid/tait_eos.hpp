// Tait equation of state for weakly compressible SPH (Monaghan 1994; Batchelor 1967).
#pragma once
#include <cmath>

namespace vsph::solver::fluid {

struct TaitEos {
  double rho0 = 1000.0, c0 = 10.0, gamma = 7.0;
  double p0 = 0.0;  // background pressure added to every particle
  double B() const { return c0 * c0 * rho0 / gamma; }
  // p = B [(rho/rho0)^gamma - 1] + p0, B = c0^2 rho0 / gamma
  double pressure(double rho) const { return B() * (std::pow(rho / rho0, gamma) - 1.0) + p0; }
  /// The density that gives pressure p (inverse of pressure()).
  double density(double p) const { return rho0 * std::pow((p - p0) / B() + 1.0, 1.0 / gamma); }
  // c = c0 (rho/rho0)^((gamma-1)/2)
  double sound_speed(double rho) const { return c0 * std::pow(rho / rho0, 0.5 * (gamma - 1.0)); }
};

}  // namespace vsph::solver::fluid
