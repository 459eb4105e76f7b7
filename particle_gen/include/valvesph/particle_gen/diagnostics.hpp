// Quality figures of a particle set: smallest distances, kernel sums near walls.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "valvesph/particle_gen/geometry.hpp"

namespace vsph::pgen {

/// Wendland C2 kernel in 3D (Wendland 1995; the aortic FSI paper's eq. 4 kernel):
/// W(q) = 21 / (16 pi h^3) (1 - q/2)^4 (2q + 1) for q = r/h <= 2.
inline double wendland_c2(double r, double h) {
  const double q = r / h;
  if (q >= 2) return 0;
  const double a = 1 - 0.5 * q;
  return 21.0 / (16.0 * M_PI * h * h * h) * a * a * a * a * (2 * q + 1);
}

/// dW/dr of the Wendland C2 kernel: -5 alpha q (1 - q/2)^3 / h.
inline double wendland_c2_dr(double r, double h) {
  const double q = r / h;
  if (q >= 2) return 0;
  const double a = 1 - 0.5 * q;
  return -5.0 * 21.0 / (16.0 * M_PI * h * h * h) * q * a * a * a / h;
}

struct KernelSums {
  double min = 0, max = 0, mean = 0;
  size_t count = 0;  // particles evaluated
};

/// Shepard sums sum_j V_j W(|x_i - x_j|, h) at each `at` point over `points` with `volumes`.
std::vector<double> kernel_sums(const std::vector<Vec3>& at, const std::vector<Vec3>& points,
                                const std::vector<double>& volumes, double h);

KernelSums summarise(const std::vector<double>& sums);

/// What to change where a near-wall kernel sum is off by more than 5 %, from the nearest
/// opening's spacings across: a finer particles.spacing_mm below 8 across (a thin branch),
/// else not the spacing but the wall there or longer fluid relaxation.
std::string near_wall_sum_advice(double across, int relaxation_iterations);

}  // namespace vsph::pgen
