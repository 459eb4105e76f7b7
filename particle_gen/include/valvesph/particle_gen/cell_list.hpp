// A uniform cell list over a fixed point set: neighbour loops within a radius. Dense bins over
// the points' bounding box (x fastest), points stored in bin order, so that a neighbour loop
// walks a few contiguous runs of memory; the visiting order is deterministic.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "valvesph/particle_gen/geometry.hpp"

namespace vsph::pgen {

class CellList {
 public:
  /// `radius`: the largest query radius; bins of edge radius / bins_per_radius (finer bins
  /// visit fewer far candidates; bins grow when the grid would get too large).
  CellList(const std::vector<Vec3>& points, double radius, int bins_per_radius = 1);
  /// Calls f(j, r2) for every point j within `radius` of p (radius <= the constructor's).
  template <class F>
  void for_neighbours(const Vec3& p, double radius, F&& f) const {
    for_slots(p, radius, [&](uint32_t q, double d2) { f(order_[q], d2); });
  }
  /// The same by slot q in bin order: slot_point(q), slot_index(q) (contiguous memory).
  template <class F>
  void for_slots(const Vec3& p, double radius, F&& f) const {
    if (sorted_.empty()) return;
    const double r2 = radius * radius;
    const long s = long(std::ceil(radius / bin_ - 1e-9));
    const long cx = coord(p.x(), 0), cy = coord(p.y(), 1), cz = coord(p.z(), 2);
    const long x0 = std::max(0L, cx - s), x1 = std::min(n_[0] - 1, cx + s);
    if (x0 > x1) return;
    for (long z = std::max(0L, cz - s); z <= std::min(n_[2] - 1, cz + s); ++z)
      for (long y = std::max(0L, cy - s); y <= std::min(n_[1] - 1, cy + s); ++y) {
        const size_t row = (size_t(z) * n_[1] + y) * n_[0];
        for (uint32_t q = start_[row + x0], e = start_[row + x1 + 1]; q < e; ++q) {
          const double d2 = (sorted_[q] - p).squaredNorm();
          if (d2 <= r2) f(q, d2);
        }
      }
  }
  /// Distance from p to the nearest point (skipping index `self`); +inf beyond the radius.
  double nearest_distance(const Vec3& p, long self = -1) const;
  double cell() const { return radius_; }
  const Vec3& slot_point(uint32_t q) const { return sorted_[q]; }
  uint32_t slot_index(uint32_t q) const { return order_[q]; }
  size_t size() const { return sorted_.size(); }

 private:
  long coord(double x, int d) const { return long(std::floor((x - lo_[d]) / bin_)); }
  double radius_, bin_;
  Vec3 lo_ = Vec3::Zero();
  long n_[3] = {0, 0, 0};
  std::vector<uint32_t> start_;  // bin b holds sorted_[start_[b] .. start_[b + 1])
  std::vector<uint32_t> order_;  // original index of each sorted point
  std::vector<Vec3> sorted_;     // positions in bin order
};

/// Smallest distance between two points of the set (0 for fewer than two points is avoided:
/// returns +inf). `cap` bounds the search.
double smallest_distance(const std::vector<Vec3>& points, double cap);
/// Smallest distance between a point of `a` and a point of `b` (+inf if none within cap).
double smallest_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double cap);

}  // namespace vsph::pgen
