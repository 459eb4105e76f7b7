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

// One pass over each pair once (half_pairs.hpp); Shifted: periodic images, Stress/Visc: which
// terms. With g_ij = B_i^-T w_ij and g_ji = -B_j^-T w_ij (w_ij = grad_i W_ij uncorrected) the
// pair's force on i is V_i V_j [(PB_i + PB_j) - Pi_ij (CB_i + CB_j)] w_ij, PB = P B^-T and
// CB = J F^-T B^-T, and j gets its negative: one evaluation per pair, momentum conserved to
// round-off. Block b sums into its own accumulators (one thread each), merged in block order.
template <bool Shifted, bool Stress, bool Visc>
void internal_forces(SolidBody& b, const ArtificialViscosity& av) {
  HalfPairs& hp = b.half;
  const double eps = 0.01 * av.h * av.h, h = av.h, rho0 = av.rho0, beta = av.beta;
  const double lin = -av.alpha * av.c;
  const size_t nb = hp.block.size() - 1;
  solver::parallel_for(
      0, nb,
      [&](size_t blk) {
        const int32_t s = hp.block[blk], e = hp.block[blk + 1];
        V4* __restrict acc = hp.acc[blk].data();
        std::fill(hp.acc[blk].begin(), hp.acc[blk].end(), V4{});
        for (int32_t i = s; i < e; ++i) {
          const V4* pbi = b.PB[size_t(i)].c;
          const V4* cbi = b.CB[size_t(i)].c;
          const double* __restrict xi = b.x[size_t(i)].data();
          const double* __restrict vi = b.v[size_t(i)].data();
          V4 fi = acc[i - s];
          for (int32_t k = hp.offset[size_t(i)]; k < hp.offset[size_t(i) + 1]; ++k) {
            const int32_t j = hp.j[size_t(k)];
            const double* c = &hp.c[3 * size_t(k)];
            const V4 c0 = simd::splat(c[0]), c1 = simd::splat(c[1]), c2 = simd::splat(c[2]);
            V4 q{};
            // Mitral SPH paper eq. (2): rho0 a_i = sum_j V_j (P_i g_ij - P_j g_ji) (stress part)
            if constexpr (Stress) {
              const V4* pbj = b.PB[size_t(j)].c;
              q = (pbi[0] + pbj[0]) * c0 + (pbi[1] + pbj[1]) * c1 + (pbi[2] + pbj[2]) * c2;
            }
            if constexpr (Visc) {
              const double* __restrict xj = b.x[size_t(j)].data();
              const double* __restrict vj = b.v[size_t(j)].data();
              double d0 = xj[0] - xi[0], d1 = xj[1] - xi[1], d2 = xj[2] - xi[2];
              if constexpr (Shifted) {
                const double* sh = &hp.shift[3 * size_t(k)];
                d0 += sh[0];
                d1 += sh[1];
                d2 += sh[2];
              }
              const double vd = (vj[0] - vi[0]) * d0 + (vj[1] - vi[1]) * d1 + (vj[2] - vi[2]) * d2;
              const double vx = std::min(vd, 0.0);  // approaching pairs only
              // Monaghan (1992) artificial viscosity, the Pi_0ij of mitral SPH paper eq. (2),
              // pushed forward with J F^-T: Pi_ij (CB_i + CB_j) grad_i W_ij
              const double mu = h * vx / (d0 * d0 + d1 * d1 + d2 * d2 + eps);
              const double pij = rho0 * (lin * mu + beta * mu * mu);
              const V4* cbj = b.CB[size_t(j)].c;
              q -= simd::splat(pij) *
                   ((cbi[0] + cbj[0]) * c0 + (cbi[1] + cbj[1]) * c1 + (cbi[2] + cbj[2]) * c2);
            }
            fi += q;
            acc[j - s] -= q;
          }
          acc[i - s] = fi;
        }
      },
      2);
  // each particle: its block's sum, then the earlier blocks' pairs reaching it, in block order
  solver::parallel_for(0, b.size(), [&](size_t p) {
    const size_t bp = size_t(std::upper_bound(hp.block.begin(), hp.block.end(), int32_t(p)) -
                             hp.block.begin()) - 1;
    V4 f = hp.acc[bp][p - size_t(hp.block[bp])];
    for (size_t q = 0; q < bp; ++q)
      if (int32_t(p) < hp.reach[q]) f += hp.acc[q][p - size_t(hp.block[q])];
    b.force[p] += Vec3(f[0], f[1], f[2]);
  });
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
