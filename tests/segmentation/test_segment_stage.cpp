// valvesph-segment end to end on the built-in phantoms: what it measures equals what the
// phantom was asked for within one voxel (the criterion), and the outputs follow
// docs/contracts.md "segmentation/".
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "seg_test_util.hpp"
#include "valvesph/phantom/phantoms.hpp"
#include "valvesph/segmentation/label_grid.hpp"
#include "valvesph/segmentation/mesh.hpp"
#include "valvesph/segmentation/vtk_io.hpp"

using namespace segtest;
using Eigen::Vector3d;

namespace {
Vector3d v3(const json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }
double value(const json& m, const std::string& k) { return m.at(k).at("value").get<double>(); }
// Half the side of a regular n-gon of circumradius R.
double R_side(double R, int n) { return R * std::sin(M_PI / n); }
}  // namespace

TEST(SegmentStage, MitralPhantomMeasuredEqualsRequested) {
  json params = {{"annulus_ap_mm", 34.0},
                 {"annulus_cw_mm", 42.0},
                 {"saddle_height_mm", 8.0},
                 {"anterior_length_mm", 22.0},
                 {"posterior_length_mm", 15.0}};
  json kase = mitral_phantom_case("mp", params);
  fs::path d = tmp_dir("mitral_phantom");
  auto r = run_segment(kase, d);
  ASSERT_EQ(r.rc, 0) << r.err;
  const double vox = 0.5;  // phantom default voxel
  json M = read_json(d / "out" / "measurements.json");
  EXPECT_NEAR(value(M, "annulus_ap_diameter"), 34.0, vox);
  EXPECT_NEAR(value(M, "annulus_commissural_width"), 42.0, vox);
  EXPECT_NEAR(value(M, "annular_height"), 8.0, vox);
  EXPECT_NEAR(value(M, "anterior_leaflet_length"), 22.0,
              2 * vox);  // the leaflet starts off the annulus tube
  EXPECT_NEAR(value(M, "posterior_leaflet_length"), 15.0, 2 * vox);
  EXPECT_NEAR(value(M, "anterior_leaflet_segmented_thickness"), 2.0, vox);
  // Circumference, areas, sphericity, leaflet areas and the mid-surfaces' distance to the
  // phantom's own surfaces: test_segment_phantom_geometry.cpp.
  EXPECT_GE(value(M, "annulus_area_3d"), value(M, "annulus_area_2d"));

  json L = read_json(d / "out" / "landmarks.json");
  EXPECT_EQ(L["units"], "mm");
  EXPECT_EQ(L["frame"], "LPS");
  EXPECT_EQ(L["phase"], "open");
  // Phantom: axis -z (atrium +z), anterolateral commissure at +x, horn at -y.
  EXPECT_GT(-v3(L["valve_axis"]).z(), 0.999);
  EXPECT_NEAR((v3(L["commissures"]["anterolateral"]) - Vector3d(21, 0, -4)).norm(), 0, 2 * vox);
  EXPECT_NEAR((v3(L["commissures"]["posteromedial"]) - Vector3d(-21, 0, -4)).norm(), 0, 2 * vox);
  EXPECT_LT(v3(L["saddle_horn"]).y(), -10.0);
  EXPECT_EQ(L["papillary_source"], "landmark_file");
  EXPECT_GT(L["annulus"].size(), 24u);
  EXPECT_GT(L["free_edges"]["anterior"].size(), 10u);

  // Mid-surfaces: open, all six scallops present.
  for (const char* file : {"anterior_leaflet.vtp", "posterior_leaflet.vtp"})
    EXPECT_GT(
        vsph::seg::edge_stats(vsph::seg::read_surface(d / "out" / "structures" / file)).boundary,
        0u)
        << file;
  EXPECT_TRUE(fs::exists(d / "out" / "structures" / "annulus.vtp"));
  for (const char* s : {"A1", "A2", "A3", "P1", "P2", "P3"})
    EXPECT_GT(value(M, std::string("scallop_") + s + "_area"), 20.0) << s;
  EXPECT_TRUE(fs::exists(d / "out" / "manifest.json"));
}

TEST(SegmentStage, AortaPhantomOpeningsAndVolume) {
  json kase = {{"id", "ap"}, {"scenario", "aortic_fsi"}, {"inputs", {{"phantom", "aorta"}}}};
  fs::path d = tmp_dir("aorta_phantom");
  auto r = run_segment(kase, d);
  ASSERT_EQ(r.rc, 0) << r.err;
  auto ph = vsph::phantom::make_aorta(vsph::phantom::aorta_schema()->load(json::object(), "p"));
  json L = read_json(d / "out" / "landmarks.json");
  ASSERT_EQ(L["openings"].size(), ph.landmarks["openings"].size());
  const double vox = 1.0;
  for (size_t i = 0; i < L["openings"].size(); ++i) {
    const json &o = L["openings"][i], &want = ph.landmarks["openings"][i];
    EXPECT_EQ(o["name"], want["name"]);
    EXPECT_NEAR(o["diameter_mm"].get<double>(), want["diameter"].get<double>(), vox) << o["name"];
    EXPECT_GT(v3(o["normal"]).dot(v3(want["normal"])), 0.99) << o["name"];
    EXPECT_LT((v3(o["centre"]) - v3(want["centre"])).norm(), vox) << o["name"];
  }
  vsph::seg::TriMesh lumen = vsph::seg::read_surface(d / "out" / "structures" / "lumen.vtp");
  EXPECT_TRUE(vsph::seg::is_closed(lumen));
  // Enclosed volume against the phantom's voxel count: within one voxel layer over the wall.
  const double v_surf = vsph::seg::signed_volume(lumen);
  const double v_vox = ph.volume.count(1) * std::pow(ph.volume.spacing_mm, 3);
  EXPECT_NEAR(v_surf, v_vox, 0.5 * vox * vsph::seg::surface_area(lumen));
  EXPECT_NEAR(v_surf / v_vox, 1.0, 0.02);
  json M = read_json(d / "out" / "measurements.json");
  EXPECT_LT(value(M, "wall_area"), value(M, "lumen_surface_area"));
}

// Papillary tips from labels (the most atrial tenth of each muscle's voxels) and from a
// landmark file (two clusters of head points), on the phantom label map with stamped muscles.
TEST(SegmentStage, PapillaryTipsFromLabelsAndLandmarkFile) {
  auto ph = vsph::phantom::make_mitral(vsph::phantom::mitral_schema()->load(json::object(), "p"));
  const Vector3d al = v3(ph.landmarks["papillary_tips"]["anterolateral"]);
  const Vector3d pm = v3(ph.landmarks["papillary_tips"]["posteromedial"]);
  const double r = 3.0;  // mm, muscle head radius
  ph.volume.stamp_sphere(al, r, 4);
  ph.volume.stamp_sphere(pm, r, 5);
  fs::path d = tmp_dir("papillary");
  vsph::phantom::write_nifti(ph.volume, d / "valve.nii.gz");
  json kase = {{"id", "pap"},
               {"scenario", "mitral_structural"},
               {"inputs",
                {{"label_map", (d / "valve.nii.gz").string()},
                 {"phase", "open"},
                 {"labels", {{"papillary_anterolateral", 4}, {"papillary_posteromedial", 5}}}}}};
  auto res = run_segment(kase, d);
  ASSERT_EQ(res.rc, 0) << res.err;
  json L = read_json(d / "out" / "landmarks.json");
  EXPECT_EQ(L["papillary_source"], "labels");
  // The tip is the muscle's atrial end: within the head radius of the sphere centre.
  EXPECT_LT((v3(L["papillary_tips"]["anterolateral"]) - al).norm(), r);
  EXPECT_LT((v3(L["papillary_tips"]["posteromedial"]) - pm).norm(), r);
  EXPECT_GT(v3(L["papillary_tips"]["anterolateral"]).z(), al.z());  // atrium is +z

  // Landmark file: four head points around each tip, listed posteromedial first.
  fs::path d2 = tmp_dir("papillary_csv");
  {
    std::ofstream f(d2 / "tips.csv");
    f << "x_mm,y_mm,z_mm\n";
    for (const Vector3d& c : {pm, al})
      for (const Vector3d& o :
           {Vector3d(1, 0, 0), Vector3d(-1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, -1, 0)}) {
        Vector3d p = c + o;
        f << p.x() << "," << p.y() << "," << p.z() << "\n";
      }
  }
  kase["inputs"]["labels"] = json::object();
  kase["inputs"]["landmarks"] = {{"papillary", (d2 / "tips.csv").string()}};
  res = run_segment(kase, d2);
  ASSERT_EQ(res.rc, 0) << res.err;
  L = read_json(d2 / "out" / "landmarks.json");
  EXPECT_EQ(L["papillary_source"], "landmark_file");
  EXPECT_LT((v3(L["papillary_tips"]["anterolateral"]) - al).norm(),
            1e-4);  // CSV written with 6 digits
  EXPECT_LT((v3(L["papillary_tips"]["posteromedial"]) - pm).norm(), 1e-4);
}

// An open tube (surface_kind open_ends): its two boundary loops become the openings, capped.
TEST(SegmentStage, OpenEndedSurfaceIsCappedAtItsLoops) {
  fs::path d = tmp_dir("open_ends");
  write_stl(tube_mesh(48, 12, 10.0, 10.0, 60.0), d / "tube.stl");
  json kase = {
      {"id", "tube"},
      {"scenario", "aortic_fsi"},
      {"inputs",
       {{"surface", (d / "tube.stl").string()}, {"unit", "mm"}, {"surface_kind", "open_ends"}}}};
  auto res = run_segment(kase, d);
  ASSERT_EQ(res.rc, 0) << res.err;
  json L = read_json(d / "out" / "landmarks.json");
  ASSERT_EQ(L["openings"].size(), 2u);
  // Polygon of 48 sides: area = (n/2) R^2 sin(2 pi / n).
  const double area = 24 * 100 * std::sin(2 * M_PI / 48);
  for (const auto& o : L["openings"]) {
    EXPECT_NEAR(o["area_mm2"].get<double>(), area, 1e-6 * area);
    Vector3d c = v3(o["centre"]), n = v3(o["normal"]);
    EXPECT_NEAR(std::abs(n.z()), 1.0, 1e-9);
    EXPECT_GT(n.z() * (c.z() - 30.0), 0) << "normal must point away from the tube's middle";
  }
  json M = read_json(d / "out" / "measurements.json");
  EXPECT_NEAR(value(M, "lumen_volume"), area * 60.0, 1e-6 * area * 60);
  EXPECT_NEAR(value(M, "wall_area"), 48 * 2 * R_side(10.0, 48) * 60.0,
              1e-6 * value(M, "wall_area"));
}

// Annulus from a landmark file instead of the label: same measurements within one voxel.
TEST(SegmentStage, AnnulusFromLandmarkFile) {
  auto ph = vsph::phantom::make_mitral(vsph::phantom::mitral_schema()->load(json::object(), "p"));
  fs::path d = tmp_dir("annulus_csv");
  vsph::phantom::write_nifti(ph.volume, d / "valve.nii.gz");
  {
    // The phantom's annulus: a = 19, anterior b = 13, posterior b = 17, saddle height 6 (defaults).
    std::ofstream f(d / "annulus.csv");
    f.precision(10);
    f << "x_mm,y_mm,z_mm\n";
    for (int i = 0; i < 450; ++i) {
      double t = 2 * M_PI * i / 450, b = std::sin(t) < 0 ? 13.0 : 17.0;
      f << 19 * std::cos(t) << "," << b * std::sin(t) << "," << -3 * std::cos(2 * t) << "\n";
    }
  }
  json kase = {{"id", "ann"},
               {"scenario", "mitral_structural"},
               {"inputs",
                {{"label_map", (d / "valve.nii.gz").string()},
                 {"phase", "open"},
                 {"labels", {{"annulus", 99}}},
                 {"landmarks", {{"annulus", (d / "annulus.csv").string()}}}}}};
  auto res = run_segment(kase, d);
  ASSERT_EQ(res.rc, 0) << res.err;
  json M = read_json(d / "out" / "measurements.json");
  EXPECT_NEAR(value(M, "annulus_ap_diameter"), 30.0, 0.5);
  EXPECT_NEAR(value(M, "annulus_commissural_width"), 38.0, 0.5);
  EXPECT_NEAR(value(M, "annular_height"), 6.0, 0.5);
  EXPECT_NEAR(value(M, "anterior_leaflet_length"), 23.0, 1.0);
}
