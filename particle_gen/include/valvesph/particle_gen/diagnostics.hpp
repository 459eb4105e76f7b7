// Quality figures of a particle set: smallest distances, kernel sums near walls.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "valvesph/core/kernel.hpp"
#include "valvesph/particle_gen/geometry.hpp"

namespace vsph::pgen {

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
