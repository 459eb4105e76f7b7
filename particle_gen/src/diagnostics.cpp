#include "valvesph/particle_gen/diagnostics.hpp"

#include <algorithm>
#include <cmath>

#include "valvesph/particle_gen/cell_list.hpp"

namespace vsph::pgen {

std::vector<double> kernel_sums(const std::vector<Vec3>& at, const std::vector<Vec3>& points,
                                const std::vector<double>& volumes, double h) {
  CellList cl(points, 2 * h);
  std::vector<double> s(at.size(), 0.0);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < long(at.size()); ++i) {
    double acc = 0;
    cl.for_neighbours(at[i], 2 * h, [&](uint32_t j, double d2) {
      acc += volumes[j] * wendland_c2(std::sqrt(d2), h);
    });
    s[i] = acc;
  }
  return s;
}

KernelSums summarise(const std::vector<double>& sums) {
  KernelSums k;
  k.count = sums.size();
  if (sums.empty()) return k;
  k.min = *std::min_element(sums.begin(), sums.end());
  k.max = *std::max_element(sums.begin(), sums.end());
  double a = 0;
  for (double v : sums) a += v;
  k.mean = a / double(sums.size());
  return k;
}

}  // namespace vsph::pgen
