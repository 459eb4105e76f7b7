// Cell linked-list neighbour search. Particles are sorted by (body, cell), so the particles of a
// body in a cell, and in a row of three cells along x, are contiguous in memory. Periodic axes
// wrap positions and give neighbours across the boundary with the shifted separation.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "valvesph/solver/particle_store.hpp"

namespace vsph::solver {

/// The simulation box. A periodic axis wraps [lo, hi); on the others particles must stay inside.
struct Domain {
  std::array<double, 3> lo{0, 0, 0}, hi{1, 1, 1};
  std::array<bool, 3> periodic{false, false, false};
  double length(int a) const { return hi[a] - lo[a]; }
  /// Minimum-image separation a - b along axis k.
  double separation(double a, double b, int k) const {
    double d = a - b;
    if (periodic[k]) {
      double L = length(k);
      if (d > 0.5 * L) d -= L;
      if (d < -0.5 * L) d += L;
    }
    return d;
  }
};

/// Bit mask of body indices a neighbour loop visits.
using BodyMask = uint32_t;
inline constexpr BodyMask kAllBodies = 0xffffffffu;
inline BodyMask body_bit(int b) { return b >= 0 ? (1u << b) : 0u; }

class CellGrid {
 public:
  static constexpr size_t npos = static_cast<size_t>(-1);
  static constexpr int kMaxReach = 3;

  CellGrid() = default;
  /// Cells at least min_cell / per_support wide, searched per_support cells each way, so a
  /// neighbour loop visits the particles within `min_cell` (the kernel support); periodic axes
  /// must hold 3 supports. Half-support cells visit ~half the candidates (dam break: 51.6 M
  /// against 97.2 M) but in 2.8x more, shorter runs: no faster on the dam break and ~20 %
  /// slower on the 2 mm aortic arch (4 bodies, ~3 particles per cell), hence the default 1.
  CellGrid(const Domain& domain, double min_cell, int per_support = 1);

  const Domain& domain() const { return domain_; }
  std::array<int, 3> cells() const { return n_; }
  double radius() const { return radius_; }

  /// Wraps periodic coordinates, drops particles whose body index is -1, sorts the store by
  /// (body, cell) and rebuilds the cell starts. Returns the index (after sorting) of a particle
  /// outside the non-periodic box, or npos; such particles are kept in the edge cells.
  size_t sort(ParticleStore& store, const std::string& position = "position");

  /// Calls f(j, dx, dy, dz, r2) for every particle j != self of the bodies in `mask` with
  /// r2 = |x - x_j|^2 < radius^2, where (dx, dy, dz) = x - x_j (periodic images included).
  /// `x` is any point; `pos` the store's position array (n x 3).
  template <class F>
  void for_each_neighbour(const double* x, const double* pos, BodyMask mask, size_t self,
                          F&& f) const;

  /// Calls f(j0, j1, px, py, pz) for each contiguous run [j0, j1) of candidate particles of the
  /// bodies in `mask` in the cells around x that can hold a particle within the radius, where (px,
  /// py, pz) is x shifted by the run's periodic image, so that x - image(x_j) = (px, py, pz) - x_j.
  /// The building block of for_each_neighbour, for loops that test the distances themselves.
  template <class F>
  void for_each_run(const double* x, BodyMask mask, F&& f) const;

  /// Counts the candidate particles for_each_run visits around x, for statistics.
  size_t candidates(const double* x, BodyMask mask) const;

 private:
  int cell_coord(double x, int a) const {
    int c = static_cast<int>(std::floor((x - domain_.lo[a]) * inv_cell_[a]));
    return c < 0 ? 0 : (c >= n_[a] ? n_[a] - 1 : c);
  }
  Domain domain_;
  std::array<int, 3> n_{1, 1, 1};
  std::array<double, 3> inv_cell_{1, 1, 1};
  double radius_ = 0.0;
  int reach_ = 1;  // cells searched each way
  size_t ncells_ = 1;
  int nbodies_ = 0;
  std::vector<uint32_t> start_;  // start_[b * ncells + cell], one past the end at the back
  std::vector<uint32_t> key_, order_, count_;
};

template <class F>
void CellGrid::for_each_run(const double* x, BodyMask mask, F&& f) const {
  const int R = reach_;
  const int c[3] = {cell_coord(x[0], 0), cell_coord(x[1], 1), cell_coord(x[2], 2)};
  // Cell culling: gap2[a][d + R] is the squared distance from x to the near face of the cell at
  // offset d along axis a (0 for its own cell, also when x lies outside it). A cell whose near
  // corner is beyond the support holds no neighbour, since a particle sorted into a cell never
  // lies on the near side of that cell's face (particles outside the box sit beyond the far
  // face of an edge cell). The margin keeps the test conservative against rounding: the
  // neighbours stay exactly those within the radius. Zeroed only to quiet GCC's
  // -Wmaybe-uninitialized: every entry read is set below.
  double gap2[3][2 * kMaxReach + 1] = {};
  for (int a = 0; a < 3; ++a) {
    const double w = 1.0 / inv_cell_[a], lo = domain_.lo[a] + c[a] * w;
    const double below = std::max(0.0, x[a] - lo), above = std::max(0.0, lo + w - x[a]);
    gap2[a][R] = 0.0;
    for (int d = 1; d <= R; ++d) {
      const double gb = below + (d - 1) * w, ga = above + (d - 1) * w;
      gap2[a][R - d] = gb * gb, gap2[a][R + d] = ga * ga;
    }
  }
  const double cull2 = radius_ * radius_ * (1.0 + 1e-9);
  const bool wrap_x = domain_.periodic[0] && (c[0] < R || c[0] >= n_[0] - R);
  for (int dz = -R; dz <= R; ++dz) {
    const double z2 = gap2[2][dz + R];
    if (z2 > cull2) continue;
    int z = c[2] + dz;
    double sz = 0.0;
    if (z < 0 || z >= n_[2]) {
      if (!domain_.periodic[2]) continue;
      sz = z < 0 ? -domain_.length(2) : domain_.length(2);
      z = z < 0 ? z + n_[2] : z - n_[2];
    }
    for (int dy = -R; dy <= R; ++dy) {
      const double yz2 = gap2[1][dy + R] + z2;
      if (yz2 > cull2) continue;
      int y = c[1] + dy;
      double sy = 0.0;
      if (y < 0 || y >= n_[1]) {
        if (!domain_.periodic[1]) continue;
        sy = y < 0 ? -domain_.length(1) : domain_.length(1);
        y = y < 0 ? y + n_[1] : y - n_[1];
      }
      // The x offsets of this row whose cells pass the culling test: [d0, d1].
      int d0 = 0, d1 = 0;
      while (d0 > -R && yz2 + gap2[0][d0 - 1 + R] <= cull2) --d0;
      while (d1 < R && yz2 + gap2[0][d1 + 1 + R] <= cull2) ++d1;
      const size_t row =
          static_cast<size_t>(n_[0]) * (static_cast<size_t>(y) + static_cast<size_t>(n_[1]) * z);
      // One contiguous run unless a periodic wrap splits it (then one run per cell).
      int runs[2 * kMaxReach + 1][2];
      double shift[2 * kMaxReach + 1];
      int nr = 0;
      if (wrap_x) {
        for (int dx = d0; dx <= d1; ++dx) {
          int xx = c[0] + dx;
          double s = 0.0;
          if (xx < 0) xx += n_[0], s = -domain_.length(0);
          if (xx >= n_[0]) xx -= n_[0], s = domain_.length(0);
          runs[nr][0] = runs[nr][1] = xx;
          shift[nr++] = s;
        }
      } else {
        runs[0][0] = std::max(0, c[0] + d0);
        runs[0][1] = std::min(n_[0] - 1, c[0] + d1);
        shift[0] = 0.0;
        nr = 1;
      }
      for (int b = 0; b < nbodies_; ++b) {
        if (!(mask & (1u << b))) continue;
        const size_t base = static_cast<size_t>(b) * ncells_ + row;
        for (int r = 0; r < nr; ++r) {
          const uint32_t j0 = start_[base + static_cast<size_t>(runs[r][0])];
          const uint32_t j1 = start_[base + static_cast<size_t>(runs[r][1]) + 1];
          // Image of x_j is x_j + s, so x - image = (x - s) - x_j.
          if (j1 > j0) f(j0, j1, x[0] - shift[r], x[1] - sy, x[2] - sz);
        }
      }
    }
  }
}

template <class F>
void CellGrid::for_each_neighbour(const double* x, const double* pos, BodyMask mask, size_t self,
                                  F&& f) const {
  const double r2max = radius_ * radius_;
  for_each_run(x, mask, [&](uint32_t j0, uint32_t j1, double px, double py, double pz) {
    for (uint32_t j = j0; j < j1; ++j) {
      const double ddx = px - pos[3 * j], ddy = py - pos[3 * j + 1], ddz = pz - pos[3 * j + 2];
      const double r2 = ddx * ddx + ddy * ddy + ddz * ddz;
      if (r2 < r2max && j != self) f(static_cast<size_t>(j), ddx, ddy, ddz, r2);
    }
  });
}

}  // namespace vsph::solver
