// One particle's neighbours gathered into flat arrays (index, x_i - x_j, r^2), so that the
// per-pair arithmetic of a loop is a plain loop over them. One reusable list per thread.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "valvesph/solver/cell_grid.hpp"

namespace vsph::solver {

template <class T>
struct NeighbourList {
  std::vector<uint32_t> j;
  std::vector<T> dx, dy, dz, r2;
  size_t n = 0;
  void reserve(size_t c) {
    if (j.size() >= c) return;
    c = std::max(c, 2 * j.size());
    j.resize(c), dx.resize(c), dy.resize(c), dz.resize(c), r2.resize(c);
  }
};

/// This thread's list (reused across calls).
template <class T>
NeighbourList<T>& thread_neighbour_list() {
  static thread_local NeighbourList<T> l;
  return l;
}

/// The neighbours of particle i among the bodies in mask, exactly those of
/// CellGrid::for_each_neighbour (the same r^2 < support^2 test in double). Each run of
/// candidates is first compacted to the indices within the support without a branch per
/// candidate; the separations are then computed for those only.
template <class T>
void gather_neighbours(const CellGrid& g, const double* x, BodyMask mask, size_t i,
                       NeighbourList<T>& l) {
  const double r2max = g.radius() * g.radius();
  l.n = 0;
  g.for_each_run(x + 3 * i, mask, [&](uint32_t j0, uint32_t j1, double px, double py, double pz) {
    l.reserve(l.n + (j1 - j0));
    const size_t first = l.n;
    size_t c = first;
    uint32_t* J = l.j.data();
    // In blocks: the distance test alone (a loop the compiler vectorises), then the compaction.
    constexpr uint32_t kBlock = 64;
    uint8_t in[kBlock];
    for (uint32_t b0 = j0; b0 < j1; b0 += kBlock) {
      const uint32_t nb = std::min(kBlock, j1 - b0);
      const double* xb = x + 3 * static_cast<size_t>(b0);
      for (uint32_t k = 0; k < nb; ++k) {
        const double ddx = px - xb[3 * k], ddy = py - xb[3 * k + 1], ddz = pz - xb[3 * k + 2];
        in[k] = static_cast<uint8_t>(ddx * ddx + ddy * ddy + ddz * ddz < r2max);
      }
      for (uint32_t k = 0; k < nb; ++k) {
        const uint32_t j = b0 + k;
        J[c] = j;
        c += static_cast<size_t>(in[k] & (j != i));
      }
    }
    T *X = l.dx.data(), *Y = l.dy.data(), *Z = l.dz.data(), *R = l.r2.data();
    for (size_t k = first; k < c; ++k) {
      const size_t j = J[k];
      const double ddx = px - x[3 * j], ddy = py - x[3 * j + 1], ddz = pz - x[3 * j + 2];
      X[k] = static_cast<T>(ddx), Y[k] = static_cast<T>(ddy), Z[k] = static_cast<T>(ddz);
      R[k] = static_cast<T>(ddx * ddx + ddy * ddy + ddz * ddz);
    }
    l.n = c;
  });
}

/// Positions as three arrays (x, y, z), for loops over candidates that vectorise.
struct SoaPositions {
  std::vector<double> x, y, z;
  /// Copies the store's n x 3 position array.
  void assign(const double* pos, size_t n);
};

/// Writes to J (room for j1 - j0) the j in [j0, j1), j != self, with |p - x_j|^2 < r2max (the
/// r^2 of CellGrid::for_each_neighbour, in double, in the same operation order) in increasing
/// order, and p - x_j and r^2 (computed in double) to dx, dy, dz, r2; returns how many.
size_t select_within(const SoaPositions& x, uint32_t j0, uint32_t j1, const double p[3],
                     double r2max, uint32_t self, uint32_t* J, float* dx, float* dy, float* dz,
                     float* r2);
size_t select_within(const SoaPositions& x, uint32_t j0, uint32_t j1, const double p[3],
                     double r2max, uint32_t self, uint32_t* J, double* dx, double* dy, double* dz,
                     double* r2);

/// No particle: the `self` of a point that is not a particle's (a ghost node).
inline constexpr uint32_t kNoSelf = UINT32_MAX;

/// The neighbours of the point p among the bodies in mask, j != self: exactly those of
/// CellGrid::for_each_neighbour(p, ...) and in its order, with p - x_j and r^2 in double. One
/// call for all the candidate runs (select_within's loop inlined into the cell walk).
/// T = float rounds the separations and r^2 (the test is in double).
template <class T>
void gather_at(const CellGrid& g, const SoaPositions& xs, BodyMask mask, const double p[3],
               uint32_t self, NeighbourList<T>& l);

}  // namespace vsph::solver
