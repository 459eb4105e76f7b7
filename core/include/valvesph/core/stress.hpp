// Cauchy stress from the solid's F and P, and its largest principal value: one definition
// for the solver's run summary, the metrics stage and the report.
#pragma once
#include <Eigen/Core>

namespace vsph {

/// A row-major 9-vector (the results layout of 3x3 fields) as a matrix.
Eigen::Matrix3d mat3_row_major(const double* v);

/// Cauchy stress sigma = P F^T / J, J = det F (Bonet & Wood, Nonlinear Continuum Mechanics
/// for FEA: P = J sigma F^-T); throws if J <= 0.
Eigen::Matrix3d cauchy_stress(const Eigen::Matrix3d& F, const Eigen::Matrix3d& P);

/// Largest eigenvalue of the symmetric part 0.5 (sigma + sigma^T).
double max_principal_stress(const Eigen::Matrix3d& sigma);

}  // namespace vsph
