#include "valvesph/structure/tlsph_stress_force.hpp"

// Also implements add_artificial_viscosity (artificial_viscosity_monaghan.hpp): same pair loop.

#include <algorithm>
#include <cmath>
#include <vector>

#include "valvesph/solver/parallel.hpp"

namespace vsph::structure {
namespace {

// One pass over the compact pairs; Shifted: periodic images, Stress/Visc: which terms. With
// g_ij = B_i^-T w_ij and g_ji = -B_j^-T w_ij (w_ij = grad_i W_ij uncorrected, a_ij = V_j w_ij):
// sum_j V_j (P_i g_ij - P_j g_ji) = PB_i sum_j a_ij + sum_j PB_j a_ij, PB = P B^-T, and the
// viscosity's C_i g_ij - C_j g_ji likewise with CB = J F^-T B^-T: one 3x3 product per pair
// and term instead of two, and no corrected gradients to stream.
template <bool Shifted, bool Stress, bool Visc>
void internal_forces(SolidBody& b, const ArtificialViscosity& av) {
  const double eps = 0.01 * av.h * av.h, h = av.h, rho0 = av.rho0, beta = av.beta;
  const double lin = -av.alpha * av.c;
  solver::parallel_for(
      0, b.size(),
      [&](size_t i) {
        const int32_t k0 = b.offset[i], k1 = b.offset[i + 1];
        // Pi_ij of every pair first, in two loops: a gather of v_ij . x_ij and |x_ij|^2, then a
        // branch-free, vectorisable pass over contiguous arrays (a branch on approaching pairs
        // mispredicted about half the time; the constants are local copies, not reloaded
        // through the closure after every store)
        thread_local std::vector<double> Pi, R2;
        if constexpr (Visc) {
          const size_t n = size_t(k1 - k0);
          Pi.resize(n);
          R2.resize(n);
          double* __restrict vd = Pi.data();
          double* __restrict r2 = R2.data();
          const double *xi = b.x[i].data(), *vi = b.v[i].data();
          for (int32_t k = k0; k < k1; ++k) {
            const int32_t j = b.pair_j[k];
            const double *xj = b.x[j].data(), *vj = b.v[j].data();
            double d[3] = {xj[0] - xi[0], xj[1] - xi[1], xj[2] - xi[2]};
            if constexpr (Shifted)
              for (int r = 0; r < 3; ++r) d[r] += b.pairs[k].shift[r];
            vd[k - k0] = (vj[0] - vi[0]) * d[0] + (vj[1] - vi[1]) * d[1] + (vj[2] - vi[2]) * d[2];
            r2[k - k0] = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
          }
          const double hl = h, el = eps, ll = lin, bl = beta, rl = rho0;
          for (size_t q = 0; q < n; ++q) {
            const double vx = vd[q] < 0.0 ? vd[q] : 0.0;  // approaching pairs only
            // Monaghan (1992) artificial viscosity, the Pi_0ij of mitral SPH paper eq. (2)
            const double mu = hl * vx / (r2[q] + el);
            vd[q] = rl * (ll * mu + bl * mu * mu);
          }
        }
        // plain scalar accumulators: Eigen's 3x3 products spilled them to the stack
        double fs[3] = {0, 0, 0}, fv[3] = {0, 0, 0}, u[3] = {0, 0, 0};
        const double* pi = Pi.data();
        for (int32_t k = k0; k < k1; ++k) {
          const int32_t j = b.pair_j[k];
          const double* a = &b.pair_a[3 * size_t(k)];
          // Mitral SPH paper eq. (2): rho0 a_i = sum_j V_j (P_i g_ij - P_j g_ji) (stress part)
          if constexpr (Stress) {
            const double* m = b.PB[j].data();
            for (int r = 0; r < 3; ++r) fs[r] += m[r] * a[0] + m[3 + r] * a[1] + m[6 + r] * a[2];
          }
          // the viscosity pushed forward with J F^-T: Pi_ij (CB_i + CB_j) grad_i W_ij
          if constexpr (Visc) {
            const double pk = pi[k - k0];
            const double p[3] = {pk * a[0], pk * a[1], pk * a[2]};
            const double* m = b.CB[j].data();
            for (int r = 0; r < 3; ++r) {
              u[r] += p[r];
              fv[r] += m[r] * p[0] + m[3 + r] * p[1] + m[6 + r] * p[2];
            }
          }
        }
        const Vec3 Fs(fs[0], fs[1], fs[2]), Fv(fv[0], fv[1], fv[2]), U(u[0], u[1], u[2]);
        Vec3 f = Vec3::Zero();
        if constexpr (Stress) f = b.PB[i] * b.grad_sum[i] + Fs;
        if constexpr (Visc) f -= b.CB[i] * U + Fv;
        b.force[i] += b.volume[i] * f;
      },
      solver::kParallelMinNeighbourLoop);
}

template <bool Stress, bool Visc>
void dispatch(SolidBody& b, const ArtificialViscosity& av) {
  if (b.shifted)
    internal_forces<true, Stress, Visc>(b, av);
  else
    internal_forces<false, Stress, Visc>(b, av);
}

}  // namespace

void add_stress_force(SolidBody& body) { dispatch<true, false>(body, ArtificialViscosity{}); }

void add_internal_forces(SolidBody& body, const ArtificialViscosity& av) {
  if (av.alpha > 0.0 || av.beta > 0.0)
    dispatch<true, true>(body, av);
  else
    dispatch<true, false>(body, av);
}

void add_artificial_viscosity(SolidBody& body, const ArtificialViscosity& av) {
  if (av.alpha > 0.0 || av.beta > 0.0) dispatch<false, true>(body, av);
}

}  // namespace vsph::structure
