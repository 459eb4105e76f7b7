#include "valvesph/particle_gen/leaflets.hpp"

#include <cmath>

#include "valvesph/core/check.hpp"
#include "valvesph/particle_gen/cell_list.hpp"
#include "valvesph/particle_gen/surface_sampler.hpp"

namespace vsph::pgen {

Vec3 LeafletSet::position(size_t c, int k) const {
  // Layer k's centre sits (k + 1/2) t / N from the ventricular face.
  return mid[c] + normal[c] * thickness[c] * (0.5 - (k + 0.5) / layers);
}

std::vector<Vec3> LeafletSet::positions() const {
  std::vector<Vec3> p;
  p.reserve(columns() * layers);
  for (size_t c = 0; c < columns(); ++c)
    for (int k = 0; k < layers; ++k) p.push_back(position(c, k));
  return p;
}

void LeafletSet::keep_columns(const std::vector<bool>& keep) {
  size_t o = 0;
  for (size_t c = 0; c < columns(); ++c) {
    if (!keep[c]) continue;
    mid[o] = mid[c];
    normal[o] = normal[c];
    area[o] = area[c];
    thickness[o] = thickness[c];
    region[o] = region[c];
    flags[o] = flags[c];
    ++o;
  }
  mid.resize(o);
  normal.resize(o);
  area.resize(o);
  thickness.resize(o);
  region.resize(o);
  flags.resize(o);
}

LeafletSet build_leaflet(const TriMesh& m, int leaflet_id, const LeafletOptions& opt) {
  VSPH_CHECK(opt.spacing > 0 && opt.layers >= 1, m.name << ": spacing and layers must be > 0");
  SurfaceIndex surf(m);
  LeafletSet s;
  s.name = m.name;
  s.leaflet_id = leaflet_id;
  s.layers = opt.layers;
  s.surface_area = surf.area();
  VSPH_CHECK(!surf.closed(), m.name << ": a leaflet mid-surface must be open (it is closed)");

  // Spacing against the leaflet's width (2 area / perimeter: the width of a long strip).
  const auto loops = surf.border_loops();
  double perimeter = 0;
  for (const auto& l : loops)
    for (size_t i = 0; i < l.size(); ++i) perimeter += (l[(i + 1) % l.size()] - l[i]).norm();
  const double width = 2 * s.surface_area / perimeter;
  VSPH_CHECK(width / opt.spacing >= opt.min_across,
             m.name << ": spacing " << opt.spacing * 1e3
                    << " mm too coarse: " << width / opt.spacing
                    << " particles across (width 2 area / perimeter = " << width * 1e3
                    << " mm), minimum " << opt.min_across << " (particles.min_particles_across)");
  const auto th = m.point_data.find(kThicknessField);
  const auto region = m.cell_data.find("region");
  if (opt.thickness <= 0)
    VSPH_CHECK(th != m.point_data.end() && th->second.size() == m.points.size(),
               m.name << ": thickness_source is segmented but the surface has no thickness_mm");

  SamplerOptions so;
  so.spacing = opt.spacing;
  so.iterations = opt.iterations;
  SurfaceSamples ss = sample_surface(surf, so);

  // Orient the normals: the ventricular face's normal points along ventricle_dir on average.
  Vec3 mean = Vec3::Zero();
  const std::vector<SurfaceHit>& hits = ss.hit;
  for (size_t c = 0; c < ss.points.size(); ++c) mean += ss.area[c] * surf.normal_at(hits[c]);
  const double sign =
      (opt.ventricle_dir.squaredNorm() > 0 && mean.dot(opt.ventricle_dir) < 0) ? -1.0 : 1.0;
  PolylineIndex border(loops, true);
  const double band = opt.edge_band > 0 ? opt.edge_band : opt.spacing;
  for (size_t c = 0; c < ss.points.size(); ++c) {
    const SurfaceHit& h = hits[c];
    s.mid.push_back(h.point);
    s.normal.push_back(sign * surf.normal_at(h));
    s.area.push_back(ss.area[c]);
    double t = opt.thickness;
    if (t <= 0) {
      const auto& tr = m.tris[h.face];
      const std::vector<double>& pt = th->second;
      t = h.bary[0] * pt[tr[0]] + h.bary[1] * pt[tr[1]] + h.bary[2] * pt[tr[2]];
      VSPH_CHECK(t > 0, m.name << ": segmented thickness_mm is " << t * 1e3 << " at ("
                               << h.point.x() * 1e3 << ", " << h.point.y() * 1e3 << ", "
                               << h.point.z() * 1e3
                               << ") mm (use particles.leaflets.thickness_source declared)");
    }
    s.thickness.push_back(t);
    s.region.push_back(region == m.cell_data.end() ? kRegionNone : region->second[h.face]);
    int f = 0;
    if (!border.empty() && border.distance(h.point) < band) {
      const Vec3 q = border.closest(h.point);
      f = opt.classify ? opt.classify(q) : kFlagFreeEdge;
    }
    s.flags.push_back(f);
  }
  return s;
}

size_t trim_columns(LeafletSet& set, const std::vector<Vec3>& others, double distance) {
  if (others.empty() || distance <= 0) return 0;
  CellList cl(others, distance);
  std::vector<bool> keep(set.columns(), true);
  size_t dropped = 0;
  for (size_t c = 0; c < set.columns(); ++c) {
    for (int k = 0; k < set.layers && keep[c]; ++k)
      if (cl.nearest_distance(set.position(c, k)) < distance) keep[c] = false;
    if (!keep[c]) ++dropped;
  }
  set.keep_columns(keep);
  return dropped;
}

Body leaflets_body(const std::vector<LeafletSet>& sets, double density,
                   std::vector<size_t>* offsets) {
  size_t n = 0;
  for (const auto& s : sets) n += s.columns() * s.layers;
  Body b;
  b.name = "leaflets";
  b.kind = "elastic_solid";
  b.count = n;
  b.fields.reserve(16);  // add() returns references into this vector
  auto& pos = b.add("position", 3, "m");
  auto& ref = b.add("reference_position", 3, "m");
  auto& vol = b.add("volume", 1, "m^3");
  auto& mass = b.add("mass", 1, "kg");
  auto& nor = b.add("normal", 3, "1");
  auto& lay = b.add("layer", 1, "1", true);
  auto& lid = b.add("leaflet_id", 1, "1", true);
  auto& reg = b.add("region", 1, "1", true);
  auto& flg = b.add("flags", 1, "1", true);
  size_t i = 0;
  json names = json::array();
  for (const auto& s : sets) {
    if (offsets) offsets->push_back(i);
    names.push_back(s.name);
    for (size_t c = 0; c < s.columns(); ++c)
      for (int k = 0; k < s.layers; ++k, ++i) {
        const Vec3 p = s.position(c, k);
        // Interior layers carry the ventricular-facing normal; the atrial face points away.
        const Vec3 nn = (k == s.layers - 1 && s.layers > 1) ? Vec3(-s.normal[c]) : s.normal[c];
        for (int d = 0; d < 3; ++d) {
          pos.real[3 * i + d] = p[d];
          ref.real[3 * i + d] = p[d];
          nor.real[3 * i + d] = nn[d];
        }
        vol.real[i] = s.area[c] * s.thickness[c] / s.layers;
        mass.real[i] = density * vol.real[i];
        lay.ints[i] = k;
        lid.ints[i] = s.leaflet_id;
        reg.ints[i] = s.region[c];
        flg.ints[i] = s.flags[c] | (k == 0 ? kFlagVentricular : 0);
      }
  }
  b.attributes["material"] = "leaflet tissue";
  b.attributes["density"] = density;
  b.attributes["leaflets"] = names;
  b.attributes["layers"] = sets.empty() ? 0 : sets.front().layers;
  b.attributes["normal_convention"] =
      "layer 0 is the ventricular face; normals point out of the leaflet on the ventricular "
      "and atrial faces, interior layers carry the ventricular-facing mid-surface normal";
  return b;
}

}  // namespace vsph::pgen
