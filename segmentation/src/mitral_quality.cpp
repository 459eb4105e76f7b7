#include "valvesph/segmentation/mitral_quality.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "valvesph/core/check.hpp"
#include "valvesph/core/log.hpp"

namespace vsph::seg {
namespace {

using Cell = std::pair<long, long>;

Cell cell_of(const PlaneFrame& f, const Vector3d& p, double h) {
  const Vector3d d = p - f.centre;
  return {std::lround(std::floor(d.dot(f.e1) / h)), std::lround(std::floor(d.dot(f.e2) / h))};
}

// A threshold on one number of LeafletQuality, with the reason for its values.
struct Limit {
  double LeafletQuality::*value;
  const char *name, *meaning;
  double warn, stop;  // stop <= 0: warn only
};

// Mid-surface nodes are averages of label voxels (or annulus points), so the surface's
// projection stays inside the label's and the annulus' (one cell of slack for smoothing at the
// outline): 5 % outside is a chart gone astray somewhere, 20 % means the surface spans the orifice
// and areas are wrong by as much. A fifth of the label not on the surface is a leaflet part lost
// (an island, or label on the other leaflet's side); 5 % already shifts the area. Holes are bridged
// by interpolation: a warning only. The central column is a leaflet's longest (A2, P2; Carpentier):
// its length under the mean length (area / arc; 0.5-0.8 for D-shaped leaflets, 1 for a rectangle)
// is normal, above it the middle was cut short, 1.5 times cannot come from a sheet hanging from its
// arc. Nodes on the other leaflet's surface (closer than half the leaflets' mean thickness): labels
// overlapping there, or a surface crossing into the other label; the particle stage drops such
// posterior columns as in contact. Under a tenth on clean labels (008: 0.07 / 0.08); 0.3 is far
// past a coaptation rim (the old chart on the 008 prediction: 0.57 of the posterior, and 1981
// particle columns dropped against 154).
const Limit kLimits[] = {
    {&LeafletQuality::outside_fraction, "outside_fraction",
     "of its projected area lies outside the label's own projection (over the orifice)", 0.05,
     0.20},
    {&LeafletQuality::unused_fraction, "unused_fraction",
     "of the label's voxels are not in the mid-surface (islands, or label past the leaflet's "
     "attachment arc)",
     0.05, 0.20},
    {&LeafletQuality::hole_fraction, "hole_fraction",
     "of the mid-surface's chart cells hold no label voxel (holes bridged by interpolation)", 0.05,
     0},
    {&LeafletQuality::length_ratio, "length_ratio",
     "is its mean length (area / attachment arc) over its central length", 1.0, 1.5},
    {&LeafletQuality::near_other_fraction, "near_other_fraction",
     "of its nodes lie on the other leaflet's mid-surface (overlapping labels)", 0.10, 0.30},
};

}  // namespace

LeafletQuality leaflet_quality(const LabelGrid& g, int32_t label, int32_t annulus_label,
                               const Polyline& annulus, const LeafletSurface& L,
                               const PlaneFrame& plane, double arc_mm, double central_mm,
                               const TriMesh& other, double near_mm) {
  LeafletQuality q;
  const double h = g.spacing.maxCoeff();
  std::set<Cell> lab, surf;
  size_t n_label = 0;
  for (size_t i = 0; i < g.count(); ++i) {  // the leaflet with the annulus it hangs from
    if (g.labels[i] == label || g.labels[i] == annulus_label)
      lab.insert(cell_of(plane, g.world(i), h));
    n_label += g.labels[i] == label;
  }
  const auto& a = annulus.points;  // the curve too (an annulus from a landmark file)
  for (size_t i = 0; i < a.size(); ++i) {
    const Vector3d &p = a[i], &q = a[(i + 1) % a.size()];
    const int n = std::max(1, static_cast<int>(std::ceil(2 * (q - p).norm() / h)));
    for (int k = 0; k < n; ++k) lab.insert(cell_of(plane, p + (q - p) * (double(k) / n), h));
  }
  const TriMesh& m = L.mesh;
  for (const auto& t : m.tris) {  // sample each triangle at under half a cell
    const Vector3d &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
    const double e = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = std::max(1, static_cast<int>(std::ceil(2 * e / h)));
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j)
        surf.insert(cell_of(plane, a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n), h));
  }
  size_t outside = 0;
  for (const Cell& s : surf) {
    bool near = false;
    for (long di = -1; di <= 1 && !near; ++di)
      for (long dj = -1; dj <= 1 && !near; ++dj) near = lab.count({s.first + di, s.second + dj});
    outside += !near;
  }
  q.label_footprint_mm2 = lab.size() * h * h;
  q.surface_footprint_mm2 = surf.size() * h * h;
  q.outside_fraction = surf.empty() ? 0 : double(outside) / surf.size();
  const size_t charted = L.voxels - L.uncharted_voxels;
  q.unused_fraction = n_label ? 1.0 - double(charted) / n_label : 0;
  q.hole_fraction = L.cells ? double(L.empty_cells) / L.cells : 0;
  q.length_ratio = arc_mm > 0 && central_mm > 0 ? surface_area(m) / arc_mm / central_mm : 0;
  size_t near = 0;
  for (double d : distances_to_mesh(other, m.points)) near += d < near_mm;
  q.near_other_fraction = m.points.empty() ? 0 : double(near) / m.points.size();
  return q;
}

json check_mitral_quality(const std::string& file, const LeafletQuality& anterior,
                          const LeafletQuality& posterior, double near_mm, bool stop) {
  json out = {{"near_other_mm", near_mm}};
  for (auto [name, q] : {std::pair{"anterior", &anterior}, std::pair{"posterior", &posterior}}) {
    json j = {{"label_footprint_mm2", q->label_footprint_mm2},
              {"surface_footprint_mm2", q->surface_footprint_mm2}};
    for (const Limit& l : kLimits) {
      const double v = q->*l.value;
      j[l.name] = v;
      const bool fails = l.stop > 0 && v > l.stop;
      if (!fails && !(v > l.warn)) continue;
      std::ostringstream msg;
      msg << file << ": " << name << " leaflet mid-surface: " << v << " " << l.meaning << " (limit "
          << (fails ? l.stop : l.warn) << ")";
      if (fails && stop)
        VSPH_FAIL(msg.str() << "; the label map looks noisy there: clean it, or set "
                               "segmentation.mitral_quality to warn to go on");
      log::warn() << msg.str();
    }
    out[name] = j;
  }
  return out;
}

}  // namespace vsph::seg
