#include "valvesph/structure/tlsph_deformation.hpp"

#include "valvesph/core/check.hpp"
#include "valvesph/solver/parallel.hpp"
#include "valvesph/structure/pair_simd.hpp"

namespace vsph::structure {
namespace {

template <bool Shifted>
void deformation(SolidBody& body, const NeoHookean& material, long& bad) {
  // positions as padded registers: one aligned load per neighbour in the pair loop
  std::vector<simd::V4>& xp = body.x_padded;
  xp.resize(body.size());
  solver::parallel_for(0, body.size(),
                       [&](size_t i) { xp[i] = simd::load3(body.x[i].data()); });
  solver::parallel_for(
      0, body.size(),
      [&](size_t i) {
        // Mitral SPH paper eq. (3): F_i = sum_j V_j x_ij (x) B_i^-1 grad W_ij, with the
        // correction B_i^-1 taken out of the sum: F_i = (sum_j x_ij (x) a_ij) B_i^-1
        // G's three columns in SIMD registers (pair_simd.hpp), one multiply and add per lane
        // and pair as in scalar code: g_c += x_ij a_k[c]
        using simd::V4;
        V4 g0{}, g1{}, g2{};
        const V4 xi = xp[i];
        for (int32_t k = body.offset[i]; k < body.offset[i + 1]; ++k) {
          const double* a = &body.pair_a[3 * size_t(k)];
          V4 d = xp[size_t(body.pair_j[k])] - xi;
          if constexpr (Shifted) d += simd::load3(body.pairs[k].shift.data());
          g0 += d * simd::splat(a[0]);
          g1 += d * simd::splat(a[1]);
          g2 += d * simd::splat(a[2]);
        }
        const double g[9] = {g0[0], g0[1], g0[2], g1[0], g1[1], g1[2], g2[0], g2[1], g2[2]};
        const Mat3 G = Eigen::Map<const Mat3>(g);
        const Mat3 F = G * body.BinvT[i].transpose();
        const double J = F.determinant();
        body.F[i] = F;
        if (!(J > 0.0)) {
#pragma omp critical
          bad = long(i);
          return;
        }
        const Mat3 FinvT = F.inverse().transpose();
        body.cofactor[i] = J * FinvT;
        body.P[i] = material.first_piola(F, J, FinvT);
        // the per-particle halves of the pair terms (tlsph_stress_force.cpp)
        body.PB[i] = simd::columns(body.P[i] * body.BinvT[i]);
        body.CB[i] = simd::columns(body.cofactor[i] * body.BinvT[i]);
      },
      solver::kParallelMinNeighbourLoop);
}

}  // namespace

void update_deformation(SolidBody& body, const NeoHookean& material) {
  long bad = -1;
  if (body.shifted)
    deformation<true>(body, material, bad);
  else
    deformation<false>(body, material, bad);
  VSPH_CHECK(bad < 0, "TL-SPH: particle "
                          << bad << " inverted (det F = " << body.F[std::max(bad, 0L)].determinant()
                          << "); reduce the time step or the load");
}

}  // namespace vsph::structure
