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

/// A 3x3 matrix as three padded columns: one aligned load per column in the pair loops.
struct alignas(32) Columns3 {
  V4 c[3] = {};
};

inline Columns3 columns(const Mat3& m) {
  return {{load3(m.col(0).data()), load3(m.col(1).data()), load3(m.col(2).data())}};
}

inline Mat3 matrix(const Columns3& m) {
  Mat3 r;
  for (int c = 0; c < 3; ++c) r.col(c) = Vec3(m.c[c][0], m.c[c][1], m.c[c][2]);
  return r;
}

}  // namespace vsph::structure::simd
