#include "valvesph/phantom/label_volume.hpp"

#include <algorithm>
#include <cmath>

#include "valvesph/core/check.hpp"

namespace vsph::phantom {

LabelVolume::LabelVolume(Eigen::Vector3d lo_mm, Eigen::Vector3d hi_mm, double spacing)
    : origin_mm(lo_mm), spacing_mm(spacing) {
  VSPH_CHECK(spacing > 0, "phantom: voxel size " << spacing << " mm must be positive");
  for (int a = 0; a < 3; ++a)
    size[a] = static_cast<int>(std::ceil((hi_mm[a] - lo_mm[a]) / spacing)) + 1;
  labels.assign(static_cast<size_t>(size.prod()), 0);
}

void LabelVolume::stamp_sphere(const Eigen::Vector3d& p, double r, uint8_t label) {
  Eigen::Vector3i lo, hi;
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::max(0, static_cast<int>(std::floor((p[a] - r - origin_mm[a]) / spacing_mm)));
    hi[a] = std::min(size[a] - 1, static_cast<int>(std::ceil((p[a] + r - origin_mm[a]) / spacing_mm)));
  }
  const double r2 = r * r;
  for (int k = lo.z(); k <= hi.z(); ++k)
    for (int j = lo.y(); j <= hi.y(); ++j)
      for (int i = lo.x(); i <= hi.x(); ++i)
        if ((centre_mm(i, j, k) - p).squaredNorm() <= r2) labels[index(i, j, k)] = label;
}

size_t LabelVolume::count(uint8_t label) const {
  return static_cast<size_t>(std::count(labels.begin(), labels.end(), label));
}

}  // namespace vsph::phantom
