#include "valvesph/structure/leaflet_columns.hpp"

namespace vsph::structure {

LeafletColumns leaflet_columns(const std::vector<int32_t>& layer,
                               const std::vector<int32_t>& sheet) {
  const size_t n = layer.size();
  int layers = 0;
  while (size_t(layers) < n && layer[layers] == layers) ++layers;
  if (layers < 2 || n % size_t(layers) != 0 || sheet.size() != n) return {};
  LeafletColumns c;
  c.layers = layers;
  c.first.reserve(n / layers);
  for (size_t i = 0; i < n; i += layers) {
    for (int k = 0; k < layers; ++k)
      if (layer[i + k] != k || sheet[i + k] != sheet[i]) return {};
    c.first.push_back(int32_t(i));
  }
  return c;
}

double column_thickness(const std::vector<Vec3>& x, int32_t first, int layers) {
  return (x[first + layers - 1] - x[first]).norm() * layers / (layers - 1);
}

}  // namespace vsph::structure
