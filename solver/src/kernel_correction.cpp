#include "valvesph/solver/kernel_correction.hpp"

#include <cmath>

#include "valvesph/solver/parallel.hpp"

namespace vsph::solver {

bool invert3(const double* m, double* out, double eps) {
  double c00 = m[4] * m[8] - m[5] * m[7], c01 = m[5] * m[6] - m[3] * m[8],
         c02 = m[3] * m[7] - m[4] * m[6];
  double det = m[0] * c00 + m[1] * c01 + m[2] * c02;
  if (!(std::fabs(det) > eps)) return false;
  double id = 1.0 / det;
  out[0] = c00 * id;
  out[1] = (m[2] * m[7] - m[1] * m[8]) * id;
  out[2] = (m[1] * m[5] - m[2] * m[4]) * id;
  out[3] = c01 * id;
  out[4] = (m[0] * m[8] - m[2] * m[6]) * id;
  out[5] = (m[2] * m[3] - m[0] * m[5]) * id;
  out[6] = c02 * id;
  out[7] = (m[1] * m[6] - m[0] * m[7]) * id;
  out[8] = (m[0] * m[4] - m[1] * m[3]) * id;
  return true;
}

void kernel_gradient_correction(const CellGrid& grid, const WendlandC2& kernel, const double* pos,
                                const double* volume, size_t begin, size_t end, BodyMask mask,
                                double* L, double min_det) {
  parallel_for(begin, end, [&](size_t i) {
    double A[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    grid.for_each_neighbour(pos + 3 * i, pos, mask, i,
                            [&](size_t j, double dx, double dy, double dz, double r2) {
                              // A_ab = sum V_j (grad W)_a (x_j - x_i)_b = -sum V_j F dx_a dx_b
                              double f = -volume[j] * kernel.grad_factor(std::sqrt(r2));
                              double d[3] = {dx, dy, dz};
                              for (int a = 0; a < 3; ++a)
                                for (int b = 0; b < 3; ++b) A[3 * a + b] += f * d[a] * d[b];
                            });
    double* out = L + 9 * i;
    if (!invert3(A, out, min_det))
      for (int k = 0; k < 9; ++k) out[k] = (k % 4 == 0) ? 1.0 : 0.0;
  });
}

}  // namespace vsph::solver
