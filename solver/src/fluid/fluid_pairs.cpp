#include "fluid_pairs.hpp"

#include <algorithm>
#include <cmath>

#include "valvesph/solver/fluid/density_diffusion_fourtakas2019.hpp"
#include "valvesph/solver/fluid/viscosity_laminar_lo_shao2002.hpp"

// Each entry point also has an AVX2 clone, chosen at load time where the CPU has it (GCC
// function multiversioning); no FMA in either, so both round identically.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define VSPH_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define VSPH_CLONES
#endif

namespace vsph::solver::fluid {

namespace {

template <class T>
size_t padded(const PairBatch<T>& b) {
  constexpr size_t L = PairBatch<T>::kLanes;
  return (b.n + L - 1) / L * L;
}

template <class T>
T lane_sum(const T* v) {
  T s = v[0];
  for (size_t l = 1; l < PairBatch<T>::kLanes; ++l) s += v[l];
  return s;
}

// The pair terms of fluid_model.cpp (each formula as written there, per pair in the same
// operation order): continuity (aortic FSI paper eq. 5), pressure (eq. 7), Monaghan 1992
// artificial viscosity, Lo & Shao 2002 laminar viscosity, SPS stress, density diffusion.
template <class T, bool kArt, bool kLam, int kDiff, bool kSps>
[[gnu::always_inline]] inline PairSums<T> sums(const PairTerms<T>& c, const PairParticle<T>& pi,
                                               const PairBatch<T>& b) {
  using B = PairBatch<T>;
  constexpr size_t L = B::kLanes;
  alignas(64) T ax[L] = {}, ay[L] = {}, az[L] = {}, dr[L] = {}, dd[L] = {}, lx[L] = {}, ly[L] = {},
                lz[L] = {}, tr[L] = {};
  const T *DX = b.dx.data(), *DY = b.dy.data(), *DZ = b.dz.data(), *R2 = b.r2.data();
  const uint32_t* J = b.j.data();
  const T* pk = c.pack;
  const size_t end = padded(b);
  const T vix = pi.vx, viy = pi.vy, viz = pi.vz, rhoi = pi.rho, p_i = pi.p, inv_rhoi = pi.inv_rho;
  for (size_t k0 = 0; k0 < end; k0 += L) {
#pragma omp simd
    for (size_t l = 0; l < L; ++l) {
      const size_t k = k0 + l;
      const int o = static_cast<int>(J[k]) * static_cast<int>(kPack);  // 32-bit gather index
      const T dx = DX[k], dy = DY[k], dz = DZ[k], r2 = R2[k];
      const T a = std::max(T(0), T(1) - T(0.5) * std::sqrt(r2) * c.inv_h);
      const T F = c.cF * a * a * a;
      const T gx = F * dx, gy = F * dy, gz = F * dz;
      const T vx = vix - pk[o + kV], vy = viy - pk[o + kV + 1], vz = viz - pk[o + kV + 2];
      const T rhoj = pk[o + kRho], mj = pk[o + kM], Vj = pk[o + kVol];
      dr[l] += Vj * (vx * gx + vy * gy + vz * gz);
      T sp = -Vj * (p_i + pk[o + kP]) * inv_rhoi;
      if constexpr (kArt) {
        const T vdotx = std::min(T(0), vx * dx + vy * dy + vz * dz);
        sp += mj * c.alpha_h * c.c0 * vdotx / ((r2 + c.eta2) * (T(0.5) * (rhoi + rhoj)));
      }
      ax[l] += sp * gx, ay[l] += sp * gy, az[l] += sp * gz;
      if constexpr (kLam) {
        const T sv = ViscosityLaminarLoShao2002::pair<T>(c.nu4, mj, rhoi, rhoj, F * r2, r2, c.eta2);
        lx[l] += sv * (vix - pk[o + kVvis]);
        ly[l] += sv * (viy - pk[o + kVvis + 1]);
        lz[l] += sv * (viz - pk[o + kVvis + 2]);
        tr[l] -= Vj * F * r2 * r2 / (r2 + c.eta2);
      }
      if constexpr (kSps) {
        // m_j (tau_i/rho_i^2 + tau_j/rho_j^2) with tau/rho per particle; fluid j only.
        const T irj = T(1) / rhoj, fm = pk[o + kFluid] * mj;
        const double* tj = c.tau + 6 * static_cast<size_t>(J[k]);
        T t[6];
        for (int e = 0; e < 6; ++e) t[e] = fm * (pi.tau[e] + static_cast<T>(tj[e]) * irj);
        ax[l] += t[0] * gx + t[3] * gy + t[5] * gz;
        ay[l] += t[3] * gx + t[1] * gy + t[4] * gz;
        az[l] += t[5] * gx + t[4] * gy + t[2] * gz;
      }
      if constexpr (kDiff > 0) {
        T dh = 0;
        if constexpr (kDiff == 2) {
          const T e = -(c.ge[0] * dx + c.ge[1] * dy + c.ge[2] * dz);  // g . x_ji
          dh = c.h1 * e + c.h2 * e * e;
        }
        // Fluid neighbours only (pk[o + kFluid] is 1 or 0); Molteni's pair is Fourtakas's with dh =
        // 0.
        dd[l] += pk[o + kFluid] *
                 DensityDiffusionFourtakas2019::pair<T>(c.k2dhc0, rhoi, rhoj, dh, F, Vj);
      }
    }
  }
  PairSums<T> s;
  s.ax = lane_sum(ax), s.ay = lane_sum(ay), s.az = lane_sum(az);
  s.dr = lane_sum(dr), s.dd = lane_sum(dd);
  s.lx = lane_sum(lx), s.ly = lane_sum(ly), s.lz = lane_sum(lz), s.tr = lane_sum(tr);
  return s;
}

template <class T, bool kArt, bool kLam>
[[gnu::always_inline]] inline PairSums<T> by_diffusion(const PairTerms<T>& c,
                                                       const PairParticle<T>& pi,
                                                       const PairBatch<T>& b) {
  const bool sps = c.sps && pi.fluid;
  const int diff = pi.fluid ? c.diff : 0;
  if (sps)
    return diff == 2   ? sums<T, kArt, kLam, 2, true>(c, pi, b)
           : diff == 1 ? sums<T, kArt, kLam, 1, true>(c, pi, b)
                       : sums<T, kArt, kLam, 0, true>(c, pi, b);
  return diff == 2   ? sums<T, kArt, kLam, 2, false>(c, pi, b)
         : diff == 1 ? sums<T, kArt, kLam, 1, false>(c, pi, b)
                     : sums<T, kArt, kLam, 0, false>(c, pi, b);
}

template <class T>
[[gnu::always_inline]] inline PairSums<T> dispatch(const PairTerms<T>& c, const PairParticle<T>& pi,
                                                   const PairBatch<T>& b) {
  if (c.artificial)
    return c.laminar ? by_diffusion<T, true, true>(c, pi, b)
                     : by_diffusion<T, true, false>(c, pi, b);
  return c.laminar ? by_diffusion<T, false, true>(c, pi, b)
                   : by_diffusion<T, false, false>(c, pi, b);
}

// Fixed boundary particle, continuity only (aortic FSI paper eq. 5).
template <class T>
[[gnu::always_inline]] inline PairSums<T> boundary(const PairTerms<T>& c, const PairParticle<T>& pi,
                                                   const PairBatch<T>& b) {
  using B = PairBatch<T>;
  constexpr size_t L = B::kLanes;
  alignas(64) T dr[L] = {};
  const T *DX = b.dx.data(), *DY = b.dy.data(), *DZ = b.dz.data(), *R2 = b.r2.data();
  const uint32_t* J = b.j.data();
  const T* pk = c.pack;
  const size_t end = padded(b);
  for (size_t k0 = 0; k0 < end; k0 += L) {
#pragma omp simd
    for (size_t l = 0; l < L; ++l) {
      const size_t k = k0 + l;
      const int o = static_cast<int>(J[k]) * static_cast<int>(kPack);
      const T a = std::max(T(0), T(1) - T(0.5) * std::sqrt(R2[k]) * c.inv_h);
      const T F = c.cF * a * a * a;
      dr[l] += pk[o + kVol] * F *
               ((pi.vx - pk[o + kV]) * DX[k] + (pi.vy - pk[o + kV + 1]) * DY[k] +
                (pi.vz - pk[o + kV + 2]) * DZ[k]);
    }
  }
  PairSums<T> s;
  s.dr = lane_sum(dr);
  return s;
}

}  // namespace

VSPH_CLONES PairSums<float> pair_sums(const PairTerms<float>& c, const PairParticle<float>& i,
                                      const PairBatch<float>& b) {
  return dispatch(c, i, b);
}
VSPH_CLONES PairSums<double> pair_sums(const PairTerms<double>& c, const PairParticle<double>& i,
                                       const PairBatch<double>& b) {
  return dispatch(c, i, b);
}
VSPH_CLONES PairSums<float> boundary_density_sums(const PairTerms<float>& c,
                                                  const PairParticle<float>& i,
                                                  const PairBatch<float>& b) {
  return boundary(c, i, b);
}
VSPH_CLONES PairSums<double> boundary_density_sums(const PairTerms<double>& c,
                                                   const PairParticle<double>& i,
                                                   const PairBatch<double>& b) {
  return boundary(c, i, b);
}

}  // namespace vsph::solver::fluid
