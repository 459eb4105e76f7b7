// Idealised mitral valve in its open (diastolic) configuration, in LPS mm. The annulus is a
// saddle in the x-y plane (x: commissure to commissure, patient left; y: anterior (-y) to
// posterior (+y)); the valve axis points from atrium (+z) to ventricle (-z).
#include <cmath>
#include <numbers>

#include "valvesph/core/check.hpp"
#include "valvesph/phantom/phantoms.hpp"

namespace vsph::phantom {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

struct Mitral {
  double a, b_ant, b_post, h, L_ant, L_post, L_comm, tilt, cleft;
  // Saddle annulus: high (atrial) at the anterior and posterior horns, low at the commissures.
  Vector3d annulus(double t) const {
    double b = std::sin(t) < 0 ? b_ant : b_post;
    return {a * std::cos(t), b * std::sin(t), -0.5 * h * std::cos(2 * t)};
  }
  // Leaflet length along the annulus: commissural height at the commissures (t = 0, pi),
  // full height mid-leaflet; the posterior leaflet dips at its two clefts (P1/P2, P2/P3).
  double length(double t) const {
    bool anterior = std::sin(t) < 0;
    double u = anterior ? (t - kPi) / kPi : t / kPi;  // 0..1 across the leaflet
    double full = anterior ? L_ant : L_post;
    double L = L_comm + (full - L_comm) * std::sin(kPi * u);
    if (!anterior)
      for (double c : {1.0 / 3.0, 2.0 / 3.0}) L -= cleft * full * std::exp(-std::pow((u - c) / 0.04, 2));
    return L;
  }
  // Leaflet surface point at annulus parameter t, distance s from the annulus: hangs towards
  // the ventricle, tilted inwards by `tilt`.
  Vector3d leaflet(double t, double s) const {
    Vector3d A = annulus(t);
    Vector3d radial(A.x(), A.y(), 0.0);
    radial.normalize();
    Vector3d d = std::cos(tilt) * Vector3d(0, 0, -1) - std::sin(tilt) * radial;
    return A + s * d;
  }
};

}  // namespace

std::shared_ptr<Schema> mitral_schema() {
  auto s = Schema::make("idealised mitral valve phantom (open, diastolic)");
  // Annulus: antero-posterior ~30 mm, commissural ~38 mm, saddle height ~6 mm, annular height to
  // commissural width ratio ~15-20 % (Salgo et al. 2002, Circulation 106:711; Levine et al.
  // 1987, Circulation 75:756).
  s->number("voxel_mm", "mm", 0.5, 0.1, 2.0, "voxel size of the label map")
      .number("annulus_ap_mm", "mm", 30.0, 10.0, 70.0, "antero-posterior annulus diameter")
      .number("annulus_cw_mm", "mm", 38.0, 10.0, 80.0, "commissural annulus width")
      .number("anterior_fraction", "1", 13.0 / 30.0, 0.2, 0.8,
              "share of the AP diameter on the anterior side of the commissural line")
      .number("saddle_height_mm", "mm", 6.0, 0.0, 20.0, "annular height (saddle)")
      // Leaflet heights: anterior ~23 mm, posterior ~14 mm, commissural ~8 mm (Kunzelman et al.
      // 1994, J Card Surg 9:237, anatomic basis for mitral valve modelling; Ranganathan et al.
      // 1970, Circulation 41:459).
      .number("anterior_length_mm", "mm", 23.0, 5.0, 40.0, "anterior leaflet height")
      .number("posterior_length_mm", "mm", 14.0, 5.0, 30.0, "posterior leaflet height")
      .number("commissural_length_mm", "mm", 8.0, 2.0, 20.0, "leaflet height at the commissures")
      .number("cleft_depth", "1", 0.25, 0.0, 0.6, "posterior cleft depth (fraction of height)")
      .number("tilt_deg", "deg", 20.0, 0.0, 60.0, "inward tilt of the open leaflets from the axis")
      // Segmented leaflets are several voxels thick (echo blooming): ~2 mm, against ~1 mm tissue.
      .number("leaflet_thickness_mm", "mm", 2.0, 0.5, 5.0, "segmented leaflet thickness")
      .number("annulus_tube_mm", "mm", 2.0, 0.5, 5.0, "diameter of the annulus label")
      // Papillary tips ~25 mm below the annular plane, beneath the commissures and inside the
      // annulus (Sakai et al. 1999, J Thorac Cardiovasc Surg 118:636: annulus-tip ~23-27 mm).
      .number("papillary_depth_mm", "mm", 25.0, 5.0, 50.0, "papillary tip depth below the annulus")
      .number("papillary_radius_fraction", "1", 0.6, 0.0, 1.2,
              "papillary tip distance from the axis, as a fraction of the half commissural width")
      .number("papillary_angle_deg", "deg", 20.0, 0.0, 60.0,
              "papillary tips rotated from the commissures towards the posterior side");
  return s;
}

Phantom make_mitral(const Config& c) {
  Mitral m;
  m.a = 0.5 * c.number("annulus_cw_mm");
  const double ap = c.number("annulus_ap_mm");
  m.b_ant = ap * c.number("anterior_fraction");
  m.b_post = ap - m.b_ant;
  m.h = c.number("saddle_height_mm");
  m.L_ant = c.number("anterior_length_mm");
  m.L_post = c.number("posterior_length_mm");
  m.L_comm = c.number("commissural_length_mm");
  VSPH_CHECK(m.L_comm < std::min(m.L_ant, m.L_post),
             "phantom.commissural_length_mm: " << m.L_comm << " must be below both leaflet heights");
  m.tilt = c.si("tilt_deg");
  m.cleft = c.number("cleft_depth");
  const double vox = c.number("voxel_mm");
  const double t_half = 0.5 * c.number("leaflet_thickness_mm");
  const double r_tube = 0.5 * c.number("annulus_tube_mm");
  const double depth = c.number("papillary_depth_mm");
  const double margin = 4.0 + t_half + r_tube;

  const double rmax = std::max({m.a, m.b_ant, m.b_post});
  Phantom ph;
  ph.volume = LabelVolume(Vector3d(-rmax - margin, -rmax - margin,
                                   -0.5 * m.h - std::max({m.L_ant, m.L_post, depth}) - margin),
                          Vector3d(rmax + margin, rmax + margin, 0.5 * m.h + margin), vox);
  // Leaflets: stamp spheres of the segmented thickness along the surface, sampled finer than a
  // voxel so the label is a closed slab.
  const double ds = 0.25 * vox;
  const int nt = static_cast<int>(std::ceil(2 * kPi * rmax / ds));
  for (int it = 0; it < nt; ++it) {
    double t = 2 * kPi * (it + 0.5) / nt;
    uint8_t label = std::sin(t) < 0 ? kLabelAnterior : kLabelPosterior;
    double L = m.length(t);
    for (double s = r_tube; s <= L; s += ds) ph.volume.stamp_sphere(m.leaflet(t, s), t_half, label);
  }
  for (int it = 0; it < nt; ++it)
    ph.volume.stamp_sphere(m.annulus(2 * kPi * it / nt), r_tube, kLabelAnnulus);

  // Papillary tips beneath the commissures, rotated posteriorly: anterolateral at +x (patient
  // left), posteromedial at -x.
  const double pr = c.number("papillary_radius_fraction") * m.a;
  const double pa = c.si("papillary_angle_deg");
  const double zc = -depth;
  json tips = {
      {"anterolateral", {pr * std::cos(pa), pr * std::sin(pa), zc}},
      {"posteromedial", {-pr * std::cos(pa), pr * std::sin(pa), zc}},
  };
  ph.landmarks = {
      {"units", "mm"},
      {"frame", "LPS"},
      {"phase", "open"},
      {"valve_axis", {0.0, 0.0, -1.0}},
      {"annulus_centre", {0.0, 0.0, 0.0}},
      {"commissures", {{"anterolateral", {m.a, 0.0, -0.5 * m.h}},
                       {"posteromedial", {-m.a, 0.0, -0.5 * m.h}}}},
      {"saddle_horn", {0.0, -m.b_ant, 0.5 * m.h}},
      {"papillary_tips", tips},
      {"requested", c.values()},
  };
  return ph;
}

}  // namespace vsph::phantom
