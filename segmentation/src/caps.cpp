#include "valvesph/segmentation/caps.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <sstream>

#include "valvesph/core/check.hpp"
#include "valvesph/core/log.hpp"

namespace vsph::seg {
namespace {

// A cap matches a loop when the loop lies within this fraction of the cap's diameter of its
// plane and disc: openings of one lumen are at least a diameter apart.
constexpr double kMatchFraction = 0.1;

std::string fmt(const Vector3d& p) {
  std::ostringstream s;
  s.precision(4);
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

// The triangles `tris` of m as a mesh of their own points.
TriMesh submesh(const TriMesh& m, const std::vector<int>& tris) {
  TriMesh s;
  std::map<int, int> idx;
  for (int t : tris) {
    std::array<int, 3> f;
    for (int e = 0; e < 3; ++e) {
      auto [it, fresh] = idx.try_emplace(m.tris[t][e], static_cast<int>(s.points.size()));
      if (fresh) s.points.push_back(m.points[m.tris[t][e]]);
      f[e] = it->second;
    }
    s.tris.push_back(f);
  }
  return s;
}

// Connected pieces of a mesh (triangles sharing a point), as triangle index lists.
std::vector<std::vector<int>> pieces(const TriMesh& m) {
  std::vector<int> parent(m.points.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (const auto& f : m.tris) {
    parent[find(f[1])] = find(f[0]);
    parent[find(f[2])] = find(f[0]);
  }
  std::map<int, std::vector<int>> by_root;
  for (size_t t = 0; t < m.tris.size(); ++t)
    by_root[find(m.tris[t][0])].push_back(static_cast<int>(t));
  std::vector<std::vector<int>> out;
  for (auto& [r, ts] : by_root) out.push_back(std::move(ts));
  return out;
}

// Largest in-plane distance of `pts` from the plane's centre, and largest height off it.
std::pair<double, double> extent_in_plane(const std::vector<Vector3d>& pts, const CapPlane& c) {
  double radial = 0, off = 0;
  for (const auto& p : pts) {
    const double h = (p - c.centre).dot(c.normal);
    off = std::max(off, std::abs(h));
    radial = std::max(radial, (p - c.centre - h * c.normal).norm());
  }
  return {radial, off};
}

// Appends triangles (and the new points they use) keeping every point and cell field sized.
void append(TriMesh& m, const std::vector<Vector3d>& pts, const std::vector<std::array<int, 3>>& t,
            int opening) {
  m.points.insert(m.points.end(), pts.begin(), pts.end());
  for (auto& [name, v] : m.point_data) v.resize(m.points.size(), 0.0);
  std::vector<int>& tag = m.cell_data["opening_id"];
  tag.resize(m.tris.size(), -1);
  m.tris.insert(m.tris.end(), t.begin(), t.end());
  for (auto& [name, v] : m.cell_data) v.resize(m.tris.size(), name == "opening_id" ? opening : -1);
}

// Stitches the cap into the loop when its border points coincide with the loop's points.
bool stitch(TriMesh& lumen, const std::vector<int>& loop, const Cap& cap, double tol, int id) {
  auto border = boundary_loops(cap.mesh);
  if (border.size() != 1 || border[0].size() != loop.size()) return false;
  std::map<int, int> to_lumen;
  for (int b : border[0]) {
    int best = -1;
    double d = tol;
    for (int v : loop)
      if (double e = (cap.mesh.points[b] - lumen.points[v]).norm(); e <= d) d = e, best = v;
    if (best < 0) return false;
    to_lumen[b] = best;
  }
  std::vector<int> hit;
  for (auto& [b, v] : to_lumen) hit.push_back(v);
  std::sort(hit.begin(), hit.end());
  if (std::unique(hit.begin(), hit.end()) != hit.end()) return false;
  std::vector<Vector3d> fresh;
  const int base = static_cast<int>(lumen.points.size());
  for (size_t p = 0; p < cap.mesh.points.size(); ++p)
    if (!to_lumen.count(static_cast<int>(p))) {
      to_lumen[static_cast<int>(p)] = base + static_cast<int>(fresh.size());
      fresh.push_back(cap.mesh.points[p]);
    }
  std::vector<std::array<int, 3>> tris;
  for (const auto& f : cap.mesh.tris)
    tris.push_back({to_lumen[f[0]], to_lumen[f[1]], to_lumen[f[2]]});
  // The lumen's triangles run its border a -> b; a consistently oriented cap runs b -> a.
  const int a = loop[0], b = loop[1];
  bool same = false;
  for (const auto& f : tris)
    for (int e = 0; e < 3; ++e) same |= f[e] == a && f[(e + 1) % 3] == b;
  if (same)
    for (auto& f : tris) std::swap(f[1], f[2]);
  append(lumen, fresh, tris, id);
  return true;
}

}  // namespace

CapPlane cap_plane(const Cap& cap) {
  CapPlane c;
  Vector3d s = Vector3d::Zero(), m = Vector3d::Zero();
  for (size_t t = 0; t < cap.mesh.tris.size(); ++t) {
    const auto& f = cap.mesh.tris[t];
    const Vector3d &a = cap.mesh.points[f[0]], &b = cap.mesh.points[f[1]],
                   &d = cap.mesh.points[f[2]];
    const Vector3d av = 0.5 * (b - a).cross(d - a);
    s += av;
    c.area_mm2 += av.norm();
    m += av.norm() * (a + b + d) / 3.0;
  }
  const std::string who = cap.source + ": cap '" + cap.name + "'";
  VSPH_CHECK(c.area_mm2 > 0, who << " has no area");
  // A flat, consistently oriented disc has |sum of area vectors| = its area.
  VSPH_CHECK(s.norm() > 0.9 * c.area_mm2,
             who << " is not a flat, consistently oriented disc (|sum of area vectors| = "
                 << s.norm() << " mm2, area " << c.area_mm2 << " mm2)");
  c.centre = m / c.area_mm2;
  c.normal = s.normalized();
  c.diameter_mm = std::sqrt(4 * c.area_mm2 / std::numbers::pi);
  c.out_of_plane_mm = extent_in_plane(cap.mesh.points, c).second;
  VSPH_CHECK(c.out_of_plane_mm <= kMatchFraction * c.diameter_mm,
             who << " is not planar (points up to " << c.out_of_plane_mm
                 << " mm off its plane; diameter " << c.diameter_mm << " mm)");
  return c;
}

std::vector<Cap> split_cap_file(const TriMesh& m, const std::string& array,
                                const std::string& source, const std::vector<int>& only) {
  std::vector<std::vector<int>> groups;
  if (auto it = m.cell_data.find(array); it != m.cell_data.end()) {
    std::map<int, std::vector<int>> by_value;
    for (size_t t = 0; t < m.tris.size(); ++t)
      if (only.empty() || std::count(only.begin(), only.end(), it->second[t]))
        by_value[it->second[t]].push_back(static_cast<int>(t));
    for (int v : only)
      VSPH_CHECK(by_value.count(v),
                 source << ": inputs.cap_ids: no cell with " << array << " = " << v);
    for (auto& [v, ts] : by_value) groups.push_back(std::move(ts));
  } else {
    VSPH_CHECK(only.empty(),
               source << ": inputs.cap_ids given but the file has no cell array " << array);
    groups = pieces(m);
  }
  std::vector<Cap> caps;
  for (const auto& g : groups) caps.push_back({"", "outlet", submesh(m, g), source});
  std::vector<double> area;
  for (auto& c : caps) area.push_back(surface_area(c.mesh));
  std::vector<size_t> order(caps.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return area[a] > area[b]; });
  std::vector<Cap> out;
  for (size_t i = 0; i < order.size(); ++i) {
    out.push_back(std::move(caps[order[i]]));
    out.back().name = i == 0 ? "inlet" : "outlet_" + std::to_string(i);
    out.back().kind = i == 0 ? "inlet" : "outlet";
  }
  return out;
}

void close_with_caps(TriMesh& lumen, const std::vector<Cap>& caps, const std::string& source) {
  std::vector<CapPlane> planes;
  for (const auto& c : caps) planes.push_back(cap_plane(c));
  const auto loops = boundary_loops(lumen);
  std::vector<int> cap_of_loop(loops.size(), -1), loop_of_cap(caps.size(), -1);
  for (size_t l = 0; l < loops.size(); ++l) {
    std::vector<Vector3d> pts;
    Vector3d centroid = Vector3d::Zero();
    for (int v : loops[l]) pts.push_back(lumen.points[v]), centroid += lumen.points[v];
    centroid /= double(pts.size());
    double best = 1e300;
    for (size_t k = 0; k < caps.size(); ++k) {
      const double tol = kMatchFraction * planes[k].diameter_mm;
      auto [radial, off] = extent_in_plane(pts, planes[k]);
      const double cap_r = extent_in_plane(caps[k].mesh.points, planes[k]).first;
      const double d = (centroid - planes[k].centre).norm();
      if (off <= tol && radial <= cap_r + tol && d < best) best = d, cap_of_loop[l] = int(k);
    }
    VSPH_CHECK(cap_of_loop[l] >= 0, source << ": open boundary loop around " << fmt(centroid)
                                           << " mm (" << pts.size()
                                           << " edges) is closed by none of the caps");
    const int k = cap_of_loop[l];
    VSPH_CHECK(loop_of_cap[k] < 0,
               caps[k].source << ": cap '" << caps[k].name << "' matches two open boundary loops");
    loop_of_cap[k] = static_cast<int>(l);
  }
  for (size_t k = 0; k < caps.size(); ++k)
    VSPH_CHECK(loop_of_cap[k] >= 0,
               caps[k].source << ": cap '" << caps[k].name << "' (centre " << fmt(planes[k].centre)
                              << " mm) closes none of the lumen's open boundary loops");
  lumen.cell_data["opening_id"].resize(lumen.tris.size(), -1);
  for (size_t k = 0; k < caps.size(); ++k) {
    const auto& loop = loops[loop_of_cap[k]];
    if (stitch(lumen, loop, caps[k], 1e-4 * planes[k].diameter_mm, static_cast<int>(k))) continue;
    const size_t before = lumen.tris.size();
    cap_loops(lumen, {loop});
    for (size_t t = before; t < lumen.tris.size(); ++t)
      lumen.cell_data["opening_id"][t] = static_cast<int>(k);
    log::info() << caps[k].source << ": cap '" << caps[k].name
                << "' does not share the loop's points; the loop is closed by a fan";
  }
  VSPH_CHECK(is_closed(lumen), source << ": the lumen is not closed after adding its caps");
}

std::vector<Opening> openings_from_caps(TriMesh& lumen, const std::vector<Cap>& caps,
                                        bool lumen_closed_by_caps, double probe_mm,
                                        const std::string& source) {
  std::vector<Opening> out;
  std::vector<CapPlane> planes;
  for (const auto& c : caps) planes.push_back(cap_plane(c));
  if (lumen_closed_by_caps) {
    InsideTest inside(lumen);
    for (size_t k = 0; k < caps.size(); ++k) {
      Vector3d n = planes[k].normal;
      const Vector3d c = planes[k].centre;
      if (inside.inside(c + probe_mm * n) && !inside.inside(c - probe_mm * n)) n = -n;
      VSPH_CHECK(inside.inside(c - probe_mm * n) && !inside.inside(c + probe_mm * n),
                 caps[k].source << ": cap '" << caps[k].name
                                << "': no inside/outside side at its centre " << fmt(c) << " mm");
      out.push_back({caps[k].name, caps[k].kind, c, n, planes[k].area_mm2, planes[k].diameter_mm});
    }
    return out;
  }
  std::vector<OpeningSpec> specs;
  for (size_t k = 0; k < caps.size(); ++k)
    specs.push_back({caps[k].name, caps[k].kind, planes[k].centre, planes[k].normal});
  out = measure_openings(lumen, specs, probe_mm, source);
  for (size_t k = 0; k < caps.size(); ++k) {
    const double ratio = planes[k].area_mm2 / out[k].area_mm2;
    VSPH_CHECK(ratio > 0.5 && ratio < 2.0,
               caps[k].source << ": cap '" << caps[k].name << "' area " << planes[k].area_mm2
                              << " mm2 does not match the lumen cross-section " << out[k].area_mm2
                              << " mm2 where it sits");
    log::info() << "segment: cap '" << caps[k].name << "' area " << planes[k].area_mm2
                << " mm2, lumen section " << out[k].area_mm2 << " mm2";
    const Vector3d n =
        planes[k].normal.dot(out[k].normal) < 0 ? Vector3d(-planes[k].normal) : planes[k].normal;
    out[k].centre = planes[k].centre;
    out[k].normal = n;
    out[k].area_mm2 = planes[k].area_mm2;
    out[k].diameter_mm = planes[k].diameter_mm;
  }
  return out;
}

TriMesh caps_of(const TriMesh& lumen) {
  std::vector<int> tris;
  auto it = lumen.cell_data.find("opening_id");
  if (it == lumen.cell_data.end()) return {};
  for (size_t t = 0; t < lumen.tris.size(); ++t)
    if (it->second[t] >= 0) tris.push_back(static_cast<int>(t));
  TriMesh c = submesh(lumen, tris);
  auto& id = c.cell_data["opening_id"];
  for (int t : tris) id.push_back(it->second[t]);
  return c;
}

}  // namespace vsph::seg
