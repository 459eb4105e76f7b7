#include "valvesph/particle_gen/chordae.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "valvesph/core/check.hpp"
#include "valvesph/particle_gen/cell_list.hpp"

namespace vsph::pgen {

namespace {

struct Anchor {
  size_t set, column;
  int layer;
  bool strut;
};

// Columns ordered by angle about the valve axis, starting after the widest angular gap.
std::vector<size_t> by_angle(const LeafletSet& s, const std::vector<size_t>& cols, const Vec3& axis,
                             const Vec3& centre) {
  Vec3 e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  std::vector<std::pair<double, size_t>> a;
  for (size_t c : cols) {
    const Vec3 d = s.mid[c] - centre;
    a.push_back({std::atan2(d.dot(e2), d.dot(e1)), c});
  }
  std::sort(a.begin(), a.end());
  if (a.size() < 2) {
    std::vector<size_t> out;
    for (auto& x : a) out.push_back(x.second);
    return out;
  }
  size_t start = 0;
  double gap = a.front().first + 2 * M_PI - a.back().first;
  for (size_t i = 1; i < a.size(); ++i)
    if (a[i].first - a[i - 1].first > gap) {
      gap = a[i].first - a[i - 1].first;
      start = i;
    }
  std::vector<size_t> out;
  for (size_t i = 0; i < a.size(); ++i) out.push_back(a[(start + i) % a.size()].second);
  return out;
}

// n anchors spread evenly over the ordered columns; all layers are used when n > columns.
void spread(const LeafletSet& s, size_t set, const std::vector<size_t>& ordered, int n, bool strut,
            const char* what, std::vector<Anchor>& out) {
  if (n <= 0) return;
  const size_t C = ordered.size();
  const int L = C >= size_t(n) ? 1 : s.layers;
  VSPH_CHECK(C * L >= size_t(n), s.name << ": " << n << " " << what << " chords need " << n
                                        << " anchors but only " << C * s.layers
                                        << " candidate particles exist (" << C
                                        << " columns); reduce the count or the spacing");
  const size_t total = C * L;
  for (int j = 0; j < n; ++j) {
    const size_t q = static_cast<size_t>((j + 0.5) * double(total) / n);
    out.push_back({set, ordered[q / L], static_cast<int>(q % L), strut});
  }
}

}  // namespace

Chordae build_chordae(const std::vector<LeafletSet>& sets, const std::vector<size_t>& offsets,
                      const std::vector<Vec3>& leaflet_positions, const ChordOptions& opt) {
  const Vec3 axis = opt.axis.normalized();
  Vec3 centre = Vec3::Zero();
  size_t nc = 0;
  for (const auto& s : sets)
    for (const auto& p : s.mid) {
      centre += p;
      ++nc;
    }
  if (nc) centre /= double(nc);

  // Marginal chords: split between the leaflets in proportion to their free-edge particles.
  std::vector<std::vector<size_t>> edge(sets.size());
  size_t edge_total = 0;
  for (size_t i = 0; i < sets.size(); ++i) {
    std::vector<size_t> cols;
    for (size_t c = 0; c < sets[i].columns(); ++c)
      if (sets[i].flags[c] & kFlagFreeEdge) cols.push_back(c);
    edge[i] = by_angle(sets[i], cols, axis, centre);
    edge_total += cols.size();
  }
  VSPH_CHECK(opt.count == 0 || edge_total > 0,
             "chordae: " << opt.count << " chords but the leaflets have no free-edge particles");
  std::vector<Anchor> anchors;
  int assigned = 0;
  for (size_t i = 0; i < sets.size(); ++i) {
    int n = (i + 1 == sets.size())
                ? opt.count - assigned
                : static_cast<int>(std::lround(opt.count * double(edge[i].size()) / edge_total));
    assigned += n;
    spread(sets[i], i, edge[i], n, false, "marginal", anchors);
  }
  // Strut chords: belly columns at strut_position between the annulus (0) and free edge (1).
  for (size_t i = 0; i < sets.size() && i < 2; ++i) {
    const int n = i == 0 ? opt.strut_anterior : opt.strut_posterior;
    if (n <= 0) continue;
    const LeafletSet& s = sets[i];
    std::vector<Vec3> ann, fre;
    for (size_t c = 0; c < s.columns(); ++c) {
      if (s.flags[c] & kFlagAnnulus) ann.push_back(s.mid[c]);
      if (s.flags[c] & kFlagFreeEdge) fre.push_back(s.mid[c]);
    }
    VSPH_CHECK(!ann.empty() && !fre.empty(),
               s.name << ": strut chords need both annulus and free-edge particles");
    auto nearest = [](const std::vector<Vec3>& pts, const Vec3& p) {
      double best = std::numeric_limits<double>::infinity();
      for (const auto& q : pts) best = std::min(best, (q - p).squaredNorm());
      return std::sqrt(best);
    };
    std::vector<size_t> cols;
    for (size_t c = 0; c < s.columns(); ++c) {
      if (s.flags[c]) continue;
      const double da = nearest(ann, s.mid[c]), df = nearest(fre, s.mid[c]);
      if (std::abs(da / (da + df) - opt.strut_position) < 0.1) cols.push_back(c);
    }
    spread(s, i, by_angle(s, cols, axis, centre), n, true, "strut", anchors);
  }

  Chordae out;
  Body& b = out.springs;
  b.name = "chordae";
  b.kind = "chord";
  b.count = anchors.size();
  b.fields.reserve(16);  // add() returns references into this vector
  auto& pos = b.add("position", 3, "m");
  auto& tip = b.add("papillary_tip", 3, "m");
  auto& pid = b.add("papillary_id", 1, "1", true);
  auto& anc = b.add("anchor", 1, "1", true);
  auto& L0f = b.add("rest_length", 1, "m");
  auto& Kf = b.add("stiffness", 1, "N/m");
  auto& pf = b.add("slack", 1, "1");
  auto& reg = b.add("region", 1, "1", true);
  auto& lid = b.add("leaflet_id", 1, "1", true);
  auto& str = b.add("strut", 1, "1", true);
  const double area = M_PI * opt.diameter * opt.diameter / 4;
  // Papillary side: the tip nearer to the anchor in the plane normal to the valve axis.
  auto planar = [&](const Vec3& v) { return Vec3(v - axis * axis.dot(v)); };
  for (size_t j = 0; j < anchors.size(); ++j) {
    const Anchor& a = anchors[j];
    const LeafletSet& s = sets[a.set];
    const Vec3 p = s.position(a.column, a.layer);
    const int side = (planar(p - opt.tips[0]).norm() <= planar(p - opt.tips[1]).norm()) ? 0 : 1;
    const Vec3 t = opt.tips[side];
    const double L0 = opt.rest_length_factor * (t - p).norm();
    VSPH_CHECK(L0 > 0, "chordae: papillary tip coincides with anchor of chord " << j);
    const size_t index = offsets[a.set] + a.column * s.layers + a.layer;
    out.anchors.push_back(index);
    for (int d = 0; d < 3; ++d) {
      pos.real[3 * j + d] = p[d];
      tip.real[3 * j + d] = t[d];
    }
    pid.ints[j] = side;
    anc.ints[j] = static_cast<int32_t>(index);
    L0f.real[j] = L0;
    Kf.real[j] = opt.stiffness ? *opt.stiffness : opt.young_modulus * area / L0;
    pf.real[j] = opt.slack;
    reg.ints[j] = s.region[a.column];
    lid.ints[j] = s.leaflet_id;
    str.ints[j] = a.strut ? 1 : 0;
  }
  b.attributes["model"] = "f = K (L - p L0) for L >= p L0, else 0 (mitral SPH paper eq. 7)";
  b.attributes["rest_length"] =
      "rest_length_factor x anchor-to-tip distance at the segmented phase";
  b.attributes["diameter"] = opt.diameter;
  b.attributes["papillary_tips"] = {{opt.tips[0].x(), opt.tips[0].y(), opt.tips[0].z()},
                                    {opt.tips[1].x(), opt.tips[1].y(), opt.tips[1].z()}};

  if (opt.particles && !anchors.empty()) {
    const double ds = opt.diameter;  // one particle per diameter along each chord
    CellList leaf(leaflet_positions, std::max(opt.contact_distance, ds));
    std::vector<Vec3> cp;
    std::vector<int> cid;
    std::vector<double> seg;
    for (size_t j = 0; j < anchors.size(); ++j) {
      const Vec3 p(pos.real[3 * j], pos.real[3 * j + 1], pos.real[3 * j + 2]);
      const Vec3 t(tip.real[3 * j], tip.real[3 * j + 1], tip.real[3 * j + 2]);
      const double L = (t - p).norm();
      const int n = std::max(1, static_cast<int>(std::floor(L / ds)));
      for (int i = 0; i < n; ++i) {
        const Vec3 q = p + (t - p) * ((i + 0.5) / n);
        if (opt.contact_distance > 0 && leaf.nearest_distance(q) < opt.contact_distance) continue;
        cp.push_back(q);
        cid.push_back(static_cast<int>(j));
        seg.push_back(L / n);
      }
    }
    Body c;
    c.name = "chordae_particles";
    c.kind = "chord_particles";
    c.count = cp.size();
    c.fields.reserve(16);
    auto& cpos = c.add("position", 3, "m");
    auto& cch = c.add("chord_id", 1, "1", true);
    auto& cv = c.add("volume", 1, "m^3");
    auto& cm = c.add("mass", 1, "kg");
    auto& cd = c.add("diameter", 1, "m");
    for (size_t i = 0; i < cp.size(); ++i) {
      for (int d = 0; d < 3; ++d) cpos.real[3 * i + d] = cp[i][d];
      cch.ints[i] = cid[i];
      cv.real[i] = area * seg[i];
      cm.real[i] = opt.density * cv.real[i];
      cd.real[i] = opt.diameter;
    }
    c.attributes["spacing"] = ds;
    c.attributes["density"] = opt.density;
    out.chain = std::move(c);
  }
  return out;
}

}  // namespace vsph::pgen
