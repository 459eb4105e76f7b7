// valvesph-segment on the mitral phantom against the phantom's defined geometry, recomputed here
// from its parameters (independent reference: the closed-form curve and ruled leaflet surface
// documented in segmentation/phantom/src/mitral_phantom.cpp, integrated numerically below):
//   annulus A(t) = (a cos t, b sin t, -h/2 cos 2t), b = b_ant (sin t < 0) or b_post,
//   leaflet P(t, s) = A(t) + s d(t), d = cos(tilt) (0, 0, -1) - sin(tilt) radial(t), s <= L(t).
// It proves that circumference, areas, sphericity and leaflet areas are the phantom's, and that
// the leaflet mid-surfaces lie on the phantom's mid-surface (an off-centre surface that still
// sits inside the 2 mm thick label fails the mean distance).
// Tolerances from the voxel size v = 0.5 mm (a boundary located within v / 2):
//   circumference: pi v (every radius within v / 2); annulus areas: perimeter x v / 2;
//   sphericity AP / CW: (v / CW) (1 + AP / CW) (AP and CW each within v, as the stage test);
//   leaflet areas: the leaflet's boundary length x v (its edges within v of the phantom's: the
//   label ends a half-thickness past the free edge and the annulus tube covers its root);
//   mid-surface distance: mean v / 2; max the label's half-thickness plus v / 2 (1.25 mm: the
//   stamped spheres end a half-thickness past the free edge, where the mid-surface may reach).
// Measured 2026-12-22: circumference 124.96 mm (phantom 124.97), areas 2d 1122.6 (1121.5) and
// 3d 1183.8 (1183.3) mm2, sphericity 0.8132 (0.8095), leaflet areas +3.5 % and +3.7 %,
// mid-surface distance mean 0.066 / 0.084 mm, max 0.89 / 1.15 mm (anterior / posterior).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "seg_test_util.hpp"
#include "valvesph/segmentation/mesh.hpp"
#include "valvesph/segmentation/vtk_io.hpp"

using namespace segtest;
using Eigen::Vector3d;

namespace {

double value(const json& m, const std::string& k) { return m.at(k).at("value").get<double>(); }

// The phantom's parameters (schema defaults where the case does not set them).
struct Geometry {
  double ap = 34, cw = 42, h = 8, L_ant = 22, L_post = 15, L_comm = 8, cleft = 0.25;
  double tilt = 20 * M_PI / 180, ant_frac = 13.0 / 30.0;
  double a() const { return 0.5 * cw; }
  double b(double t) const { return std::sin(t) < 0 ? ap * ant_frac : ap * (1 - ant_frac); }
  Vector3d annulus(double t) const {
    return {a() * std::cos(t), b(t) * std::sin(t), -0.5 * h * std::cos(2 * t)};
  }
  double length(double t) const {
    const bool ant = std::sin(t) < 0;
    const double u = ant ? (t - M_PI) / M_PI : t / M_PI, full = ant ? L_ant : L_post;
    double L = L_comm + (full - L_comm) * std::sin(M_PI * u);
    if (!ant)
      for (double c : {1.0 / 3.0, 2.0 / 3.0})
        L -= cleft * full * std::exp(-std::pow((u - c) / 0.04, 2));
    return L;
  }
  Vector3d dir(double t) const {
    const Vector3d A = annulus(t);
    return std::cos(tilt) * Vector3d(0, 0, -1) -
           std::sin(tilt) * Vector3d(A.x(), A.y(), 0).normalized();
  }
};

constexpr int kN = 20000;  // samples of t over a full turn
double t_at(int i) { return 2 * M_PI * (i + 0.5) / kN; }

// Leaflet (anterior: sin t < 0) mid-surface area and boundary length (annulus side, free edge,
// the two commissural sides).
std::pair<double, double> leaflet_area(const Geometry& g, bool anterior) {
  double area = 0, edge = 0;
  const double dt = 2 * M_PI / kN;
  for (int i = 0; i < kN; ++i) {
    const double t = t_at(i);
    if ((std::sin(t) < 0) != anterior) continue;
    const double L = g.length(t);
    const int ns = 200;
    for (int k = 0; k < ns; ++k) {
      const double s = (k + 0.5) * L / ns;
      const Vector3d Pt =
          (g.annulus(t + 1e-6) + s * g.dir(t + 1e-6) - g.annulus(t - 1e-6) - s * g.dir(t - 1e-6)) /
          2e-6;
      area += Pt.cross(g.dir(t)).norm() * (L / ns) * dt;
    }
    edge += ((g.annulus(t + dt / 2) - g.annulus(t - dt / 2)).norm() +
             (g.annulus(t + dt / 2) + g.length(t + dt / 2) * g.dir(t + dt / 2) -
              g.annulus(t - dt / 2) - g.length(t - dt / 2) * g.dir(t - dt / 2))
                 .norm());
  }
  return {area, edge + 2 * g.L_comm};
}

// Distance from x to the leaflet surface, the closest t found on the sampled turn.
double distance_to_leaflet(const Geometry& g, bool anterior, const Vector3d& x) {
  double best = 1e300;
  for (int i = 0; i < kN; i += 4) {
    const double t = t_at(i);
    if ((std::sin(t) < 0) != anterior) continue;
    const Vector3d A = g.annulus(t), d = g.dir(t);
    const double s = std::clamp((x - A).dot(d), 0.0, g.length(t));
    best = std::min(best, (x - A - s * d).norm());
  }
  return best;
}

}  // namespace

TEST(SegmentPhantomGeometry, MitralMeasurementsAndMidSurfacesAreThePhantoms) {
  const Geometry g;
  json params = {{"annulus_ap_mm", g.ap},
                 {"annulus_cw_mm", g.cw},
                 {"saddle_height_mm", g.h},
                 {"anterior_length_mm", g.L_ant},
                 {"posterior_length_mm", g.L_post}};
  json kase = mitral_phantom_case("mpg", params);
  fs::path d = tmp_dir("mitral_phantom_geometry");
  auto r = run_segment(kase, d);
  ASSERT_EQ(r.rc, 0) << r.err;
  const double vox = 0.5;  // phantom default voxel
  json M = read_json(d / "out" / "measurements.json");

  double perim = 0, area2d = 0, area3d = 0;
  Vector3d c = Vector3d::Zero();
  for (int i = 0; i < kN; ++i) {
    const double dl = (g.annulus(t_at(i + 1)) - g.annulus(t_at(i))).norm();
    perim += dl;
    c += dl * g.annulus(t_at(i));
  }
  c /= perim;
  for (int i = 0; i < kN; ++i) {
    const Vector3d cr = (g.annulus(t_at(i)) - c).cross(g.annulus(t_at(i + 1)) - c);
    area3d += 0.5 * cr.norm();
    area2d += 0.5 * cr.z();
  }
  std::printf(
      "phantom: circumference %.2f mm (measured %.2f), area 2d %.1f (%.1f), 3d %.1f "
      "(%.1f) mm2, sphericity %.4f (%.4f)\n",
      perim, value(M, "annulus_circumference"), area2d, value(M, "annulus_area_2d"), area3d,
      value(M, "annulus_area_3d"), g.ap / g.cw, value(M, "sphericity_index"));
  EXPECT_NEAR(value(M, "annulus_circumference"), perim, M_PI * vox);
  EXPECT_NEAR(value(M, "annulus_area_2d"), area2d, perim * vox / 2);
  EXPECT_NEAR(value(M, "annulus_area_3d"), area3d, perim * vox / 2);
  EXPECT_NEAR(value(M, "sphericity_index"), g.ap / g.cw, vox / g.cw * (1 + g.ap / g.cw));

  for (bool ant : {true, false}) {
    const std::string name = ant ? "anterior" : "posterior";
    const auto [area, edge] = leaflet_area(g, ant);
    const double meas = value(M, name + "_leaflet_area");
    vsph::seg::TriMesh m =
        vsph::seg::read_surface(d / "out" / "structures" / (name + "_leaflet.vtp"));
    double sum = 0, worst = 0;
    for (const auto& p : m.points) {
      const double dist = distance_to_leaflet(g, ant, p);
      sum += dist;
      worst = std::max(worst, dist);
    }
    const double mean = sum / m.points.size();
    std::printf(
        "%s leaflet: area %.1f mm2 (measured %.1f, boundary %.1f mm); mid-surface "
        "distance mean %.3f max %.3f mm over %zu nodes\n",
        name.c_str(), area, meas, edge, mean, worst, m.points.size());
    EXPECT_NEAR(meas, area, edge * vox) << name;
    EXPECT_LT(mean, vox / 2) << name;
    EXPECT_LT(worst, 1.0 + vox / 2) << name;
  }
}
