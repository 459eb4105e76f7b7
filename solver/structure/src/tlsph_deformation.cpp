#include "valvesph/structure/tlsph_deformation.hpp"

#include "valvesph/core/check.hpp"
#include "valvesph/solver/parallel.hpp"
#include "valvesph/structure/pair_simd.hpp"

namespace vsph::structure {
namespace {

using simd::V4;

// P = alpha F + beta cof F (neo-Hookean eq. 4 without an inverse, NeoHookean::piola_coefficients)
// from F's columns and their cofactor; false if J = det F <= 0.
bool piola_coefficients(const NeoHookean& material, const simd::Columns3& F,
                        const simd::Columns3& C, double& alpha, double& beta) {
  const double J = simd::dot3(F.c[0], C.c[0]);
  if (!(J > 0.0)) return false;
  const double trC =
      simd::dot3(F.c[0], F.c[0]) + simd::dot3(F.c[1], F.c[1]) + simd::dot3(F.c[2], F.c[2]);
  material.piola_coefficients(J, trC, alpha, beta);
  return true;
}

template <bool Shifted>
void deformation(SolidBody& body, const NeoHookean& material, long& bad) {
  // positions as padded registers: one aligned load per neighbour in the pair loop
  std::vector<simd::V4>& xp = body.x_padded;
  xp.resize(body.size());
  solver::parallel_for(0, body.size(), [&](size_t i) { xp[i] = simd::load3(body.x[i].data()); });
  solver::parallel_for(
      0, body.size(),
      [&](size_t i) {
        // Mitral SPH paper eq. (3): F_i = sum_j V_j x_ij (x) B_i^-1 grad W_ij, with the
        // correction B_i^-1 taken out of the sum: F_i = (sum_j x_ij (x) a_ij) B_i^-1
        // G's three columns in SIMD registers (pair_simd.hpp), one multiply and add per lane
        // and pair as in scalar code: g_c += x_ij a_k[c]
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
        // F = G B^-1, its cofactor J F^-T (columns: cross products of F's columns), J, and
        // P = alpha F + beta J F^-T (neo-Hookean eq. 4, NeoHookean::piola_coefficients)
        const Mat3& BT = body.BinvT[i];
        simd::Columns3 F;
        for (int c = 0; c < 3; ++c)
          F.c[c] =
              g0 * simd::splat(BT(c, 0)) + g1 * simd::splat(BT(c, 1)) + g2 * simd::splat(BT(c, 2));
        body.F[i] = simd::matrix(F);
        const simd::Columns3 C = simd::cofactor(F);
        double alpha, beta;
        if (!piola_coefficients(material, F, C, alpha, beta)) {
#pragma omp critical
          bad = long(i);
          return;
        }
        // P itself is not stored (first_piola below recomputes it): only the per-particle
        // halves of the pair terms (tlsph_stress_force.cpp), P B^-T and J F^-T B^-T
        const V4 al = simd::splat(alpha), be = simd::splat(beta);
        const simd::Columns3 FB = simd::times(F, BT);
        body.CB[i] = simd::times(C, BT);
        for (int c = 0; c < 3; ++c) body.PB[i].c[c] = al * FB.c[c] + be * body.CB[i].c[c];
      },
      solver::kParallelMinNeighbourLoop);
}

}  // namespace

Mat3 first_piola(const NeoHookean& material, const Mat3& F) {
  const simd::Columns3 Fc = simd::columns(F), C = simd::cofactor(Fc);
  double alpha, beta;
  VSPH_CHECK(piola_coefficients(material, Fc, C, alpha, beta),
             "neo-Hookean: det F = " << F.determinant() << " <= 0 (particle inverted)");
  simd::Columns3 P;
  for (int c = 0; c < 3; ++c) P.c[c] = simd::splat(alpha) * Fc.c[c] + simd::splat(beta) * C.c[c];
  return simd::matrix(P);
}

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
