#include "valvesph/segmentation/junctions.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <numeric>
#include <unordered_map>

#include "valvesph/core/check.hpp"
#include "valvesph/core/log.hpp"

namespace vsph::seg {
namespace {

// Lower case, spaces and hyphens as underscores.
std::string normalise(const std::string& s) {
  std::string o;
  for (char ch : s)
    o += (ch == ' ' || ch == '-') ? '_' : static_cast<char>(std::tolower((unsigned char)ch));
  return o;
}

struct Structure {
  int32_t value;
  std::vector<const char*> names;  // ours, TotalSegmentator's, 3D Slicer terminology's
};

// MM-WHS order (Zhuang 2016, Med Image Anal 31:77, relabelled 1-7) as TotalSegmentator's
// heartchambers_highres task numbers them.
const std::vector<Structure>& whole_heart() {
  static const std::vector<Structure> t = {
      {1, {"myocardium", "heart_myocardium", "left_ventricle_myocardium"}},
      {2, {"left_atrium", "heart_atrium_left"}},
      {3, {"left_ventricle", "heart_ventricle_left", "left_ventricle_of_heart"}},
      {4, {"right_atrium", "heart_atrium_right"}},
      {5, {"right_ventricle", "heart_ventricle_right", "right_ventricle_of_heart"}},
      {6, {"aorta"}},
      {7, {"pulmonary_artery"}}};
  return t;
}

const Structure* structure(const std::string& name) {
  const std::string n = normalise(name);
  for (const auto& s : whole_heart())
    for (const char* k : s.names)
      if (n == k) return &s;
  return nullptr;
}

}  // namespace

std::optional<int32_t> whole_heart_label(const std::string& name) {
  const Structure* s = structure(name);
  return s ? std::optional<int32_t>(s->value) : std::nullopt;
}

std::optional<Segment> find_segment(const LabelGrid& g, const std::string& name) {
  for (const auto& seg : g.segments)
    if (normalise(seg.name) == normalise(name)) return seg;
  if (const Structure* s = structure(name))
    for (const auto& seg : g.segments)
      if (structure(seg.name) == s) return seg;
  return std::nullopt;
}

std::vector<OpeningSpec> openings_at_label(const LabelGrid& g, int32_t lumen, int32_t neighbour,
                                           const std::string& name, const std::string& kind,
                                           const std::string& what) {
  struct Face {
    Vector3d centre, area;  // area vector: lumen voxel -> neighbour voxel, mm^2
  };
  std::vector<size_t> voxel;             // lumen voxels with a face on the neighbour
  std::vector<std::vector<Face>> faces;  // per such voxel
  std::unordered_map<size_t, int> node;  // voxel index -> position in `voxel`
  for (size_t idx = 0; idx < g.count(); ++idx) {
    if (g.labels[idx] != lumen) continue;
    const Eigen::Vector3i p = g.ijk(idx);
    std::vector<Face> f;
    for (int a = 0; a < 3; ++a)
      for (int s : {-1, 1}) {
        Eigen::Vector3i q = p;
        q[a] += s;
        if (!g.inside(q.x(), q.y(), q.z()) || g.labels[g.index(q.x(), q.y(), q.z())] != neighbour)
          continue;
        const Vector3d x = g.world(idx), y = g.world(q.cast<double>());
        const double fa = g.spacing[(a + 1) % 3] * g.spacing[(a + 2) % 3];
        f.push_back({0.5 * (x + y), fa * (y - x).normalized()});
      }
    if (f.empty()) continue;
    node[idx] = static_cast<int>(voxel.size());
    voxel.push_back(idx);
    faces.push_back(std::move(f));
  }
  VSPH_CHECK(!voxel.empty(), what << ": the lumen label " << lumen << " does not touch label "
                                  << neighbour << " anywhere in " << g.source.string());
  // Patches: voxels within 2 voxels of each other (a ragged junction is one patch).
  std::vector<int> parent(voxel.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (size_t n = 0; n < voxel.size(); ++n) {
    const Eigen::Vector3i p = g.ijk(voxel[n]);
    for (int dk = -2; dk <= 2; ++dk)
      for (int dj = -2; dj <= 2; ++dj)
        for (int di = -2; di <= 2; ++di) {
          const int i = p.x() + di, j = p.y() + dj, k = p.z() + dk;
          if (!g.inside(i, j, k)) continue;
          auto it = node.find(g.index(i, j, k));
          if (it != node.end()) parent[find(it->second)] = find(static_cast<int>(n));
        }
  }
  std::map<int, std::vector<Face>> patch;
  for (size_t n = 0; n < voxel.size(); ++n) {
    auto& pf = patch[find(static_cast<int>(n))];
    pf.insert(pf.end(), faces[n].begin(), faces[n].end());
  }
  std::vector<OpeningSpec> out;
  for (const auto& [root, pf] : patch) {
    if (pf.size() < 4) continue;  // a few stray voxel faces are no junction
    // Plane: area-weighted centroid of the faces, normal along their summed area vector (of
    // a staircase of voxel faces, the area vector of the surface it approximates).
    Vector3d c = Vector3d::Zero(), s = Vector3d::Zero();
    double area = 0;
    for (const auto& f : pf) c += f.area.norm() * f.centre, s += f.area, area += f.area.norm();
    c /= area;
    const Vector3d n = s.normalized();
    double ss = 0;
    for (const auto& f : pf) ss += f.area.norm() * std::pow((f.centre - c).dot(n), 2);
    const double rms = std::sqrt(ss / area);
    log::info() << what << ": junction of labels " << lumen << " and " << neighbour << ": "
                << pf.size() << " voxel faces, plane through " << c.transpose() << " mm, normal "
                << n.transpose() << ", rms " << rms << " mm off it";
    out.push_back({name, kind, c, n});
  }
  VSPH_CHECK(!out.empty(), what << ": the lumen label " << lumen << " touches label " << neighbour
                                << " only at a few stray voxels in " << g.source.string());
  VSPH_CHECK(out.size() == 1, what << ": the lumen label " << lumen << " touches label "
                                   << neighbour << " in " << out.size() << " separate places in "
                                   << g.source.string()
                                   << "; one junction is one opening: give one place per "
                                      "junction (a label for each) or declare the openings");
  return out;
}

}  // namespace vsph::seg
