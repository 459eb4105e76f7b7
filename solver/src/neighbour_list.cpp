#include "valvesph/solver/neighbour_list.hpp"

#include <algorithm>
#include <cmath>

// On x86-64 the block loop has an AVX2 version chosen at run time (identical results: the same
// double operations, no fused multiply-add), so a build for any x86-64 runs it where the CPU can.
#if defined(__x86_64__) && defined(__GNUC__)
#define VSPH_X86_DISPATCH 1
#include <immintrin.h>
#define VSPH_AVX2 __attribute__((target("avx2")))
#else
#define VSPH_X86_DISPATCH 0
#endif

#include "valvesph/solver/parallel.hpp"

namespace vsph::solver {

void SoaPositions::assign(const double* pos, size_t n) {
  x.resize(n), y.resize(n), z.resize(n);
  parallel_for(0, n,
               [&](size_t i) { x[i] = pos[3 * i], y[i] = pos[3 * i + 1], z[i] = pos[3 * i + 2]; });
}

namespace {

constexpr size_t kBlock = 64;

// Bit k set where r2[k] < r2max, for k < nb (r2 holds nb values, rounded up to 4 with +inf).
#if VSPH_X86_DISPATCH
VSPH_AVX2 inline uint64_t below_avx2(const double* r2, size_t nb, double r2max) {
  uint64_t m = 0;
  const __m256d lim = _mm256_set1_pd(r2max);
  for (size_t k = 0; k < nb; k += 4)
    m |= static_cast<uint64_t>(
             _mm256_movemask_pd(_mm256_cmp_pd(_mm256_load_pd(r2 + k), lim, _CMP_LT_OQ)))
         << k;
  return m;
}
#endif

inline uint64_t below_any(const double* r2, size_t nb, double r2max) {
  uint64_t m = 0;
#if VSPH_X86_DISPATCH  // SSE2 is part of x86-64
  const __m128d lim = _mm_set1_pd(r2max);
  for (size_t k = 0; k < nb; k += 2)
    m |= static_cast<uint64_t>(_mm_movemask_pd(_mm_cmplt_pd(_mm_load_pd(r2 + k), lim))) << k;
#else
  for (size_t k = 0; k < nb; ++k) m |= static_cast<uint64_t>(r2[k] < r2max) << k;
#endif
  return m;
}

// In blocks of 64 candidates: the distances (a loop that vectorises), a bit mask of those within
// the radius, then the separations of each neighbour found (its set bits in order).
template <class T, uint64_t (*Below)(const double*, size_t, double)>
[[gnu::always_inline]] inline size_t select(const SoaPositions& x, uint32_t j0, uint32_t j1,
                                            const double p[3], double r2max, uint32_t self,
                                            uint32_t* J, T* dx, T* dy, T* dz, T* r2) {
  alignas(64) double br[kBlock];
  const double *X = x.x.data(), *Y = x.y.data(), *Z = x.z.data();
  const double px = p[0], py = p[1], pz = p[2];
  size_t c = 0;
  for (size_t b0 = j0; b0 < j1; b0 += kBlock) {
    const size_t nb = std::min<size_t>(kBlock, j1 - b0);
    const double *xb = X + b0, *yb = Y + b0, *zb = Z + b0;
    for (size_t k = 0; k < nb; ++k) {
      const double ddx = px - xb[k], ddy = py - yb[k], ddz = pz - zb[k];
      br[k] = ddx * ddx + ddy * ddy + ddz * ddz;
    }
    for (size_t k = nb; k % 4; ++k) br[k] = INFINITY;
    uint64_t m = Below(br, nb, r2max);
    if (self >= b0 && self < b0 + nb) m &= ~(uint64_t{1} << (self - b0));
    for (; m; m &= m - 1) {
      const size_t k = static_cast<size_t>(__builtin_ctzll(m));
      J[c] = static_cast<uint32_t>(b0 + k);
      dx[c] = static_cast<T>(px - xb[k]), dy[c] = static_cast<T>(py - yb[k]);
      dz[c] = static_cast<T>(pz - zb[k]), r2[c] = static_cast<T>(br[k]);
      ++c;
    }
  }
  return c;
}

// gather_at's cell walk with select's block loop inlined into it.
template <class T, uint64_t (*Below)(const double*, size_t, double)>
[[gnu::always_inline]] inline void gather(const CellGrid& g, const SoaPositions& xs, BodyMask mask,
                                          const double p[3], uint32_t self, NeighbourList<T>& l) {
  const double r2max = g.radius() * g.radius();
  l.n = 0;
  g.for_each_run(p, mask, [&](uint32_t j0, uint32_t j1, double px, double py, double pz) {
    l.reserve(l.n + (j1 - j0));
    const double q[3] = {px, py, pz};
    const size_t o = l.n;
    l.n += select<T, Below>(xs, j0, j1, q, r2max, self, l.j.data() + o, l.dx.data() + o,
                            l.dy.data() + o, l.dz.data() + o, l.r2.data() + o);
  });
}

#if VSPH_X86_DISPATCH
template <class T>
VSPH_AVX2 void gather_avx2(const CellGrid& g, const SoaPositions& xs, BodyMask mask,
                           const double p[3], uint32_t self, NeighbourList<T>& l) {
  gather<T, below_avx2>(g, xs, mask, p, self, l);
}

template <class T>
VSPH_AVX2 size_t select_avx2(const SoaPositions& x, uint32_t j0, uint32_t j1, const double p[3],
                             double r2max, uint32_t self, uint32_t* J, T* dx, T* dy, T* dz, T* r2) {
  return select<T, below_avx2>(x, j0, j1, p, r2max, self, J, dx, dy, dz, r2);
}
bool has_avx2() {
  static const bool yes = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
  return yes;
}
#endif

template <class T>
size_t dispatch(const SoaPositions& x, uint32_t j0, uint32_t j1, const double p[3], double r2max,
                uint32_t self, uint32_t* J, T* dx, T* dy, T* dz, T* r2) {
#if VSPH_X86_DISPATCH
  if (has_avx2()) return select_avx2<T>(x, j0, j1, p, r2max, self, J, dx, dy, dz, r2);
#endif
  return select<T, below_any>(x, j0, j1, p, r2max, self, J, dx, dy, dz, r2);
}

}  // namespace

template <class T>
void gather_at(const CellGrid& g, const SoaPositions& xs, BodyMask mask, const double p[3],
               uint32_t self, NeighbourList<T>& l) {
#if VSPH_X86_DISPATCH
  if (has_avx2()) return gather_avx2<T>(g, xs, mask, p, self, l);
#endif
  gather<T, below_any>(g, xs, mask, p, self, l);
}
template void gather_at(const CellGrid&, const SoaPositions&, BodyMask, const double[3], uint32_t,
                        NeighbourList<float>&);
template void gather_at(const CellGrid&, const SoaPositions&, BodyMask, const double[3], uint32_t,
                        NeighbourList<double>&);

size_t select_within(const SoaPositions& x, uint32_t j0, uint32_t j1, const double p[3],
                     double r2max, uint32_t self, uint32_t* J, float* dx, float* dy, float* dz,
                     float* r2) {
  return dispatch(x, j0, j1, p, r2max, self, J, dx, dy, dz, r2);
}

size_t select_within(const SoaPositions& x, uint32_t j0, uint32_t j1, const double p[3],
                     double r2max, uint32_t self, uint32_t* J, double* dx, double* dy, double* dz,
                     double* r2) {
  return dispatch(x, j0, j1, p, r2max, self, J, dx, dy, dz, r2);
}

}  // namespace vsph::solver
