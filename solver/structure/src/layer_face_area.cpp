#include "valvesph/structure/layer_face_area.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>

#include "valvesph/core/check.hpp"
#include "valvesph/core/point_grid.hpp"

namespace vsph::structure {

std::vector<double> layer_face_areas(const std::vector<Vec3>& X, const std::vector<double>& V,
                                     const std::vector<int32_t>& layer,
                                     const std::vector<int32_t>& sheet, double spacing,
                                     double search, size_t* found) {
  const size_t n = X.size();
  VSPH_CHECK(V.size() == n && layer.size() == n && sheet.size() == n,
             "layer_face_areas: position, volume, layer and sheet sizes differ");
  VSPH_CHECK(spacing > 0.0 && search > 0.0, "layer_face_areas: spacing and search must be > 0");
  std::vector<double> area(n);
  size_t from_layers = 0;
  const PointGrid grid(X, search);
  for (size_t i = 0; i < n; ++i) {
    double d = std::numeric_limits<double>::infinity();
    grid.for_each_within(X[i], search, [&](int32_t k) {
      if (sheet[k] == sheet[i] && std::abs(layer[k] - layer[i]) == 1)
        d = std::min(d, (X[k] - X[i]).norm());
    });
    const bool layered = std::isfinite(d) && d > 0.0;
    area[i] = V[i] / (layered ? d : spacing);
    from_layers += layered;
  }
  if (found) *found = from_layers;
  return area;
}

}  // namespace vsph::structure
