#include "valvesph/solver/neighbour_list.hpp"

#include "valvesph/solver/parallel.hpp"

namespace vsph::solver {

void SoaPositions::assign(const double* pos, size_t n) {
  x.resize(n), y.resize(n), z.resize(n);
  parallel_for(0, n,
               [&](size_t i) { x[i] = pos[3 * i], y[i] = pos[3 * i + 1], z[i] = pos[3 * i + 2]; });
}

namespace {

// In blocks: the distance test alone (a loop that vectorises), then the branch-free compaction,
// then the separations of the neighbours found.
template <class T>
[[gnu::always_inline]] inline size_t select(const SoaPositions& x, uint32_t j0, uint32_t j1,
                                            const double p[3], double r2max, uint32_t self,
                                            uint32_t* J, T* dx, T* dy, T* dz, T* r2) {
  constexpr uint32_t kBlock = 64;
  alignas(64) uint8_t in[kBlock];
  const double *X = x.x.data(), *Y = x.y.data(), *Z = x.z.data();
  const double px = p[0], py = p[1], pz = p[2];
  size_t c = 0;
  for (size_t b0 = j0; b0 < j1; b0 += kBlock) {
    const size_t nb = std::min<size_t>(kBlock, j1 - b0);
    const double *xb = X + b0, *yb = Y + b0, *zb = Z + b0;
    for (size_t k = 0; k < nb; ++k) {
      const double ddx = px - xb[k], ddy = py - yb[k], ddz = pz - zb[k];
      in[k] = static_cast<uint8_t>(ddx * ddx + ddy * ddy + ddz * ddz < r2max);
    }
    const size_t skip = self - b0;  // k of self in this block (wraps to a large value if not)
    for (size_t k = 0; k < nb; ++k) {
      J[c] = static_cast<uint32_t>(b0 + k);
      c += static_cast<size_t>(in[k] & (k != skip));
    }
  }
  for (size_t k = 0; k < c; ++k) {
    const uint32_t j = J[k];
    const double ddx = px - X[j], ddy = py - Y[j], ddz = pz - Z[j];
    dx[k] = static_cast<T>(ddx), dy[k] = static_cast<T>(ddy), dz[k] = static_cast<T>(ddz);
    r2[k] = static_cast<T>(ddx * ddx + ddy * ddy + ddz * ddz);
  }
  return c;
}

}  // namespace

size_t select_within(const SoaPositions& x, uint32_t j0, uint32_t j1, const double p[3],
                     double r2max, uint32_t self, uint32_t* J, float* dx, float* dy, float* dz,
                     float* r2) {
  return select(x, j0, j1, p, r2max, self, J, dx, dy, dz, r2);
}

size_t select_within(const SoaPositions& x, uint32_t j0, uint32_t j1, const double p[3],
                     double r2max, uint32_t self, uint32_t* J, double* dx, double* dy, double* dz,
                     double* r2) {
  return select(x, j0, j1, p, r2max, self, J, dx, dy, dz, r2);
}

}  // namespace vsph::solver
