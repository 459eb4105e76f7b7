#include "fluid_pairs.hpp"

#include <algorithm>
#include <cmath>

#include "valvesph/solver/fluid/continuity_wcsph.hpp"
#include "valvesph/solver/fluid/density_diffusion_fourtakas2019.hpp"
#include "valvesph/solver/fluid/momentum_pressure.hpp"
#include "valvesph/solver/fluid/turbulence_sps_dalrymple_rogers2006.hpp"
#include "valvesph/solver/fluid/viscosity_artificial_monaghan1992.hpp"
#include "valvesph/solver/fluid/viscosity_laminar_lo_shao2002.hpp"

// Each entry point also has an AVX2 version, chosen at run time where the CPU has it, that
// loads a neighbour's first kFetched values as one vector and transposes them across the lanes;
// the arithmetic is the same (no FMA), so both round identically.
#if defined(__x86_64__) && defined(__GNUC__)
#define VSPH_X86_DISPATCH 1
#include <immintrin.h>
#define VSPH_AVX2 __attribute__((target("avx2")))
#define VSPH_AVX2_FLAT __attribute__((target("avx2"), flatten))
#else
#define VSPH_X86_DISPATCH 0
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

// q[f][l] = value f of neighbour J[l]'s record, f < kFetched.
struct FetchAny {
  template <class T>
  [[gnu::always_inline]] static void get(const T* pk, const uint32_t* J,
                                         T (*q)[PairBatch<T>::kLanes]) {
    for (size_t l = 0; l < PairBatch<T>::kLanes; ++l)
      for (size_t f = 0; f < kFetched; ++f) q[f][l] = pk[kPack * J[l] + f];
  }
};

#if VSPH_X86_DISPATCH
struct FetchAvx2 {
  // 8 records of 8 floats: an 8 x 8 transpose.
  VSPH_AVX2 static void get(const float* pk, const uint32_t* J, float (*q)[8]) {
    __m256 r[8], t[8], u[8];
    for (int l = 0; l < 8; ++l) r[l] = _mm256_loadu_ps(pk + kPack * J[l]);
    for (int l = 0; l < 8; l += 2)
      t[l] = _mm256_unpacklo_ps(r[l], r[l + 1]), t[l + 1] = _mm256_unpackhi_ps(r[l], r[l + 1]);
    for (int l = 0; l < 8; l += 4) {
      u[l] = _mm256_shuffle_ps(t[l], t[l + 2], _MM_SHUFFLE(1, 0, 1, 0));
      u[l + 1] = _mm256_shuffle_ps(t[l], t[l + 2], _MM_SHUFFLE(3, 2, 3, 2));
      u[l + 2] = _mm256_shuffle_ps(t[l + 1], t[l + 3], _MM_SHUFFLE(1, 0, 1, 0));
      u[l + 3] = _mm256_shuffle_ps(t[l + 1], t[l + 3], _MM_SHUFFLE(3, 2, 3, 2));
    }
    for (int f = 0; f < 4; ++f) {
      _mm256_store_ps(q[f], _mm256_permute2f128_ps(u[f], u[f + 4], 0x20));
      _mm256_store_ps(q[f + 4], _mm256_permute2f128_ps(u[f], u[f + 4], 0x31));
    }
  }
  // 4 records of 8 doubles: two 4 x 4 transposes.
  VSPH_AVX2 static void get(const double* pk, const uint32_t* J, double (*q)[4]) {
    for (int h = 0; h < 2; ++h) {
      __m256d r[4], t[4];
      for (int l = 0; l < 4; ++l) r[l] = _mm256_loadu_pd(pk + kPack * J[l] + 4 * h);
      t[0] = _mm256_unpacklo_pd(r[0], r[1]), t[1] = _mm256_unpackhi_pd(r[0], r[1]);
      t[2] = _mm256_unpacklo_pd(r[2], r[3]), t[3] = _mm256_unpackhi_pd(r[2], r[3]);
      _mm256_store_pd(q[4 * h], _mm256_permute2f128_pd(t[0], t[2], 0x20));
      _mm256_store_pd(q[4 * h + 1], _mm256_permute2f128_pd(t[1], t[3], 0x20));
      _mm256_store_pd(q[4 * h + 2], _mm256_permute2f128_pd(t[0], t[2], 0x31));
      _mm256_store_pd(q[4 * h + 3], _mm256_permute2f128_pd(t[1], t[3], 0x31));
    }
  }
};

bool has_avx2() {
  static const bool yes = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
  return yes;
}
#endif

// The fluid's pair terms, each a functor of its own header (fluid/*.hpp) called per pair:
// continuity (aortic FSI paper eq. 5), pressure (eq. 7), Monaghan 1992 artificial viscosity,
// Lo & Shao 2002 laminar viscosity, SPS stress (Dalrymple & Rogers 2006), density diffusion
// (Fourtakas et al. 2019; Molteni & Colagrossi 2009 with dh = 0).
template <class T, class Fetch, bool kArt, bool kLam, int kDiff, bool kSps>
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
  alignas(64) T q[kFetched][L];
  for (size_t k0 = 0; k0 < end; k0 += L) {
    Fetch::get(pk, J + k0, q);
#pragma omp simd
    for (size_t l = 0; l < L; ++l) {
      const size_t k = k0 + l;
      const int o = static_cast<int>(J[k]) * static_cast<int>(kPack);  // 32-bit gather index
      const T dx = DX[k], dy = DY[k], dz = DZ[k], r2 = R2[k];
      const T a = std::max(T(0), T(1) - T(0.5) * std::sqrt(r2) * c.inv_h);
      const T F = c.cF * a * a * a;
      const T gx = F * dx, gy = F * dy, gz = F * dz;
      const T vx = vix - q[kV][l], vy = viy - q[kV + 1][l], vz = viz - q[kV + 2][l];
      const T rhoj = q[kRho][l], mj = q[kM][l], Vj = q[kVol][l];
      dr[l] += ContinuityWcsph::pair<T>(Vj, vx * gx + vy * gy + vz * gz);
      T sp = MomentumPressure::pair<T>(Vj, p_i, q[kP][l], inv_rhoi);
      if constexpr (kArt)
        sp += ViscosityArtificialMonaghan1992::pair<T>(c.alpha_h, c.c0, mj, rhoi, rhoj,
                                                       vx * dx + vy * dy + vz * dz, r2, c.eta2);
      ax[l] += sp * gx, ay[l] += sp * gy, az[l] += sp * gz;
      if constexpr (kLam) {
        const T sv = ViscosityLaminarLoShao2002::pair<T>(c.nu4, mj, rhoi, rhoj, F * r2, r2, c.eta2);
        lx[l] += sv * (vix - pk[o + kVvis]);
        ly[l] += sv * (viy - pk[o + kVvis + 1]);
        lz[l] += sv * (viz - pk[o + kVvis + 2]);
        tr[l] -= Vj * F * r2 * r2 / (r2 + c.eta2);
      }
      if constexpr (kSps)
        TurbulenceSpsDalrympleRogers2006::pair<T>(q[kFluid][l] * mj, pi.tau,
                                                  c.tau + 6 * static_cast<size_t>(J[k]),
                                                  T(1) / rhoj, gx, gy, gz, ax[l], ay[l], az[l]);
      if constexpr (kDiff > 0) {
        T dh = 0;
        if constexpr (kDiff == 2) {
          const T e = -(c.ge[0] * dx + c.ge[1] * dy + c.ge[2] * dz);  // g . x_ji
          dh = c.h1 * e + c.h2 * e * e;
        }
        // Fluid neighbours only (q[kFluid] is 1 or 0); Molteni: dh = 0.
        dd[l] +=
            q[kFluid][l] * DensityDiffusionFourtakas2019::pair<T>(c.k2dhc0, rhoi, rhoj, dh, F, Vj);
      }
    }
  }
  PairSums<T> s;
  s.ax = lane_sum(ax), s.ay = lane_sum(ay), s.az = lane_sum(az);
  s.dr = lane_sum(dr), s.dd = lane_sum(dd);
  s.lx = lane_sum(lx), s.ly = lane_sum(ly), s.lz = lane_sum(lz), s.tr = lane_sum(tr);
  return s;
}

template <class T, class Fetch, bool kArt, bool kLam>
[[gnu::always_inline]] inline PairSums<T> by_diffusion(const PairTerms<T>& c,
                                                       const PairParticle<T>& pi,
                                                       const PairBatch<T>& b) {
  const bool sps = c.sps && pi.fluid;
  const int diff = pi.fluid ? c.diff : 0;
  if (sps)
    return diff == 2   ? sums<T, Fetch, kArt, kLam, 2, true>(c, pi, b)
           : diff == 1 ? sums<T, Fetch, kArt, kLam, 1, true>(c, pi, b)
                       : sums<T, Fetch, kArt, kLam, 0, true>(c, pi, b);
  return diff == 2   ? sums<T, Fetch, kArt, kLam, 2, false>(c, pi, b)
         : diff == 1 ? sums<T, Fetch, kArt, kLam, 1, false>(c, pi, b)
                     : sums<T, Fetch, kArt, kLam, 0, false>(c, pi, b);
}

template <class T, class Fetch>
[[gnu::always_inline]] inline PairSums<T> all_terms(const PairTerms<T>& c,
                                                    const PairParticle<T>& pi,
                                                    const PairBatch<T>& b) {
  if (c.artificial)
    return c.laminar ? by_diffusion<T, Fetch, true, true>(c, pi, b)
                     : by_diffusion<T, Fetch, true, false>(c, pi, b);
  return c.laminar ? by_diffusion<T, Fetch, false, true>(c, pi, b)
                   : by_diffusion<T, Fetch, false, false>(c, pi, b);
}

// Fixed boundary particle, continuity only (aortic FSI paper eq. 5).
template <class T, class Fetch>
[[gnu::always_inline]] inline PairSums<T> boundary(const PairTerms<T>& c, const PairParticle<T>& pi,
                                                   const PairBatch<T>& b) {
  using B = PairBatch<T>;
  constexpr size_t L = B::kLanes;
  alignas(64) T dr[L] = {};
  const T *DX = b.dx.data(), *DY = b.dy.data(), *DZ = b.dz.data(), *R2 = b.r2.data();
  const uint32_t* J = b.j.data();
  const T* pk = c.pack;
  const size_t end = padded(b);
  alignas(64) T q[kFetched][L];
  for (size_t k0 = 0; k0 < end; k0 += L) {
    Fetch::get(pk, J + k0, q);
#pragma omp simd
    for (size_t l = 0; l < L; ++l) {
      const size_t k = k0 + l;
      const T a = std::max(T(0), T(1) - T(0.5) * std::sqrt(R2[k]) * c.inv_h);
      const T F = c.cF * a * a * a;
      // grad_i W_ij = F x_ij: V_j F times u_ij . x_ij.
      dr[l] += ContinuityWcsph::pair<T>(q[kVol][l] * F, (pi.vx - q[kV][l]) * DX[k] +
                                                            (pi.vy - q[kV + 1][l]) * DY[k] +
                                                            (pi.vz - q[kV + 2][l]) * DZ[k]);
    }
  }
  PairSums<T> s;
  s.dr = lane_sum(dr);
  return s;
}

#if VSPH_X86_DISPATCH
template <class T>
VSPH_AVX2_FLAT PairSums<T> all_terms_avx2(const PairTerms<T>& c, const PairParticle<T>& i,
                                          const PairBatch<T>& b) {
  return all_terms<T, FetchAvx2>(c, i, b);
}
template <class T>
VSPH_AVX2_FLAT PairSums<T> boundary_avx2(const PairTerms<T>& c, const PairParticle<T>& i,
                                         const PairBatch<T>& b) {
  return boundary<T, FetchAvx2>(c, i, b);
}
#endif

template <class T>
PairSums<T> pair_sums_any(const PairTerms<T>& c, const PairParticle<T>& i, const PairBatch<T>& b) {
#if VSPH_X86_DISPATCH
  if (has_avx2()) return all_terms_avx2(c, i, b);
#endif
  return all_terms<T, FetchAny>(c, i, b);
}

template <class T>
PairSums<T> boundary_any(const PairTerms<T>& c, const PairParticle<T>& i, const PairBatch<T>& b) {
#if VSPH_X86_DISPATCH
  if (has_avx2()) return boundary_avx2(c, i, b);
#endif
  return boundary<T, FetchAny>(c, i, b);
}

}  // namespace

PairSums<float> pair_sums(const PairTerms<float>& c, const PairParticle<float>& i,
                          const PairBatch<float>& b) {
  return pair_sums_any(c, i, b);
}
PairSums<double> pair_sums(const PairTerms<double>& c, const PairParticle<double>& i,
                           const PairBatch<double>& b) {
  return pair_sums_any(c, i, b);
}
PairSums<float> boundary_density_sums(const PairTerms<float>& c, const PairParticle<float>& i,
                                      const PairBatch<float>& b) {
  return boundary_any(c, i, b);
}
PairSums<double> boundary_density_sums(const PairTerms<double>& c, const PairParticle<double>& i,
                                       const PairBatch<double>& b) {
  return boundary_any(c, i, b);
}

}  // namespace vsph::solver::fluid
