// Uniform cell list over a fixed point cloud: all points within a radius of a query point.
// Used for the solid's reference neighbourhoods and contact search, and for the metrics'
// leaflet separation checks. Tested against brute force.
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <vector>

namespace vsph {

class PointGrid {
 public:
  using Vec3 = Eigen::Vector3d;
  /// Bins `points` into cubic cells of edge `cell` (> 0).
  PointGrid(const std::vector<Vec3>& points, double cell);
  /// Calls f(j) for every point j > above with |p - points[j]| < radius (radius <= cell);
  /// above = i visits each pair (i, j) of a self-search once, without the distance test
  /// for j <= i.
  template <class Fn>
  void for_each_within(const Vec3& p, double radius, Fn&& f, int32_t above = -1) const;

 private:
  int64_t cell_of(int ix, int iy, int iz) const { return (int64_t(iz) * ny_ + iy) * nx_ + ix; }
  const std::vector<Vec3>& pts_;
  double cell_;
  Vec3 lo_;
  int nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<int32_t> start_;  // cell c holds order_[start_[c] .. start_[c+1])
  std::vector<int32_t> order_;
};

template <class Fn>
void PointGrid::for_each_within(const Vec3& p, double radius, Fn&& f, int32_t above) const {
  const double r2 = radius * radius;
  const Vec3 q = (p - lo_) / cell_;
  const int cx = int(std::floor(q.x())), cy = int(std::floor(q.y())), cz = int(std::floor(q.z()));
  for (int iz = std::max(cz - 1, 0); iz <= std::min(cz + 1, nz_ - 1); ++iz)
    for (int iy = std::max(cy - 1, 0); iy <= std::min(cy + 1, ny_ - 1); ++iy)
      for (int ix = std::max(cx - 1, 0); ix <= std::min(cx + 1, nx_ - 1); ++ix) {
        const int64_t c = cell_of(ix, iy, iz);
        for (int32_t k = start_[c]; k < start_[c + 1]; ++k) {
          const int32_t j = order_[k];
          if (j > above && (pts_[j] - p).squaredNorm() < r2) f(j);
        }
      }
}

}  // namespace vsph
