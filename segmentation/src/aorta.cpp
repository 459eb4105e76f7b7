#include "valvesph/segmentation/aorta.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "valvesph/core/check.hpp"
#include "valvesph/core/log.hpp"

namespace vsph::seg {

namespace {

// Depth (voxels) of the slab along each image face in which label fragments on the face are
// joined into one opening: a cut made on a ragged slice is solid a slice or two in.
constexpr int kBorderSlabVoxels = 3;

Vector3d tri_normal(const TriMesh& m, int t) {
  const auto& f = m.tris[t];
  Vector3d n = (m.points[f[1]] - m.points[f[0]]).cross(m.points[f[2]] - m.points[f[0]]);
  return n.norm() > 0 ? Vector3d(n.normalized()) : Vector3d::Zero();
}

// Nearest triangle crossed by the ray p + s d, s > 0 (Moller and Trumbore 1997, J Graphics
// Tools 2:21, ray-triangle intersection); -1 if none.
int first_hit(const TriMesh& m, const Vector3d& p, const Vector3d& d) {
  int best = -1;
  double best_s = 1e300;
  for (size_t t = 0; t < m.tris.size(); ++t) {
    const auto& f = m.tris[t];
    Vector3d e1 = m.points[f[1]] - m.points[f[0]], e2 = m.points[f[2]] - m.points[f[0]];
    Vector3d q = d.cross(e2);
    double det = e1.dot(q);
    if (std::abs(det) < 1e-14) continue;
    Vector3d r = p - m.points[f[0]];
    double u = r.dot(q) / det;
    if (u < 0 || u > 1) continue;
    Vector3d w = r.cross(e1);
    double v = d.dot(w) / det;
    if (v < 0 || u + v > 1) continue;
    double s = e2.dot(w) / det;
    if (s > 0 && s < best_s) best_s = s, best = static_cast<int>(t);
  }
  return best;
}

}  // namespace

std::vector<OpeningSpec> openings_at_image_border(const LabelGrid& g, int32_t label) {
  struct Patch {
    Vector3d centre, normal;
    size_t n;
  };
  std::vector<Patch> patches;
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      const int depth = std::min(kBorderSlabVoxels, g.size[a]);
      const int nb = g.size[b], ncc = g.size[c];
      // Slab voxel (u, v, w): w voxels in from this face.
      auto at = [&](int u, int v, int w) {
        Eigen::Vector3i ijk;
        ijk[a] = side ? g.size[a] - 1 - w : w, ijk[b] = u, ijk[c] = v;
        return g.index(ijk.x(), ijk.y(), ijk.z());
      };
      auto slab = [&](int u, int v, int w) {
        return u + static_cast<size_t>(nb) * (v + static_cast<size_t>(ncc) * w);
      };
      // Pieces of the label in the slab (26-connected): a ragged cut's fragments on the face
      // join a few voxels in, so each piece touching the face is one opening.
      std::vector<int> piece(static_cast<size_t>(nb) * ncc * depth, -1);
      std::vector<Vector3d> sum;
      std::vector<size_t> count;
      for (int v0 = 0; v0 < ncc; ++v0)
        for (int u0 = 0; u0 < nb; ++u0) {
          if (piece[slab(u0, v0, 0)] >= 0 || g.labels[at(u0, v0, 0)] != label) continue;
          const int id = static_cast<int>(sum.size());
          sum.push_back(Vector3d::Zero());
          count.push_back(0);
          std::vector<Eigen::Vector3i> stack{{u0, v0, 0}};
          piece[slab(u0, v0, 0)] = id;
          while (!stack.empty()) {
            const Eigen::Vector3i q = stack.back();
            stack.pop_back();
            if (q.z() == 0) sum[id] += g.world(at(q.x(), q.y(), 0)), ++count[id];
            for (int dw = -1; dw <= 1; ++dw)
              for (int dv = -1; dv <= 1; ++dv)
                for (int du = -1; du <= 1; ++du) {
                  const int u = q.x() + du, v = q.y() + dv, w = q.z() + dw;
                  if (u < 0 || v < 0 || w < 0 || u >= nb || v >= ncc || w >= depth) continue;
                  if (piece[slab(u, v, w)] >= 0 || g.labels[at(u, v, w)] != label) continue;
                  piece[slab(u, v, w)] = id;
                  stack.push_back({u, v, w});
                }
          }
        }
      for (size_t id = 0; id < sum.size(); ++id) {
        if (count[id] < 4) continue;  // a few stray voxels are not an opening
        Vector3d normal = g.direction.col(a) * (side ? 1.0 : -1.0);
        // The surface closes half a voxel beyond the last voxel centre.
        patches.push_back(
            {sum[id] / double(count[id]) + 0.5 * g.spacing[a] * normal, normal, count[id]});
      }
    }
  std::sort(patches.begin(), patches.end(), [](auto& x, auto& y) { return x.n > y.n; });
  std::vector<OpeningSpec> out;
  for (size_t i = 0; i < patches.size(); ++i)
    out.push_back({i == 0 ? "inlet" : "outlet_" + std::to_string(i), i == 0 ? "inlet" : "outlet",
                   patches[i].centre, patches[i].normal});
  return out;
}

std::vector<Opening> measure_openings(TriMesh& lumen, const std::vector<OpeningSpec>& specs,
                                      double probe_mm, const std::string& source) {
  InsideTest test(lumen);
  const auto adj = triangle_neighbours(lumen);
  std::vector<int>& tag = lumen.cell_data["opening_id"];
  tag.assign(lumen.tris.size(), -1);
  std::vector<Opening> out;
  for (size_t k = 0; k < specs.size(); ++k) {
    const OpeningSpec& s = specs[k];
    VSPH_CHECK(s.normal.norm() > 0, source << ": opening '" << s.name << "': zero normal");
    for (size_t j = 0; j < k; ++j)
      VSPH_CHECK(specs[j].name != s.name,
                 source << ": opening name '" << s.name << "' given twice");
    Vector3d n = s.normal.normalized();
    bool in_minus = test.inside(s.centre - probe_mm * n),
         in_plus = test.inside(s.centre + probe_mm * n);
    VSPH_CHECK(in_minus != in_plus,
               source << ": opening '" << s.name << "': centre " << s.centre.transpose()
                      << " mm is not on a lumen opening (check the centre, normal and unit)");
    if (in_plus) n = -n;  // n now points out of the lumen
    const Vector3d p0 = s.centre - probe_mm * n;
    auto loops = plane_section(lumen, p0, n);
    VSPH_CHECK(!loops.empty(), source << ": opening '" << s.name << "': no lumen cross-section");
    double best = 1e300, area = 0;
    Vector3d centroid = p0;
    for (const auto& l : loops) {
      Vector3d c;
      double a = loop_area(l, n, &c);
      // The loop around the opening's centre: nearest centroid among loops around p0.
      double d = (c - p0).norm();
      if (d < best) best = d, area = a, centroid = c;
    }
    Opening o{s.name, s.kind, centroid + (s.centre - centroid).dot(n) * n,
              n,      area,   std::sqrt(4 * area / std::numbers::pi)};
    // Cap: the flat patch the ray from the section's centroid along the normal first hits,
    // grown across edges while the triangle normals stay within 15 degrees of it (or have no
    // normal). A hit on a face turned more than 45 degrees from the normal is a wall, no cap.
    int hit = first_hit(lumen, centroid, n);
    if (hit >= 0 && std::abs(tri_normal(lumen, hit).dot(n)) < std::cos(std::numbers::pi / 4)) {
      log::warn() << source << ": opening '" << s.name
                  << "': no flat end found along its normal; its cap is not tagged";
      hit = -1;
    }
    if (hit >= 0) {
      const Vector3d n0 = tri_normal(lumen, hit);
      std::vector<int> stack{hit};
      tag[hit] = static_cast<int>(k);
      while (!stack.empty()) {
        int t = stack.back();
        stack.pop_back();
        // Degenerate (zero-area) triangles have no normal; they pass the flood on.
        for (int u : adj[t])
          if (tag[u] < 0 &&
              (tri_normal(lumen, u).isZero() ||
               tri_normal(lumen, u).dot(n0) > std::cos(15.0 * std::numbers::pi / 180))) {
            tag[u] = static_cast<int>(k);
            stack.push_back(u);
          }
      }
    }
    for (const Opening& p : out)
      VSPH_CHECK((p.centre - o.centre).norm() > 0.25 * std::min(p.diameter_mm, o.diameter_mm) ||
                     p.normal.dot(o.normal) < 0.9,
                 source << ": openings '" << p.name << "' and '" << o.name
                        << "' are the same lumen cross-section at " << o.centre.transpose()
                        << " mm (fragments of one cut?); declare the openings in inputs.openings "
                           "or clean the label map there");
    out.push_back(o);
  }
  return out;
}

json opening_json(const Opening& o) {
  return {{"name", o.name},
          {"kind", o.kind},
          {"centre", {o.centre.x(), o.centre.y(), o.centre.z()}},
          {"normal", {o.normal.x(), o.normal.y(), o.normal.z()}},
          {"area_mm2", o.area_mm2},
          {"diameter_mm", o.diameter_mm}};
}

json lumen_measurements(const TriMesh& lumen, const std::vector<Opening>& openings) {
  auto m = [](double v, const char* unit, const char* def) {
    return json{{"value", v}, {"unit", unit}, {"definition", def}};
  };
  double cap = 0;
  auto it = lumen.cell_data.find("opening_id");
  for (size_t t = 0; t < lumen.tris.size(); ++t)
    if (it != lumen.cell_data.end() && it->second[t] >= 0) cap += triangle_area(lumen, t);
  const double total = surface_area(lumen);
  json M = {
      {"lumen_volume",
       m(signed_volume(lumen), "mm3", "volume enclosed by the closed lumen surface")},
      {"lumen_surface_area", m(total, "mm2", "area of the closed lumen surface, caps included")},
      {"wall_area", m(total - cap, "mm2", "lumen surface area less the opening caps")},
      {"opening_count", m(static_cast<double>(openings.size()), "1", "inlets and outlets")}};
  for (const auto& o : openings) {
    M["opening_" + o.name + "_diameter"] =
        m(o.diameter_mm, "mm", "equivalent diameter sqrt(4 A / pi) of the opening");
    M["opening_" + o.name + "_area"] =
        m(o.area_mm2, "mm2", "lumen cross-section area at the opening");
  }
  return M;
}

}  // namespace vsph::seg
