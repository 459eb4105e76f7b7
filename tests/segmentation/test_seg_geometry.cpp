// Unit checks of the segmentation geometry on small shapes with known answers.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

#include "valvesph/core/check.hpp"
#include "valvesph/phantom/phantoms.hpp"
#include "valvesph/segmentation/curve.hpp"
#include "valvesph/segmentation/mesh.hpp"
#include "valvesph/segmentation/papillary.hpp"

using namespace vsph::seg;
using vsph::json;
constexpr double kPi = std::numbers::pi;

namespace {

// Closed, outward-oriented box [0,a]x[0,b]x[0,c], each face split in n x n squares.
TriMesh box(double a, double b, double c, int n) {
  TriMesh m;
  auto face = [&](Vector3d o, Vector3d u, Vector3d v) {
    int base = static_cast<int>(m.points.size());
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        m.points.push_back(o + u * (double(i) / n) + v * (double(j) / n));
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        int p = base + i + (n + 1) * j;
        m.tris.push_back({p, p + 1, p + n + 2});
        m.tris.push_back({p, p + n + 2, p + n + 1});
      }
  };
  Vector3d X(a, 0, 0), Y(0, b, 0), Z(0, 0, c), O = Vector3d::Zero();
  face(O, Y, X);
  face(Z, X, Y);
  face(O, X, Z);
  face(Y, Z, X);
  face(O, Z, Y);
  face(X, Y, Z);
  // Merge the duplicated edge points so the box is one closed surface.
  std::vector<int> id(m.points.size());
  std::vector<Vector3d> uniq;
  for (size_t i = 0; i < m.points.size(); ++i) {
    int found = -1;
    for (size_t k = 0; k < uniq.size() && found < 0; ++k)
      if ((uniq[k] - m.points[i]).norm() < 1e-9) found = static_cast<int>(k);
    if (found < 0) found = static_cast<int>(uniq.size()), uniq.push_back(m.points[i]);
    id[i] = found;
  }
  for (auto& t : m.tris)
    for (int& v : t) v = id[v];
  m.points = uniq;
  return m;
}

}  // namespace

TEST(SegGeometry, BoxVolumeAreaClosedness) {
  TriMesh m = box(2, 3, 4, 3);
  EXPECT_TRUE(is_closed(m));
  EXPECT_NEAR(signed_volume(m), 24.0, 1e-9);
  EXPECT_NEAR(surface_area(m), 2 * (6 + 8 + 12), 1e-9);
  // Voxel count at h = 0.05: exact up to the samples on the faces (none: offsets of h/2).
  EXPECT_NEAR(voxelised_volume(m, 0.05), 24.0, 0.05 * 24);
  InsideTest t(m);
  EXPECT_TRUE(t.inside({1, 1.5, 2}));
  EXPECT_FALSE(t.inside({1, 1.5, 4.5}));
  EXPECT_FALSE(t.inside({-0.1, 1.5, 2}));
  auto d = distances_to_mesh(m, {Vector3d(1, 1.5, 9), Vector3d(1, 1.5, 2), Vector3d(5, 6, 4)});
  EXPECT_NEAR(d[0], 5.0, 1e-9);
  EXPECT_NEAR(d[1], 1.0, 1e-9);
  EXPECT_NEAR(d[2], std::sqrt(18.0), 1e-9);  // to the edge point (2,3,4)
}

TEST(SegGeometry, OpenMeshLoopsAndCaps) {
  TriMesh m = box(2, 2, 2, 2);
  // Remove the two top-face triangles of one square: one boundary loop of 4 edges.
  std::vector<std::array<int, 3>> kept;
  for (auto& t : m.tris) {
    Vector3d c = (m.points[t[0]] + m.points[t[1]] + m.points[t[2]]) / 3.0;
    if (!(c.z() > 1.99 && c.x() < 1 && c.y() < 1)) kept.push_back(t);
  }
  m.tris = kept;
  EXPECT_FALSE(is_closed(m));
  EXPECT_EQ(edge_stats(m).boundary, 4u);
  auto loops = boundary_loops(m);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 4u);
  cap_loops(m, loops);
  EXPECT_TRUE(is_closed(m));
  EXPECT_NEAR(signed_volume(m), 8.0, 1e-9);  // the cap is planar: volume restored exactly
}

TEST(SegGeometry, PlaneSectionArea) {
  TriMesh m = box(2, 3, 4, 4);
  auto loops = plane_section(m, {0, 0, 1.3}, {0, 0, 1});
  ASSERT_EQ(loops.size(), 1u);
  Vector3d c;
  EXPECT_NEAR(loop_area(loops[0], {0, 0, 1}, &c), 6.0, 1e-9);
  EXPECT_NEAR((c - Vector3d(1, 1.5, 1.3)).norm(), 0, 1e-9);
  EXPECT_NEAR(polyline_length(loops[0]), 10.0, 1e-9);
}

TEST(SegGeometry, FourierCurveOfASaddle) {
  // Saddle ellipse: a = 20, b = 15, height 6: the fit reproduces it to well under 0.01 mm.
  std::vector<Vector3d> pts;
  for (int i = 0; i < 500; ++i) {
    double t = 2 * kPi * i / 500;
    pts.emplace_back(20 * std::cos(t), 15 * std::sin(t), -3 * std::cos(2 * t));
  }
  PlaneFrame f = fit_plane(pts);
  EXPECT_NEAR(std::abs(f.normal.z()), 1.0, 1e-9);
  ClosedCurve c = fit_closed_curve(pts, f, 8);
  Polyline s = c.sample(360);
  double worst = 0;
  for (const auto& p : s.points) {
    double best = 1e9;
    for (const auto& q : pts) best = std::min(best, (p - q).norm());
    worst = std::max(worst, best);
  }
  EXPECT_LT(worst, 0.2);  // point spacing of the reference is ~0.25 mm
  // Ramanujan's perimeter of the ellipse, plus the small saddle contribution.
  double h = std::pow(20.0 - 15.0, 2) / std::pow(35.0, 2);
  double per = kPi * 35 * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
  EXPECT_NEAR(polyline_length(s), per, 0.03 * per);
}

// Annular height on analytic saddle rings, moved and turned anywhere: a saddle of height H
// about its plane gives H exactly; a tilted one (z += 0.2 x) the spread about its own
// least-squares plane, found here by a direct search over the plane's tilt (by symmetry its
// normal lies in the x-z plane), not H + 0.4 a as an extent along a fixed axis would; through
// the fitted curve (8 harmonics, 180 points as the stage samples it) within 0.1 mm, a fifth
// of an echo voxel (measured -0.005 and -0.058 mm: the fit's ridge term damps the harmonics).
TEST(SegGeometry, AnnularHeightOfSaddleRings) {
  const double a = 20, b = 15, H = 8;
  const Eigen::Matrix3d rot =
      (Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  const Vector3d shift(-12, 40, 7);
  for (double tilt : {0.0, 0.2}) {
    std::vector<Vector3d> flat, ring;  // in the saddle's frame; moved and turned
    for (int i = 0; i < 720; ++i) {
      const double t = 2 * kPi * i / 720, x = a * std::cos(t);
      flat.emplace_back(x, b * std::sin(t), 0.5 * H * std::cos(2 * t) + tilt * x);
      ring.push_back(rot * flat.back() + shift);
    }
    auto spread = [&](double phi, double* sq) {  // about the plane of normal (-sin, 0, cos)
      const Vector3d n(-std::sin(phi), 0, std::cos(phi));
      double lo = 1e9, hi = -1e9, s2 = 0;
      for (const auto& p : flat) lo = std::min(lo, p.dot(n)), hi = std::max(hi, p.dot(n));
      for (const auto& p : flat) s2 += p.dot(n) * p.dot(n);  // the centroid is the origin
      if (sq) *sq = s2;
      return hi - lo;
    };
    double lo = -0.5, hi = 0.5;  // golden-section search of the least-squares tilt
    for (int it = 0; it < 200; ++it) {
      const double m1 = hi - 0.618 * (hi - lo), m2 = lo + 0.618 * (hi - lo);
      double s1, s2;
      spread(m1, &s1), spread(m2, &s2);
      (s1 < s2 ? hi : lo) = s1 < s2 ? m2 : m1;
    }
    const double expect = spread(0.5 * (lo + hi), nullptr);
    if (tilt == 0) EXPECT_NEAR(expect, H, 1e-6);
    EXPECT_NEAR(annular_height(ring), expect, 1e-6) << "tilt " << tilt;
    if (tilt > 0) EXPECT_GT(std::abs(annular_height(ring) - (H + 2 * tilt * a)), 1.0);
    const ClosedCurve c = fit_closed_curve(ring, fit_plane(ring), 8);
    std::printf("tilt %.1f: annular height %.4f (curve fit %.4f), least-squares %.4f mm\n", tilt,
                annular_height(ring), annular_height(c.sample(180).points), expect);
    EXPECT_NEAR(annular_height(c.sample(180).points), expect, 0.1) << "tilt " << tilt;
  }
}

TEST(SegGeometry, PapillaryRuleOnACircularAnnulus) {
  // Circle of radius 15 in z = 0, ventricle at -z, anterior midpoint at -y, anterolateral
  // side +x. The 2- and 4-hour points (azimuth 60 and 120 degrees from anterior) are 15 mm
  // apart, their midpoint 15 cos 30 from the axis; the tip lies sqrt(23.5^2 - 7.5^2) below it.
  std::vector<Vector3d> ring;
  for (int i = 0; i < 360; ++i)
    ring.emplace_back(15 * std::cos(i * kPi / 180), 15 * std::sin(i * kPi / 180), 0);
  PlaneFrame f;
  f.normal = Vector3d(0, 0, -1);
  auto tips = estimate_papillary_tips(f, ring, {15, 0, 0}, {-15, 0, 0}, {0, 1, 0}, PapillaryRule{});
  const double h = std::sqrt(23.5 * 23.5 - 7.5 * 7.5), r = 15 * std::cos(kPi / 6);
  EXPECT_LT((tips[0] - Vector3d(r, 0, -h)).norm(), 1e-9);
  EXPECT_LT((tips[1] - Vector3d(-r, 0, -h)).norm(), 1e-9);
  for (const auto& t : tips)
    for (double az : {60.0, 120.0}) {
      // The annulus point at that azimuth from anterior (-y) on the tip's side.
      const double a = az * kPi / 180, side = t.x() > 0 ? 1 : -1;
      const Vector3d p(15 * side * std::sin(a), -15 * std::cos(a), 0);
      EXPECT_NEAR((t - p).norm(), 23.5, 1e-9);
    }
  // An annulus too large for the distance: one-line error.
  for (auto& p : ring) p *= 4;
  EXPECT_THROW(
      estimate_papillary_tips(f, ring, {60, 0, 0}, {-60, 0, 0}, {0, 1, 0}, PapillaryRule{}),
      vsph::Error);
}

TEST(SegGeometry, AnnulusOnlyLandmarksOfASaddle) {
  // Commissures at +-x low (z = -3, ventricle at -z), posterior side +y bulging more.
  std::vector<Vector3d> ring;
  for (int i = 0; i < 400; ++i) {
    double t = 2 * kPi * i / 400;
    double b = std::sin(t) > 0 ? 17.0 : 12.0;
    ring.emplace_back(20 * std::cos(t), b * std::sin(t), 3 * std::cos(2 * t) * -1);
  }
  auto L = annulus_only_landmarks(ring);
  EXPECT_LT(L.axis_frame.normal.z(), -0.99);
  EXPECT_NEAR(std::abs(L.commissure_a.x()), 20.0, 0.3);
  EXPECT_NEAR(L.commissure_a.x(), -L.commissure_b.x(), 0.3);
  EXPECT_GT(L.posterior_dir.y(), 0.99);
}

TEST(SegGeometry, ClusterTwoAndCsv) {
  std::vector<Vector3d> pts{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {30, 0, 0}, {31, 1, 0}};
  auto c = cluster_two(pts);
  EXPECT_NEAR(std::min(c[0].x(), c[1].x()), 1.0 / 3.0, 1e-9);
  EXPECT_NEAR(std::max(c[0].x(), c[1].x()), 30.5, 1e-9);
  auto p = std::filesystem::temp_directory_path() / "vsph_seg_bad.csv";
  std::ofstream(p) << "x_mm,y_mm,z_mm\n1,2,3\n4,five,6\n";
  try {
    read_points_csv(p);
    ADD_FAILURE() << "bad CSV accepted";
  } catch (const vsph::Error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string() + ":3"), std::string::npos) << e.what();
  }
  std::filesystem::remove(p);
}
