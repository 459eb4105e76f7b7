#include "valvesph/particle_gen/native_aortic.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "valvesph/core/check.hpp"
#include "valvesph/particle_gen/geometry.hpp"

namespace vsph::pgen {

TriMesh sheet_mid_surface(const TriMesh& sheet) {
  SurfaceIndex S(sheet);
  if (!S.closed()) return sheet;
  const double eps = 1e-6 * std::sqrt(S.area());
  const double sign = S.volume() < 0 ? -1.0 : 1.0;  // outward normals
  // Distance across the sheet from each triangle, inwards along its normal.
  std::vector<double> across(sheet.tris.size(), -1);
  std::vector<std::pair<double, double>> by_t;  // (distance, area) for the weighted median
  for (size_t f = 0; f < sheet.tris.size(); ++f) {
    const auto& t = sheet.tris[f];
    const Vec3 c = (sheet.points[t[0]] + sheet.points[t[1]] + sheet.points[t[2]]) / 3.0;
    const Vec3 n = sign * S.face_normal(int(f));
    const double dist = S.ray_distance(c - n * eps, -n);
    across[f] = dist > 0 ? dist + eps : -1;
    if (across[f] > 0) by_t.push_back({across[f], S.face_area(int(f))});
  }
  VSPH_CHECK(!by_t.empty(), sheet.name << ": cannot measure the sheet thickness");
  std::sort(by_t.begin(), by_t.end());
  double total = 0, acc = 0, median = by_t.front().first;
  for (auto& x : by_t) total += x.second;
  for (auto& x : by_t) {
    acc += x.second;
    if (acc >= 0.5 * total) {
      median = x.first;
      break;
    }
  }
  // The two faces of the sheet are thin; the rim faces see across the whole leaflet.
  std::vector<bool> thin(sheet.tris.size());
  for (size_t f = 0; f < thin.size(); ++f) thin[f] = across[f] > 0 && across[f] < 2 * median;
  TriMesh faces = submesh(sheet, thin);
  SurfaceIndex F(faces);
  std::vector<int> comp;
  const int nc = F.components(comp);
  std::vector<double> carea(nc, 0);
  for (size_t f = 0; f < comp.size(); ++f) carea[comp[f]] += F.face_area(int(f));
  const int side = int(std::max_element(carea.begin(), carea.end()) - carea.begin());
  std::vector<bool> keep(comp.size());
  for (size_t f = 0; f < comp.size(); ++f) keep[f] = comp[f] == side;
  TriMesh mid = submesh(faces, keep);
  mid.name = sheet.name;
  // Each vertex moves half the local thickness inwards along the sheet's vertex normal.
  SurfaceIndex M(mid);
  std::vector<Vec3> moved(mid.points.size());
  std::vector<double>& thickness = mid.point_data[kThicknessField];
  thickness.assign(mid.points.size(), median);
  for (size_t v = 0; v < mid.points.size(); ++v) {
    // The one-sided mesh's normal (the closed sheet's would tilt at the rim).
    const Vec3 n = sign * M.normal_at(M.closest(mid.points[v]));
    double t = S.ray_distance(mid.points[v] - n * eps, -n) + eps;
    if (!(t > eps && t < 2 * median)) t = median;
    thickness[v] = t;
    moved[v] = mid.points[v] - n * (0.5 * t);
  }
  mid.points = moved;
  return mid;
}

void place_mesh(TriMesh& m, const Vec3& source, const Vec3& source_axis, const Vec3& target,
                const Vec3& target_axis, double scale) {
  const Eigen::Quaterniond q =
      Eigen::Quaterniond::FromTwoVectors(source_axis.normalized(), target_axis.normalized());
  const Eigen::Matrix3d R = q.toRotationMatrix();
  for (auto& p : m.points) p = target + scale * (R * (p - source));
}

}  // namespace vsph::pgen
