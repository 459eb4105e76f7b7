#include "valvesph/particle_gen/mesh.hpp"

#include <cmath>

namespace vsph::pgen {

double mesh_area(const TriMesh& m) {
  double a = 0;
  for (const auto& t : m.tris)
    a += (m.points[t[1]] - m.points[t[0]]).cross(m.points[t[2]] - m.points[t[0]]).norm();
  return 0.5 * a;
}

double mesh_volume(const TriMesh& m) {
  double v = 0;  // divergence theorem: sum of signed tetrahedra from the origin
  for (const auto& t : m.tris) v += m.points[t[0]].dot(m.points[t[1]].cross(m.points[t[2]]));
  return std::abs(v) / 6;
}

TriMesh submesh(const TriMesh& m, const std::vector<bool>& keep) {
  TriMesh out;
  out.name = m.name;
  std::vector<int> map(m.points.size(), -1);
  for (size_t f = 0; f < m.tris.size(); ++f) {
    if (!keep[f]) continue;
    std::array<int, 3> t;
    for (int q = 0; q < 3; ++q) {
      int& id = map[m.tris[f][q]];
      if (id < 0) {
        id = static_cast<int>(out.points.size());
        out.points.push_back(m.points[m.tris[f][q]]);
        if (!m.point_thickness.empty())
          out.point_thickness.push_back(m.point_thickness[m.tris[f][q]]);
      }
      t[q] = id;
    }
    out.tris.push_back(t);
    if (!m.cell_region.empty()) out.cell_region.push_back(m.cell_region[f]);
    if (!m.cell_opening.empty()) out.cell_opening.push_back(m.cell_opening[f]);
  }
  return out;
}

}  // namespace vsph::pgen
