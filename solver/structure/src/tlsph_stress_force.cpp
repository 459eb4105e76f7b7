#include "valvesph/structure/tlsph_stress_force.hpp"

// Also implements add_artificial_viscosity (artificial_viscosity_monaghan.hpp): same pair loop.

#include <algorithm>
#include <cmath>
#include <vector>

#include "valvesph/solver/parallel.hpp"
#include "valvesph/structure/pair_simd.hpp"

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
        using simd::V4;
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
          const V4 xi = simd::load3(b.x[i].data()), vi = simd::load3(b.v[i].data());
          for (int32_t k = k0; k < k1; ++k) {
            const int32_t j = b.pair_j[k];
            V4 d = simd::load3(b.x[j].data()) - xi;
            if constexpr (Shifted) d += simd::load3(b.pairs[k].shift.data());
            const V4 t = (simd::load3(b.v[j].data()) - vi) * d, s = d * d;
            vd[k - k0] = t[0] + t[1] + t[2];
            r2[k - k0] = s[0] + s[1] + s[2];
          }
          const double hl = h, el = eps, ll = lin, bl = beta, rl = rho0;
          for (size_t q = 0; q < n; ++q) {
            const double vx = vd[q] < 0.0 ? vd[q] : 0.0;  // approaching pairs only
            // Monaghan (1992) artificial viscosity, the Pi_0ij of mitral SPH paper eq. (2)
            const double mu = hl * vx / (r2[q] + el);
            vd[q] = rl * (ll * mu + bl * mu * mu);
          }
        }
        // accumulators in SIMD registers (pair_simd.hpp), each lane the scalar arithmetic;
        // m[c]: column c of the neighbour's 3x3, the fourth lane ignored
        V4 fs{}, fv{}, u{};
        const double* pi = Pi.data();
        for (int32_t k = k0; k < k1; ++k) {
          const int32_t j = b.pair_j[k];
          const double* a = &b.pair_a[3 * size_t(k)];
          const V4 a0 = simd::splat(a[0]), a1 = simd::splat(a[1]), a2 = simd::splat(a[2]);
          // Mitral SPH paper eq. (2): rho0 a_i = sum_j V_j (P_i g_ij - P_j g_ji) (stress part)
          if constexpr (Stress) {
            const V4* m = b.PB[j].c;
            fs += m[0] * a0 + m[1] * a1 + m[2] * a2;
          }
          // the viscosity pushed forward with J F^-T: Pi_ij (CB_i + CB_j) grad_i W_ij
          if constexpr (Visc) {
            const V4 pk = simd::splat(pi[k - k0]);
            const V4* m = b.CB[j].c;
            u += pk * simd::load3(a);
            fv += m[0] * (pk * a0) + m[1] * (pk * a1) + m[2] * (pk * a2);
          }
        }
        const Vec3 Fs(fs[0], fs[1], fs[2]), Fv(fv[0], fv[1], fv[2]), U(u[0], u[1], u[2]);
        Vec3 f = Vec3::Zero();
        if constexpr (Stress) f = simd::matrix(b.PB[i]) * b.grad_sum[i] + Fs;
        if constexpr (Visc) f -= simd::matrix(b.CB[i]) * U + Fv;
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
