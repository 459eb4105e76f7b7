#include "valvesph/structure/tlsph_stress_force.hpp"

// Also implements add_artificial_viscosity (artificial_viscosity_monaghan.hpp): same pair loop.

#include <algorithm>
#include <cmath>
#include <vector>

#include "valvesph/solver/parallel.hpp"
#include "valvesph/structure/pair_simd.hpp"

namespace vsph::structure {
namespace {

using simd::V4;

// The constants of Pi_ij below, taken out of the pair loop.
struct ViscosityConstants {
  explicit ViscosityConstants(const ArtificialViscosity& av)
      : h(av.h), eps(0.01 * av.h * av.h), rho0(av.rho0), lin(-av.alpha * av.c), beta(av.beta) {}
  double h, eps, rho0, lin, beta;
};

// Monaghan (1992) artificial viscosity, the Pi_0ij of mitral SPH paper eq. (2), of a pair
// with v_ij . x_ij = vd and |x_ij|^2 = dd (approaching pairs only; T: one pair or four lanes):
// Pi = rho0 (-alpha c mu + beta mu^2), mu = h min(vd, 0) / (dd + 0.01 h^2).
template <class T>
T monaghan(T vd, T dd, const ViscosityConstants& k) {
  const T vx = simd::min0(vd);
  const T mu = k.h * vx / (dd + k.eps);
  return k.rho0 * (k.lin * mu + k.beta * mu * mu);
}

// One pass over each pair once (half_pairs.hpp); Shifted: periodic images, Stress/Visc: which
// terms. With g_ij = B_i^-T w_ij and g_ji = -B_j^-T w_ij (w_ij = grad_i W_ij uncorrected) the
// pair's force on i is V_i V_j [(PB_i + PB_j) - Pi_ij (CB_i + CB_j)] w_ij, PB = P B^-T and
// CB = J F^-T B^-T, and j gets its negative: one evaluation per pair, momentum conserved to
// round-off. Block b sums into its own accumulators (one thread each), merged in block order.
template <bool Shifted, bool Stress, bool Visc>
void internal_forces(SolidBody& b, const ArtificialViscosity& av) {
  HalfPairs& hp = b.half;
  const ViscosityConstants visc{av};
  const size_t nb = hp.block.size() - 1;
  // positions and velocities as padded registers for the viscosity
  std::vector<V4>&xp = b.x_padded, &vp = b.v_padded;
  if constexpr (Visc) {
    xp.resize(b.size());
    vp.resize(b.size());
    solver::parallel_for(0, b.size(), [&](size_t i) {
      xp[i] = simd::load3(b.x[i].data());
      vp[i] = simd::load3(b.v[i].data());
    });
  }
  solver::parallel_for(
      0, nb,
      [&](size_t blk) {
        const int32_t s = hp.block[blk], e = hp.block[blk + 1];
        V4* __restrict acc = hp.acc[blk].data();
        std::fill(hp.acc[blk].begin(), hp.acc[blk].end(), V4{});
        std::vector<double> pi(Visc ? size_t(hp.max_pairs) : 0);
        // local copies: values in registers, not reloaded after each store to acc (which the
        // compiler cannot prove does not alias them)
        const ViscosityConstants k_visc = visc;
        for (int32_t i = s; i < e; ++i) {
          const simd::Columns3 pbi = b.PB[size_t(i)], cbi = b.CB[size_t(i)];
          const int32_t k0 = hp.offset[size_t(i)], k1 = hp.offset[size_t(i) + 1];
          if constexpr (Visc) {
            // The viscosity's scalar first, in its own loop, four pairs per register (one
            // division for four; each lane does what the scalar tail does for one pair).
            const V4 xi = xp[size_t(i)], vi = vp[size_t(i)];
            const auto pair_terms = [&](int32_t k, V4& vd, V4& dd) {
              const size_t j = size_t(hp.j[size_t(k)]);
              V4 d = xp[j] - xi;
              if constexpr (Shifted) d += simd::load3(&hp.shift[3 * size_t(k)]);
              vd = (vp[j] - vi) * d;  // summed over the lanes below: v_ij . x_ij (lane 3 is 0)
              dd = d * d;
            };
            int32_t k = k0;
            for (; k + 4 <= k1; k += 4) {
              V4 vd[4], dd[4];
              for (int l = 0; l < 4; ++l) pair_terms(k + l, vd[l], dd[l]);
              const V4 p = monaghan(simd::sum4_by_lane(vd), simd::sum4_by_lane(dd), k_visc);
              for (int l = 0; l < 4; ++l) pi[size_t(k - k0 + l)] = p[l];
            }
            for (; k < k1; ++k) {
              V4 vd, dd;
              pair_terms(k, vd, dd);
              pi[size_t(k - k0)] = monaghan(simd::sum4(vd), simd::sum4(dd), k_visc);
            }
          }
          V4 fi{};
          for (int32_t k = k0; k < k1; ++k) {
            const int32_t j = hp.j[size_t(k)];
            const double* c = &hp.c[3 * size_t(k)];
            const V4 c0 = simd::splat(c[0]), c1 = simd::splat(c[1]), c2 = simd::splat(c[2]);
            V4 q{};
            // Mitral SPH paper eq. (2): rho0 a_i = sum_j V_j (P_i g_ij - P_j g_ji) (stress part)
            if constexpr (Stress) {
              const V4* pbj = b.PB[size_t(j)].c;
              q = (pbi.c[0] + pbj[0]) * c0 + (pbi.c[1] + pbj[1]) * c1 + (pbi.c[2] + pbj[2]) * c2;
            }
            // the viscosity pushed forward with J F^-T: Pi_ij (CB_i + CB_j) grad_i W_ij
            if constexpr (Visc) {
              const V4* cbj = b.CB[size_t(j)].c;
              q -= simd::splat(pi[size_t(k - k0)]) *
                   ((cbi.c[0] + cbj[0]) * c0 + (cbi.c[1] + cbj[1]) * c1 + (cbi.c[2] + cbj[2]) * c2);
            }
            fi += q;
            acc[j - s] -= q;
          }
          acc[i - s] += fi;  // after the loop: a periodic self-image (j == i) cancels
        }
      },
      2);
  solver::parallel_for(
      0, nb,
      [&](size_t blk) {
        for (int32_t p = hp.block[blk]; p < hp.block[blk + 1]; ++p) {
          const V4 f = merged(hp, blk, p);
          b.force[size_t(p)] += Vec3(f[0], f[1], f[2]);
        }
      },
      2);
}

template <bool Stress, bool Visc>
void dispatch(SolidBody& b, const ArtificialViscosity& av) {
  if (!b.half.shift.empty())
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
