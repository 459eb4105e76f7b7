#include "valvesph/particle_gen/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "valvesph/particle_gen/cell_list.hpp"

namespace vsph::pgen {

std::vector<double> kernel_sums(const std::vector<Vec3>& at, const std::vector<Vec3>& points,
                                const std::vector<double>& volumes, double h) {
  CellList cl(points, 2 * h);
  const WendlandC2 kernel(h);
  std::vector<double> s(at.size(), 0.0);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < long(at.size()); ++i) {
    double acc = 0;
    cl.for_neighbours(at[i], 2 * h,
                      [&](uint32_t j, double d2) { acc += volumes[j] * kernel.w(std::sqrt(d2)); });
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

std::string near_wall_sum_advice(double across, int relaxation_iterations) {
  // The aorta phantom's 8 mm carotid: 5.3 spacings across give sums down to 0.91, 8 give
  // sums within 5 % of 1 (tests/particle_gen/test_stage.cpp, AortaPhantom).
  const double enough_across = 8;
  std::ostringstream w;
  if (across < enough_across)
    w << "fewer than " << enough_across << " spacings across: a finer particles.spacing_mm "
      << "resolves a branch this thin";
  else
    w << "not thin, so the spacing is not the cause: look at lumen.vtp there for a sharp edge "
      << "or fold of the wall, or relax the fluid longer "
      << "(particles.aorta.fluid_relaxation_iterations, now " << relaxation_iterations << ")";
  return w.str();
}

}  // namespace vsph::pgen
