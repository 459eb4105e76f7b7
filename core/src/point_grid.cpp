#include "valvesph/core/point_grid.hpp"

#include <cmath>

#include "valvesph/core/check.hpp"

namespace vsph {

PointGrid::PointGrid(const std::vector<Vec3>& points, double cell) : pts_(points), cell_(cell) {
  VSPH_CHECK(cell > 0.0, "PointGrid: cell size must be > 0, got " << cell);
  Vec3 lo = Vec3::Constant(0.0), hi = Vec3::Constant(0.0);
  if (!points.empty()) {
    lo = hi = points[0];
    for (const Vec3& p : points) {
      VSPH_CHECK(p.allFinite(), "PointGrid: non-finite particle position");
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  lo_ = lo;
  const Vec3 n = ((hi - lo) / cell).array().floor() + 1.0;
  VSPH_CHECK(n.prod() < 2.0e8, "PointGrid: " << n.prod() << " cells (domain/cell too large)");
  nx_ = int(n.x());
  ny_ = int(n.y());
  nz_ = int(n.z());
  const int64_t cells = int64_t(nx_) * ny_ * nz_;
  std::vector<int64_t> cell_id(points.size());
  start_.assign(cells + 1, 0);
  for (size_t i = 0; i < points.size(); ++i) {
    const Vec3 q = (points[i] - lo_) / cell_;
    cell_id[i] = cell_of(std::min(int(q.x()), nx_ - 1), std::min(int(q.y()), ny_ - 1),
                         std::min(int(q.z()), nz_ - 1));
    ++start_[cell_id[i] + 1];
  }
  for (int64_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  order_.resize(points.size());
  std::vector<int32_t> fill(start_.begin(), start_.end() - 1);
  for (size_t i = 0; i < points.size(); ++i) order_[fill[cell_id[i]]++] = int32_t(i);
}

}  // namespace vsph
