#include "valvesph/segmentation/label_grid.hpp"

#include <algorithm>
#include <cmath>

namespace vsph::seg {

int32_t LabelGrid::label_at(const Eigen::Vector3d& p) const {
  Eigen::Vector3d c = to_index(p);
  int i = static_cast<int>(std::lround(c.x())), j = static_cast<int>(std::lround(c.y())),
      k = static_cast<int>(std::lround(c.z()));
  return inside(i, j, k) ? labels[index(i, j, k)] : 0;
}

size_t LabelGrid::count_label(int32_t label) const {
  return static_cast<size_t>(std::count(labels.begin(), labels.end(), label));
}

}  // namespace vsph::seg
