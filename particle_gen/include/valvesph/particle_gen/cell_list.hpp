// A uniform cell list over a fixed point set: neighbour loops within a radius.
#pragma once
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "valvesph/particle_gen/mesh.hpp"

namespace vsph::pgen {

class CellList {
 public:
  /// Cells of edge `cell` (>= the largest query radius for one-ring searches).
  CellList(const std::vector<Vec3>& points, double cell);
  /// Calls f(j, r2) for every point j within `radius` of p (radius <= cell).
  template <class F>
  void for_neighbours(const Vec3& p, double radius, F&& f) const {
    const double r2 = radius * radius;
    const long cx = coord(p.x()), cy = coord(p.y()), cz = coord(p.z());
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          auto it = cells_.find(key(cx + dx, cy + dy, cz + dz));
          if (it == cells_.end()) continue;
          for (uint32_t q = it->second.first; q < it->second.second; ++q) {
            const uint32_t j = order_[q];
            const double d2 = (points_[j] - p).squaredNorm();
            if (d2 <= r2) f(j, d2);
          }
        }
  }
  /// Distance from p to the nearest point (skipping index `self`), capped at the cell size.
  double nearest_distance(const Vec3& p, long self = -1) const;
  double cell() const { return cell_; }

 private:
  long coord(double x) const { return static_cast<long>(std::floor(x / cell_)); }
  static uint64_t key(long x, long y, long z) {
    return (uint64_t(x + (1 << 20)) << 42) | (uint64_t(y + (1 << 20)) << 21) |
           uint64_t(z + (1 << 20));
  }
  const std::vector<Vec3>& points_;
  double cell_;
  std::vector<uint32_t> order_;  // point indices sorted by cell
  std::unordered_map<uint64_t, std::pair<uint32_t, uint32_t>> cells_;  // cell -> range in order_
};

/// Smallest distance between two points of the set (0 for fewer than two points is avoided:
/// returns +inf). `cap` bounds the search.
double smallest_distance(const std::vector<Vec3>& points, double cap);
/// Smallest distance between a point of `a` and a point of `b` (+inf if none within cap).
double smallest_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double cap);

}  // namespace vsph::pgen
