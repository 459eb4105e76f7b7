// Three-component vectors in one SIMD register (GCC/Clang vector extension, 4 doubles, the
// fourth lane unused) for the TL-SPH pair loops. Each lane does the same IEEE operations in
// the same order as the scalar code it replaces, so results are bit-identical to it and equal
// with and without AVX (the compiler splits the register into two SSE2 halves without it).
#pragma once
#include "valvesph/structure/neo_hookean.hpp"

namespace vsph::structure::simd {

using V4 = double __attribute__((vector_size(32)));

/// (p[0], p[1], p[2], 0): reads exactly three doubles.
inline V4 load3(const double* p) { return V4{p[0], p[1], p[2], 0.0}; }
/// (s, s, s, s)
inline V4 splat(double s) { return V4{s, s, s, s}; }

/// min(x, 0) as std::min(x, 0.0) computes it (x itself unless 0 < x), for one value or per lane.
inline double min0(double x) { return 0.0 < x ? 0.0 : x; }
inline V4 min0(V4 x) { return 0.0 < x ? V4{} : x; }

/// (a, b)'s lanes i0..i3 (0-3: a's, 4-7: b's).
template <int i0, int i1, int i2, int i3>
inline V4 shuffle(V4 a, V4 b) {
#if defined(__clang__)
  return __builtin_shufflevector(a, b, i0, i1, i2, i3);
#else
  using Mask = long __attribute__((vector_size(32)));
  return __builtin_shuffle(a, b, Mask{i0, i1, i2, i3});
#endif
}

/// (p[0] + p[1]) + (p[2] + p[3]): a register's lane sum (p . 1 for a padded vector).
inline double sum4(V4 p) { return (p[0] + p[1]) + (p[2] + p[3]); }

/// Lane l: sum4(p[l]), the same operations by pairwise adds of interleaved lanes and of the
/// two halves (no transpose).
inline V4 sum4_by_lane(const V4 (&p)[4]) {
  const V4 t0 = shuffle<0, 4, 2, 6>(p[0], p[1]) + shuffle<1, 5, 3, 7>(p[0], p[1]);
  const V4 t1 = shuffle<0, 4, 2, 6>(p[2], p[3]) + shuffle<1, 5, 3, 7>(p[2], p[3]);
  return shuffle<0, 1, 4, 5>(t0, t1) + shuffle<2, 3, 6, 7>(t0, t1);
}

/// (a[1], a[2], a[0], 0) and (a[2], a[0], a[1], 0): the rotations of a cross product.
inline V4 yzx(V4 a) { return shuffle<1, 2, 0, 7>(a, V4{}); }
inline V4 zxy(V4 a) { return yzx(yzx(a)); }
/// a x b (lane 3 stays 0 when it is 0 in a and b)
inline V4 cross(V4 a, V4 b) { return yzx(a) * zxy(b) - zxy(a) * yzx(b); }
/// a . b over the three lanes, summed in scalar order
inline double dot3(V4 a, V4 b) {
  const V4 p = a * b;
  return p[0] + p[1] + p[2];
}

/// A 3x3 matrix as three padded columns: one aligned load per column in the pair loops.
struct alignas(32) Columns3 {
  V4 c[3] = {};
};

/// cof A = det(A) A^-T: column c the cross product of A's other two columns (Nanson's formula).
inline Columns3 cofactor(const Columns3& a) {
  return {{cross(a.c[1], a.c[2]), cross(a.c[2], a.c[0]), cross(a.c[0], a.c[1])}};
}

inline Columns3 columns(const Mat3& m) {
  return {{load3(m.col(0).data()), load3(m.col(1).data()), load3(m.col(2).data())}};
}

/// The columns of A M: column c is sum_k A_k M(k, c).
inline Columns3 times(const Columns3& a, const Mat3& m) {
  Columns3 r;
  for (int c = 0; c < 3; ++c)
    r.c[c] = a.c[0] * splat(m(0, c)) + a.c[1] * splat(m(1, c)) + a.c[2] * splat(m(2, c));
  return r;
}

inline Mat3 matrix(const Columns3& m) {
  Mat3 r;
  for (int c = 0; c < 3; ++c) r.col(c) = Vec3(m.c[c][0], m.c[c][1], m.c[c][2]);
  return r;
}

}  // namespace vsph::structure::simd
