// centreline.csv on lumens whose centreline is known: the aorta phantom (straight ascending
// tube, semicircular arch of radius R with three branches on top, straight descending tube)
// and an oblique straight tube given as an open surface.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "seg_test_util.hpp"
#include "valvesph/core/centreline.hpp"

using namespace segtest;
using Eigen::Vector3d;

namespace {

// The phantom's centreline (defaults: ascending length La = 50, arch radius R = 35 centred at
// (0, R, La) in the y-z plane, descending length Ld = 100) sampled every 0.05 mm, with arc
// length.
struct Analytic {
  std::vector<Vector3d> p;
  std::vector<double> s;
  void add(const Vector3d& q) {
    s.push_back(p.empty() ? 0.0 : s.back() + (q - p.back()).norm());
    p.push_back(q);
  }
  // Index of the sample nearest q.
  size_t nearest(const Vector3d& q) const {
    size_t k = 0;
    for (size_t i = 1; i < p.size(); ++i)
      if ((p[i] - q).squaredNorm() < (p[k] - q).squaredNorm()) k = i;
    return k;
  }
};

Analytic phantom_centreline() {
  const double R = 35, La = 50, Ld = 100;
  Analytic a;
  for (int i = 0; i <= 1000; ++i) a.add({0, 0, La * i / 1000});
  for (int i = 1; i <= 2200; ++i) {
    const double psi = M_PI * i / 2200;
    a.add({0, R - R * std::cos(psi), La + R * std::sin(psi)});
  }
  for (int i = 1; i <= 2000; ++i) a.add({0, 2 * R, La - Ld * i / 2000});
  return a;
}

}  // namespace

// Every point within 0.6 mm (0.6 voxel of the phantom's 1 mm label map) of the analytic
// centreline, including across the three branch ostia (measured 0.47 mm at the arch top); its
// arc length within 0.5 mm of the analytic arc length there (measured 0.16 mm); the total
// length within 0.2 % of La + pi R + Ld = 259.96 mm (measured 259.98 mm); along the ascending
// tube the tangent within 1 degree of +z and the section area within 3 % of pi 15^2 (the
// voxel staircase of the label map, smoothed: measured 701.5 against 706.9 mm^2).
TEST(Centreline, AortaPhantomCentrelineFollowsItsAxis) {
  json kase = {{"id", "cl"}, {"scenario", "aortic_fsi"}, {"inputs", {{"phantom", "aorta"}}}};
  fs::path d = tmp_dir("centreline_phantom");
  auto r = run_segment(kase, d);
  ASSERT_EQ(r.rc, 0) << r.err;
  const json L = read_json(d / "out" / "landmarks.json");
  ASSERT_TRUE(L.contains("centreline"));
  EXPECT_EQ(L["centreline"]["file"], "centreline.csv");
  EXPECT_EQ(L["centreline"]["from"], "inlet");
  EXPECT_EQ(L["centreline"]["to"], "descending");
  const auto rows = vsph::read_centreline_csv(d / "out" / "centreline.csv");
  const Analytic a = phantom_centreline();
  double worst = 0, worst_s = 0;
  for (const auto& q : rows) {
    const size_t k = a.nearest(q.point);
    worst = std::max(worst, (a.p[k] - q.point).norm());
    worst_s = std::max(worst_s, std::abs(a.s[k] - q.s_mm));
    if (q.s_mm < 35) {
      EXPECT_GT(q.tangent.z(), std::cos(M_PI / 180)) << "s = " << q.s_mm;
      EXPECT_NEAR(q.section_area_mm2, M_PI * 225, 0.03 * M_PI * 225) << "s = " << q.s_mm;
    }
  }
  std::cout << "  phantom centreline: " << rows.size() << " points, length " << rows.back().s_mm
            << " mm (analytic " << a.s.back() << "), farthest " << worst
            << " mm from the axis, arc length off by up to " << worst_s << " mm\n";
  EXPECT_LT(worst, 0.6);
  EXPECT_LT(worst_s, 0.5);
  EXPECT_NEAR(rows.back().s_mm, a.s.back(), 0.002 * a.s.back());
  EXPECT_NEAR(L["centreline"]["length_mm"].get<double>(), rows.back().s_mm, 1e-5);
}

// A straight tube of radius 8 mm, 120 mm long, tilted off every grid axis, given as an open
// surface (its two open ends are the openings): the centreline is its axis within 0.05 mm
// (every cross-section of the polygonal tube is centred on it: measured 1e-6 mm; without the
// centroid step the smoothed voxel path alone is 0.17 mm off, its tangent 3.6 degrees), length
// within 0.5 %,
// tangent within 1 degree; with segmentation.centreline none no centreline is written.
TEST(Centreline, ObliqueTubeSurfaceCentrelineIsItsAxis) {
  fs::path d = tmp_dir("centreline_oblique");
  vsph::seg::TriMesh tube = tube_mesh(96, 120, 8.0, 8.0, 120.0);
  const Eigen::Matrix3d rot =
      (Eigen::AngleAxisd(0.61, Vector3d::UnitX()) * Eigen::AngleAxisd(0.4, Vector3d::UnitY()))
          .toRotationMatrix();
  const Vector3d shift(3.3, -7.1, 11.9), axis = rot * Vector3d::UnitZ();
  for (auto& p : tube.points) p = rot * p + shift;
  write_stl(tube, d / "tube.stl");
  json kase = {{"id", "ob"},
               {"scenario", "aortic_fsi"},
               {"inputs", {{"surface", "tube.stl"}, {"surface_kind", "open_ends"}}}};
  auto r = run_segment(kase, d);
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto rows = vsph::read_centreline_csv(d / "out" / "centreline.csv");
  double worst = 0, worst_angle = 0;
  for (const auto& q : rows) {
    const Vector3d v = q.point - shift;
    worst = std::max(worst, (v - v.dot(axis) * axis).norm());
    worst_angle = std::max(worst_angle, std::acos(std::min(1.0, std::abs(q.tangent.dot(axis)))));
  }
  std::cout << "  oblique tube: length " << rows.back().s_mm << " mm, farthest " << worst
            << " mm from the axis, tangent up to " << worst_angle * 180 / M_PI << " deg off\n";
  EXPECT_LT(worst, 0.05);
  EXPECT_LT(worst_angle, M_PI / 180);
  EXPECT_NEAR(rows.back().s_mm, 120.0, 0.6);
  kase["segmentation"] = {{"centreline", "none"}};
  fs::path e = tmp_dir("centreline_none");
  write_stl(tube, e / "tube.stl");
  ASSERT_EQ(run_segment(kase, e).rc, 0);
  EXPECT_FALSE(fs::exists(e / "out" / "centreline.csv"));
  EXPECT_FALSE(read_json(e / "out" / "landmarks.json").contains("centreline"));
}

// A voxel coarser than the lumen (a 3.2 mm tube at 5 mm) leaves no lumen voxel to start
// from: the stage stops with one line naming the opening and the key, and writes nothing.
TEST(Centreline, VoxelCoarserThanTheLumenIsAnError) {
  fs::path d = tmp_dir("centreline_coarse");
  write_stl(tube_mesh(48, 40, 1.6, 1.6, 40.0), d / "tube.stl");
  json kase = {{"id", "co"},
               {"scenario", "aortic_fsi"},
               {"inputs", {{"surface", "tube.stl"}, {"surface_kind", "open_ends"}}},
               {"segmentation", {{"centreline_voxel_mm", 5.0}}}};
  auto r = run_segment(kase, d);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("centreline: no lumen voxel at opening 'inlet'"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("segmentation.centreline_voxel_mm"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(d / "out"));
}
