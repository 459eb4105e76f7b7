#include "valvesph/segmentation/mitral.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "valvesph/core/check.hpp"
#include "valvesph/segmentation/mitral_quality.hpp"

namespace vsph::seg {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

json vec(const Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json measurement(double v, const std::string& unit, const std::string& def) {
  return {{"value", v}, {"unit", unit}, {"definition", def}};
}

std::vector<Vector3d> label_points(const LabelGrid& g, int32_t label) {
  std::vector<Vector3d> p;
  for (size_t i = 0; i < g.labels.size(); ++i)
    if (g.labels[i] == label) p.push_back(g.world(i));
  return p;
}

// Angular distance on the circle.
double adist(double a, double b) {
  double d = std::fmod(std::abs(a - b), kTwoPi);
  return std::min(d, kTwoPi - d);
}

double column_theta(int c, int nc) { return kTwoPi * (c + 0.5) / nc; }

double path_length(const TriMesh& m, const std::vector<int>& nodes) {
  double L = 0;
  for (size_t i = 0; i + 1 < nodes.size(); ++i)
    L += (m.points[nodes[i + 1]] - m.points[nodes[i]]).norm();
  return L;
}

double inside_fraction(const LabelGrid& g, const LeafletSurface& L, int32_t label) {
  size_t in = 0, n = 0;
  for (const auto& col : L.nodes)
    for (size_t r = 1; r < col.size(); ++r) {  // r = 0 sits on the annulus, not the leaflet
      if (g.label_at(L.mesh.points[col[r]]) == label) ++in;
      ++n;
    }
  return n ? double(in) / n : 0.0;
}

// Carpentier scallops: position along the leaflet's arc from the anterolateral end, u in
// [0,1], split in thirds; the posterior leaflet at its two clefts (deepest dips of the leaflet
// length near u = 1/3 and 2/3) when they are clear (Carpentier 1983, J Thorac Cardiovasc Surg
// 86:323 nomenclature).
std::vector<double> arc_fraction(const LeafletSurface& L, int nc, double theta_al) {
  const int n = static_cast<int>(L.columns.size());
  std::vector<double> u(n);
  bool reversed = adist(column_theta(L.columns.front(), nc), theta_al) >
                  adist(column_theta(L.columns.back(), nc), theta_al);
  for (int i = 0; i < n; ++i) {
    double f = n > 1 ? double(i) / (n - 1) : 0.5;
    u[i] = reversed ? 1 - f : f;
  }
  return u;
}

std::vector<int> scallops(const LeafletSurface& L, const std::vector<double>& u, bool posterior,
                          double* cut1, double* cut2) {
  double c1 = 1.0 / 3.0, c2 = 2.0 / 3.0;
  if (posterior) {
    std::vector<double> len(u.size());
    for (size_t i = 0; i < u.size(); ++i) len[i] = path_length(L.mesh, L.nodes[i]);
    // A cleft: the shortest column in the window, at least 10 % shorter than the longest
    // columns on both sides of it (within 0.15 of the window).
    auto dip = [&](double lo, double hi, double fallback) {
      size_t at = u.size();
      for (size_t i = 0; i < u.size(); ++i)
        if (u[i] >= lo && u[i] <= hi && (at == u.size() || len[i] < len[at])) at = i;
      if (at == u.size()) return fallback;
      double left = 0, right = 0;
      for (size_t i = 0; i < u.size(); ++i) {
        if (u[i] >= lo - 0.15 && u[i] <= u[at]) left = std::max(left, len[i]);
        if (u[i] <= hi + 0.15 && u[i] >= u[at]) right = std::max(right, len[i]);
      }
      const double rim = std::min(left, right);
      return rim - len[at] > 0.1 * rim ? u[at] : fallback;
    };
    c1 = dip(0.2, 0.45, c1);
    c2 = dip(0.55, 0.8, c2);
  }
  *cut1 = c1;
  *cut2 = c2;
  std::vector<int> region(L.mesh.tris.size());
  for (size_t t = 0; t < region.size(); ++t) {
    int i = L.tri_column[t];
    double ut = 0.5 * (u[i] + u[std::min<size_t>(i + 1, u.size() - 1)]);
    int k = ut < c1 ? 0 : (ut < c2 ? 1 : 2);
    region[t] = (posterior ? 4 : 1) + k;
  }
  return region;
}

}  // namespace

MitralResult analyse_mitral(const LabelGrid& g, const MitralLabels& lab, const MitralOptions& o,
                            const MitralExtras& ex) {
  const std::string f = g.source.string();
  std::vector<Vector3d> ann = ex.annulus_points;
  if (ann.empty()) {
    ann = label_points(g, lab.annulus);
    VSPH_CHECK(!ann.empty(), f << ": annulus label " << lab.annulus << " is absent or empty");
  }
  for (int32_t l : {lab.anterior, lab.posterior})
    VSPH_CHECK(g.count_label(l) > 0, f << ": leaflet label " << l << " is absent or empty");
  // Valve axis: the annulus plane's normal, oriented towards the leaflets (the ventricle).
  PlaneFrame frame = fit_plane(ann);
  Vector3d lc = Vector3d::Zero();
  size_t nl = 0;
  for (size_t i = 0; i < g.labels.size(); ++i)
    if (g.labels[i] == lab.anterior || g.labels[i] == lab.posterior) lc += g.world(i), ++nl;
  lc /= static_cast<double>(nl);
  if (frame.height(lc) < 0) frame = frame.flipped();
  if (o.flip_axis) frame = frame.flipped();
  ClosedCurve curve = fit_closed_curve(ann, frame, o.annulus_harmonics);
  MitralResult R;
  R.annulus = curve.sample(o.annulus_points);
  const double circumference = polyline_length(R.annulus);
  const double mean_diameter = circumference / std::numbers::pi;
  VSPH_CHECK(mean_diameter > 10 && mean_diameter < 100,
             f << ": the annulus is " << mean_diameter
               << " mm across, implausible for a mitral valve (10-100 mm): check the voxel size"
                  " and unit of the label map");

  ChartOptions co;
  co.columns =
      std::clamp(static_cast<int>(std::lround(circumference / o.mesh_spacing_mm)), 36, 720);
  co.row_mm = o.mesh_spacing_mm;
  co.smoothing_iterations = o.smoothing_iterations;
  const int nc = co.columns;
  R.anterior =
      leaflet_mid_surface(g, lab.anterior, ex.annulus_points.empty() ? lab.annulus : -1, curve, co);
  R.posterior = leaflet_mid_surface(g, lab.posterior, ex.annulus_points.empty() ? lab.annulus : -1,
                                    curve, co);

  // Commissures: ends of the widest run of azimuths where the anterior leaflet is the one
  // attached to the annulus.
  std::vector<double> s(nc);
  for (int c = 0; c < nc; ++c)
    s[c] = R.anterior.annulus_contact[c] - R.posterior.annulus_contact[c];
  for (int pass = 0; pass < nc && std::count(s.begin(), s.end(), 0.0) > 0; ++pass) {
    std::vector<double> t = s;  // fill azimuths touching neither from their neighbours
    for (int c = 0; c < nc; ++c)
      if (s[c] == 0) t[c] = s[(c + nc - 1) % nc] + s[(c + 1) % nc];
    s.swap(t);
  }
  int best_start = -1, best_len = 0;
  for (int c = 0; c < nc; ++c) {
    if (!(s[c] > 0) || s[(c + nc - 1) % nc] > 0) continue;
    int len = 0;
    while (len < nc && s[(c + len) % nc] > 0) ++len;
    if (len > best_len) best_len = len, best_start = c;
  }
  VSPH_CHECK(best_start >= 0 && best_len < nc,
             f << ": cannot find the commissures (the leaflets do not meet at the annulus)");
  const double th_a = kTwoPi * best_start / nc, th_b = kTwoPi * (best_start + best_len) / nc;
  Vector3d ca = curve.at(th_a), cb = curve.at(th_b);
  const Vector3d aldir = o.anterolateral_direction.normalized();
  const bool a_is_al = (ca - frame.centre).dot(aldir) >= (cb - frame.centre).dot(aldir);
  const Vector3d al = a_is_al ? ca : cb, pm = a_is_al ? cb : ca;
  const double th_al = a_is_al ? th_a : th_b;
  // Saddle horn: the most atrial annulus point of the middle 60 % of the anterior arc.
  const double arc = kTwoPi * best_len / nc;
  Vector3d horn = curve.at(th_a + 0.5 * arc);
  for (int k = 0; k <= 100; ++k) {
    Vector3d p = curve.at(th_a + arc * (0.2 + 0.6 * k / 100.0));
    if (frame.height(p) < frame.height(horn)) horn = p;
  }
  // Posterior AP end: the posterior-arc point facing the horn across the commissural line.
  auto inplane = [&](const Vector3d& v) {
    return Vector3d(v - v.dot(frame.normal) * frame.normal);
  };
  const Vector3d cdir = inplane(al - pm).normalized();
  Vector3d post = curve.at(th_b + 0.5 * (kTwoPi - arc));
  for (int k = 0; k <= 400; ++k) {
    Vector3d p = curve.at(th_b + (kTwoPi - arc) * k / 400.0);
    if (std::abs((p - horn).dot(cdir)) < std::abs((post - horn).dot(cdir))) post = p;
  }

  // Scallops, free edges, lengths.
  double a1, a2, p1, p2;
  auto ua = arc_fraction(R.anterior, nc, th_al), up = arc_fraction(R.posterior, nc, th_al);
  R.anterior.mesh.cell_data["region"] = scallops(R.anterior, ua, false, &a1, &a2);
  R.posterior.mesh.cell_data["region"] = scallops(R.posterior, up, true, &p1, &p2);
  auto free_edge = [](const LeafletSurface& L, const std::vector<double>& u) {
    json e = json::array();
    const int n = static_cast<int>(L.columns.size());
    bool reversed = u.front() > u.back();
    for (int k = 0; k < n; ++k) {
      int i = reversed ? n - 1 - k : k;
      e.push_back(vec(L.mesh.points[L.nodes[i].back()]));
    }
    return e;
  };
  auto mid_length = [](const LeafletSurface& L, const std::vector<double>& u) {
    size_t best = 0;
    for (size_t i = 0; i < u.size(); ++i)
      if (std::abs(u[i] - 0.5) < std::abs(u[best] - 0.5)) best = i;
    return path_length(L.mesh, L.nodes[best]);
  };

  // Papillary tips: labels, landmark file, or the rule.
  std::array<Vector3d, 2> tips;
  std::string tip_source;
  if (lab.papillary_anterolateral && lab.papillary_posteromedial) {
    int k = 0;
    for (int32_t l : {*lab.papillary_anterolateral, *lab.papillary_posteromedial}) {
      auto p = label_points(g, l);
      VSPH_CHECK(!p.empty(), f << ": papillary label " << l << " is absent or empty");
      // Tip: mean of the 10 % of the muscle's voxels nearest the annulus plane.
      std::sort(p.begin(), p.end(),
                [&](auto& x, auto& y) { return frame.height(x) < frame.height(y); });
      size_t m = std::max<size_t>(1, p.size() / 10);
      Vector3d t = Vector3d::Zero();
      for (size_t i = 0; i < m; ++i) t += p[i];
      tips[k++] = t / static_cast<double>(m);
    }
    tip_source = "labels";
  } else if (!ex.papillary_points.empty()) {
    auto c = cluster_two(ex.papillary_points);
    bool swap = (c[0] - al).norm() + (c[1] - pm).norm() > (c[1] - al).norm() + (c[0] - pm).norm();
    tips = swap ? std::array<Vector3d, 2>{c[1], c[0]} : c;
    tip_source = "landmark_file";
  } else {
    tips = estimate_papillary_tips(frame, R.annulus.points, al, pm, inplane(post - frame.centre),
                                   o.papillary);
    tip_source = "estimated";
  }

  // Annulus areas: 3D of the fan from the centroid, 2D of its projection on the plane.
  double area3d = 0, area2d = 0;
  const auto& ap = R.annulus.points;
  for (size_t i = 0; i < ap.size(); ++i) {
    const Vector3d &p = ap[i], &q = ap[(i + 1) % ap.size()];
    Vector3d cr = (p - frame.centre).cross(q - frame.centre);
    area3d += 0.5 * cr.norm();
    area2d += 0.5 * cr.dot(frame.normal);
  }
  const double height = annular_height(ap);
  area2d = std::abs(area2d);
  const double apd = (horn - post).norm(), cw = (al - pm).norm();

  json M = json::object();
  M["annulus_ap_diameter"] = measurement(
      apd, "mm",
      "saddle horn to the posterior annulus point facing it across the commissural line (3D)");
  M["annulus_commissural_width"] =
      measurement(cw, "mm", "anterolateral to posteromedial commissure (3D)");
  M["annulus_circumference"] =
      measurement(circumference, "mm", "length of the closed 3D annulus curve");
  M["annulus_area_3d"] =
      measurement(area3d, "mm2", "area of the annulus spanned by triangles from its centroid");
  M["annulus_area_2d"] =
      measurement(area2d, "mm2", "area of the annulus projected on its least-squares plane");
  M["annular_height"] = measurement(height, "mm",
                                    "max minus min signed distance of the annulus curve's points "
                                    "to their least-squares plane (saddle height)");
  M["sphericity_index"] = measurement(apd / cw, "1", "annulus AP diameter / commissural width");
  M["annular_height_to_commissural_width_ratio"] =
      measurement(height / cw, "1", "annular height / commissural width (AHCWR)");
  const char* names[7] = {"", "A1", "A2", "A3", "P1", "P2", "P3"};
  for (auto* L : {&R.anterior, &R.posterior}) {
    const bool post_leaflet = L == &R.posterior;
    const std::string name = post_leaflet ? "posterior" : "anterior";
    const auto& reg = L->mesh.cell_data["region"];
    std::array<double, 7> area{};
    for (size_t t = 0; t < reg.size(); ++t) area[reg[t]] += triangle_area(L->mesh, t);
    M[name + "_leaflet_area"] =
        measurement(surface_area(L->mesh), "mm2", "area of the leaflet mid-surface");
    M[name + "_leaflet_length"] =
        measurement(mid_length(*L, post_leaflet ? up : ua), "mm",
                    "annulus to free edge along the mid-surface at the leaflet's middle (A2/P2)");
    const auto& th = L->mesh.point_data["thickness_mm"];
    double tm = 0;
    for (double x : th) tm += x;
    M[name + "_leaflet_segmented_thickness"] = measurement(
        tm / th.size(), "mm", "mean segmented leaflet thickness (voxel volume / mid-surface area)");
    for (int r = post_leaflet ? 4 : 1; r <= (post_leaflet ? 6 : 3); ++r)
      M[std::string("scallop_") + names[r] + "_area"] = measurement(
          area[r], "mm2", std::string("mid-surface area of Carpentier region ") + names[r]);
  }
  R.measurements = M;
  // Mid-surface quality; "near" the other leaflet: under half the leaflets' mean thickness
  // (touching labels put their mid-surfaces a mean thickness apart).
  const double near_mm = 0.25 * (M["anterior_leaflet_segmented_thickness"]["value"].get<double>() +
                                 M["posterior_leaflet_segmented_thickness"]["value"].get<double>());
  const double arc_a = circumference * best_len / nc, arc_p = circumference - arc_a;
  const int32_t ann_label = ex.annulus_points.empty() ? lab.annulus : -1;
  R.quality = check_mitral_quality(
      f,
      leaflet_quality(g, lab.anterior, ann_label, R.annulus, R.anterior, frame, arc_a,
                      M["anterior_leaflet_length"]["value"], R.posterior.mesh, near_mm),
      leaflet_quality(g, lab.posterior, ann_label, R.annulus, R.posterior, frame, arc_p,
                      M["posterior_leaflet_length"]["value"], R.anterior.mesh, near_mm),
      near_mm, o.quality_stop);

  json tipj = {{"anterolateral", vec(tips[0])}, {"posteromedial", vec(tips[1])}};
  R.landmarks = {
      {"units", "mm"},
      {"frame", "LPS"},
      {"phase", o.phase},
      {"valve_axis", vec(frame.normal)},
      {"annulus_centre", vec(frame.centre)},
      {"annulus", json::array()},
      {"commissures", {{"anterolateral", vec(al)}, {"posteromedial", vec(pm)}}},
      {"saddle_horn", vec(horn)},
      {"annulus_posterior_point", vec(post)},
      {"free_edges",
       {{"anterior", free_edge(R.anterior, ua)}, {"posterior", free_edge(R.posterior, up)}}},
      {"papillary_tips", tipj},
      {"papillary_source", tip_source},
      {"scallop_boundaries", {{"anterior", {a1, a2}}, {"posterior", {p1, p2}}}},
      {"openings", json::array()},
  };
  for (const auto& p : R.annulus.points) R.landmarks["annulus"].push_back(vec(p));
  R.inside_fraction_anterior = inside_fraction(g, R.anterior, lab.anterior);
  R.inside_fraction_posterior = inside_fraction(g, R.posterior, lab.posterior);
  return R;
}

}  // namespace vsph::seg
