// Aortas from label maps users bring: a lumen cut on a ragged slice at the image border, a
// synthetic whole-heart label map (MM-WHS values) whose aortic inlet is the junction with the
// left ventricle, declared openings in the case's unit, and sizes no aorta has.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <iostream>

#include "seg_test_util.hpp"
#include "valvesph/phantom/label_volume.hpp"
#include "valvesph/segmentation/plausibility.hpp"
#include "valvesph/segmentation/vtk_io.hpp"

using namespace segtest;
using Eigen::Vector3d;
using vsph::phantom::LabelVolume;

namespace {
Vector3d v3(const json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

// A straight lumen of radius r (mm) along z through a 1 mm grid of 40 x 40 x nz voxels,
// label 1, leaving the image at both z faces.
LabelVolume tube_volume(double r, int nz) {
  LabelVolume v(Vector3d(0, 0, 0), Vector3d(39, 39, nz - 1), 1.0);
  for (int k = 0; k < v.size.z(); ++k)
    for (int j = 0; j < v.size.y(); ++j)
      for (int i = 0; i < v.size.x(); ++i)
        if (std::hypot(i - 19.5, j - 19.5) < r) v.labels[v.index(i, j, k)] = 1;
  return v;
}

json label_case(const fs::path& nii) {
  return {{"id", "lm"},
          {"scenario", "aortic_fsi"},
          {"inputs", {{"label_map", nii.string()}, {"labels", {{"lumen", 1}}}}}};
}

// Triangles of lumen.vtp tagged as an opening's cap whose plane is more than 25 degrees off
// the opening's (the particle stage treats those as wall and warns), and zero-area ones.
std::pair<int, int> caps_off_plane(const fs::path& out) {
  const vsph::seg::TriMesh m = vsph::seg::read_surface(out / "structures" / "lumen.vtp");
  const json L = read_json(out / "landmarks.json");
  const auto& id = m.cell_data.at("opening_id");
  int off = 0, zero = 0;
  for (size_t t = 0; t < m.tris.size(); ++t) {
    if (id[t] < 0) continue;
    const auto& f = m.tris[t];
    const Vector3d c = (m.points[f[1]] - m.points[f[0]]).cross(m.points[f[2]] - m.points[f[0]]);
    if (c.norm() == 0) {
      ++zero;
      continue;
    }
    off += std::abs(c.normalized().dot(v3(L["openings"][id[t]]["normal"]))) <
           std::cos(25 * M_PI / 180);
  }
  std::cout << out << ": cap triangles off their opening's plane " << off << ", zero-area " << zero
            << "\n";
  return {off, zero};
}

json opening(const json& L, const std::string& name) {
  for (const auto& o : L["openings"])
    if (o["name"] == name) return o;
  ADD_FAILURE() << "no opening " << name;
  return json{{"centre", {0, 0, 0}}, {"normal", {0, 0, 0}}, {"area_mm2", 0}, {"kind", ""}};
}
// The whole-heart volume of WholeHeartInletAtTheLeftVentricle (described there).
double lv_plane(double x) { return 22 + 0.3 * (x - 32); }
// With `branch`: a branch of radius 4 mm leaves the aorta at z = 55 towards -y and ends
// inside the image, rounded, at y = 6 (its last voxels at y = 2).
LabelVolume whole_heart(bool branch = false) {
  LabelVolume v(Vector3d(0, 0, 0), Vector3d(63, 63, 79), 1.0);
  for (int k = 0; k < v.size.z(); ++k)
    for (int j = 0; j < v.size.y(); ++j)
      for (int i = 0; i < v.size.x(); ++i) {
        const double e = std::pow((i - 32) / 24.0, 2) + std::pow((j - 32) / 24.0, 2) +
                         std::pow((k - 10) / 20.0, 2);
        uint8_t& l = v.labels[v.index(i, j, k)];
        const double ra = std::hypot(i - 32, j - 32), rp = std::hypot(i - 50, j - 32);
        const double rb = std::hypot(i - 32, k - 55);
        if ((ra < 11 && k >= lv_plane(i)) ||
            (branch && ((rb < 4 && j >= 6 && j < 32) || std::hypot(rb, j - 6) < 4)))
          l = 6;
        else if (e < 1 && k < lv_plane(i) && k < 28)
          l = e < 0.75 ? 3 : 1;
        else if (rp < 7 && k > 30)
          l = 7;
        else if (std::hypot(i - 10, j - 50) < 6 && k > 35 && k < 60)
          l = 2;
      }
  return v;
}

// 3D Slicer's .seg.nrrd of a volume (one layer, raw), segments as (name, value).
void write_seg_nrrd(const LabelVolume& v, const std::vector<std::pair<std::string, int>>& segs,
                    const fs::path& p) {
  std::ofstream f(p, std::ios::binary);
  f << "NRRD0004\ntype: unsigned char\ndimension: 3\nspace: left-posterior-superior\nsizes: "
    << v.size.x() << " " << v.size.y() << " " << v.size.z()
    << "\nspace directions: (1,0,0) (0,1,0) (0,0,1)\nkinds: domain domain domain\n"
    << "endian: little\nencoding: raw\nspace origin: (0,0,0)\n";
  for (size_t i = 0; i < segs.size(); ++i)
    f << "Segment" << i << "_ID:=Segment_" << i << "\nSegment" << i << "_Name:=" << segs[i].first
      << "\nSegment" << i << "_LabelValue:=" << segs[i].second << "\nSegment" << i << "_Layer:=0\n";
  f << "\n";
  f.write(reinterpret_cast<const char*>(v.labels.data()), std::streamsize(v.labels.size()));
}
}  // namespace

// The top slice keeps only 2 x 2 blocks of a checkerboard (about 40 fragments of 4 voxels
// each on the face): one opening there, the full section's area, not one per fragment.
TEST(AortaLabels, RaggedBorderSliceIsOneOpening) {
  fs::path d = tmp_dir("ragged");
  LabelVolume v = tube_volume(10, 50);
  const int top = v.size.z() - 1;
  for (int j = 0; j < v.size.y(); ++j)
    for (int i = 0; i < v.size.x(); ++i)
      if ((i / 2 + j / 2) % 2) v.labels[v.index(i, j, top)] = 0;
  vsph::phantom::write_nifti(v, d / "ragged.nii.gz");
  auto r = run_segment(label_case(d / "ragged.nii.gz"), d);
  ASSERT_EQ(r.rc, 0) << r.err;
  json L = read_json(d / "out" / "landmarks.json");
  ASSERT_EQ(L["openings"].size(), 2u) << L.dump();
  const double a = M_PI * 100;  // voxelised disc of radius 10: within 5 %
  for (const auto& o : L["openings"]) EXPECT_NEAR(o["area_mm2"].get<double>(), a, 0.05 * a);
  EXPECT_NEAR(v3(opening(L, "outlet_1")["normal"]).z(), 1.0, 1e-6);
  EXPECT_NEAR(v3(opening(L, "inlet")["normal"]).z(), -1.0, 1e-6);
  EXPECT_EQ(caps_off_plane(d / "out").first, 0);
  // The ragged slice has no branch end to cut.
  json kase = label_case(d / "ragged.nii.gz");
  kase["inputs"]["open_branch_ends"] = true;
  r = run_segment(kase, d);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(read_json(d / "out" / "landmarks.json")["openings"], L["openings"]);
}

// Two declared openings on one cross-section are an error naming both.
TEST(AortaLabels, TwoOpeningsOnOneSectionAreAnError) {
  fs::path d = tmp_dir("dup_openings");
  vsph::phantom::write_nifti(tube_volume(10, 50), d / "tube.nii.gz");
  json kase = label_case(d / "tube.nii.gz");
  kase["inputs"]["openings"] = {
      {{"name", "a"}, {"kind", "inlet"}, {"centre", {19.5, 19.5, -0.5}}, {"normal", {0, 0, 1}}},
      {{"name", "b"}, {"centre", {19.0, 19.5, -0.5}}, {"normal", {0, 0, 1}}},
      {{"name", "c"}, {"centre", {19.5, 19.5, 49.5}}, {"normal", {0, 0, 1}}}};
  auto r = run_segment(kase, d);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("openings 'a' and 'b' are the same lumen cross-section"), std::string::npos)
      << r.err;
}

// Declared opening centres are in inputs.unit: the same openings in cm on a cm surface give
// the mm result (before, the centres were read as mm whatever the unit).
TEST(AortaLabels, DeclaredOpeningCentresFollowTheUnit) {
  fs::path d = tmp_dir("opening_unit");
  write_stl(tube_mesh(48, 12, 1.0, 1.0, 6.0), d / "tube_cm.stl");  // cm: 2 across, 6 long
  json kase = {
      {"id", "cm"},
      {"scenario", "aortic_fsi"},
      {"inputs",
       {{"surface", (d / "tube_cm.stl").string()}, {"unit", "cm"}, {"surface_kind", "open_ends"}}}};
  // The open ends are capped; the declared openings (cm) name them.
  kase["inputs"]["openings"] = {
      {{"name", "root"}, {"kind", "inlet"}, {"centre", {0, 0, 0}}, {"normal", {0, 0, -1}}},
      {{"name", "distal"}, {"centre", {0.1, 0, 6.0}}, {"normal", {0, 0, 1}}}};
  auto r = run_segment(kase, d);
  ASSERT_EQ(r.rc, 0) << r.err;
  json L = read_json(d / "out" / "landmarks.json");
  EXPECT_NEAR(v3(opening(L, "distal")["centre"]).z(), 60.0, 1e-3);
  EXPECT_NEAR(opening(L, "distal")["diameter_mm"].get<double>(), 20.0, 0.2);
}

// Synthetic whole-heart label map, MM-WHS values, 1 mm voxels: left ventricle (3) below,
// walled by myocardium (1); the aorta (6), radius 11 mm along z, meets the ventricle on the
// plane z = 22 + 0.3 (x - 32) (tilted 16.7 degrees) and leaves the image at the top; the
// pulmonary artery (7) runs alongside touching it, the left atrium (2) touches nothing. The
// declared neighbour left_ventricle gives the inlet on that plane; the border the outlet; the
// undeclared neighbours give nothing.
TEST(AortaLabels, WholeHeartInletAtTheLeftVentricle) {
  fs::path d = tmp_dir("whole_heart");
  const LabelVolume v = whole_heart();
  vsph::phantom::write_nifti(v, d / "heart.nii.gz");
  json kase = label_case(d / "heart.nii.gz");
  kase["inputs"]["labels"]["lumen"] = 6;
  kase["inputs"]["junctions"] = {
      {{"name", "inlet"}, {"kind", "inlet"}, {"label", "left_ventricle"}}};
  auto r = run_segment(kase, d);
  ASSERT_EQ(r.rc, 0) << r.err;
  json L = read_json(d / "out" / "landmarks.json");
  ASSERT_EQ(L["openings"].size(), 2u) << L.dump();
  json in = opening(L, "inlet"), out = opening(L, "outlet_1");
  std::cout << "inlet: " << in.dump() << "\n";
  EXPECT_EQ(in["kind"], "inlet");
  EXPECT_EQ(out["kind"], "outlet");
  const Vector3d n_expect = Vector3d(0.3, 0, -1).normalized();
  EXPECT_GT(v3(in["normal"]).dot(n_expect), std::cos(3 * M_PI / 180)) << in.dump();
  // On the plane (half a voxel tolerance), at the tube's axis.
  const Vector3d c = v3(in["centre"]);
  EXPECT_NEAR(c.z(), lv_plane(c.x()), 1.0) << in.dump();
  EXPECT_LT(std::hypot(c.x() - 32, c.y() - 32), 1.5) << in.dump();
  // The tube's section perpendicular to the fitted normal (tilted): pi r^2 / cos(16.7 deg).
  const double a = M_PI * 121 / std::abs(n_expect.z());
  EXPECT_NEAR(in["area_mm2"].get<double>(), a, 0.08 * a);
  EXPECT_NEAR(v3(out["normal"]).z(), 1.0, 1e-6);
  EXPECT_EQ(caps_off_plane(d / "out").first, 0);
  // The same neighbour by value, and an unknown name.
  kase["inputs"]["junctions"][0]["label"] = "3";
  r = run_segment(kase, d);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(read_json(d / "out" / "landmarks.json")["openings"], L["openings"]);
  kase["inputs"]["junctions"][0]["label"] = "left_ventricel";
  r = run_segment(kase, d);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("inputs.junctions[0].label: 'left_ventricel' is neither"), std::string::npos)
      << r.err;
  // A declared neighbour the aorta does not touch (the left atrium).
  kase["inputs"]["junctions"][0]["label"] = "heart_atrium_left";
  r = run_segment(kase, d);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("does not touch label 2"), std::string::npos) << r.err;
}

// A cm surface declared as mm (2 mm across, 6 mm long): stopped with the likely unit.
TEST(AortaLabels, AortaTooThinNamesTheUnitMistake) {
  fs::path d = tmp_dir("thin_aorta");
  vsph::seg::TriMesh tube = tube_mesh(48, 60, 1.2, 1.2, 30.0);  // 2.4 cm across, 30 cm long
  write_stl(tube, d / "aorta_cm.stl");
  json kase = {{"id", "thin"},
               {"scenario", "aortic_fsi"},
               {"inputs",
                {{"surface", (d / "aorta_cm.stl").string()},
                 {"unit", "mm"},
                 {"surface_kind", "open_ends"}}}};
  auto r = run_segment(kase, d);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("diameter is 2.4 mm"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("looks like cm declared as 'mm': set inputs.unit to \"cm\""),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(d / "out" / "landmarks.json"));
  kase["inputs"]["unit"] = "cm";
  r = run_segment(kase, d);
  EXPECT_EQ(r.rc, 0) << r.err;
}

// The bounds and the advice on their own: mitral sizes from measurements.json, a surface in
// mm declared as cm, and a label map (no unit) whose spacing is off.
TEST(AortaLabels, PlausibilityAdviceNamesTheUnit) {
  using vsph::seg::check_mitral_sizes;
  auto m = [](double ap, double cw, double al, double pl) {
    auto v = [](double x) { return json{{"value", x}, {"unit", "mm"}}; };
    return json{{"annulus_ap_diameter", v(ap)},
                {"annulus_commissural_width", v(cw)},
                {"anterior_leaflet_length", v(al)},
                {"posterior_leaflet_length", v(pl)}};
  };
  auto message = [](auto f) {
    try {
      f();
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message([&] { check_mitral_sizes(m(30, 38, 23, 14), {"v.vtp", "mm"}); }), "");
  std::string e = message([&] { check_mitral_sizes(m(30, 38, 23, 1.4), {"p.stl", "mm"}); });
  EXPECT_NE(
      e.find("p.stl: the posterior leaflet length is 1.4 mm, implausible (anatomical range 3-60"),
      std::string::npos)
      << e;
  e = message([&] { check_mitral_sizes(m(300, 380, 230, 140), {"v.stl", "cm"}); });
  EXPECT_NE(e.find("AP diameter is 300 mm"), std::string::npos) << e;
  EXPECT_NE(e.find("looks like mm declared as 'cm': set inputs.unit to \"mm\""), std::string::npos)
      << e;
  e = message([&] {
    vsph::seg::Opening o{"root", "inlet", Vector3d::Zero(), Vector3d::UnitZ(), 0.45, 0.76};
    vsph::seg::check_aorta_openings({o}, {"ct.nii.gz", ""});
  });
  EXPECT_NE(e.find("voxel spacing looks 10 times too small"), std::string::npos) << e;
}

// The same heart as a 3D Slicer segmentation with Slicer's terminology names: the lumen by
// inputs.segments, the neighbour by its TotalSegmentator name (a synonym of the segment's).
TEST(AortaLabels, WholeHeartSegmentsByName) {
  fs::path d = tmp_dir("whole_heart_seg");
  const LabelVolume v = whole_heart();
  vsph::phantom::write_nifti(v, d / "heart.nii.gz");
  json kase = label_case(d / "heart.nii.gz");
  kase["inputs"]["labels"]["lumen"] = 6;
  kase["inputs"]["junctions"] = {{{"name", "inlet"}, {"label", "left_ventricle"}}};
  auto r = run_segment(kase, d);
  ASSERT_EQ(r.rc, 0) << r.err;
  const json L = read_json(d / "out" / "landmarks.json");
  write_seg_nrrd(v,
                 {{"Myocardium", 1},
                  {"Left atrium", 2},
                  {"Left ventricle of heart", 3},
                  {"Aorta", 6},
                  {"Pulmonary artery", 7}},
                 d / "heart.seg.nrrd");
  kase = label_case(d / "heart.seg.nrrd");
  kase["inputs"]["segments"] = {{"lumen", "Aorta"}};
  kase["inputs"]["junctions"] = {{{"name", "inlet"}, {"label", "heart_ventricle_left"}}};
  r = run_segment(kase, d);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(read_json(d / "out" / "landmarks.json")["openings"], L["openings"]);
}

// The branch ending inside the image is cut square half a diameter from its end, normal
// along it (-y); without open_branch_ends it stays closed and is no opening.
TEST(AortaLabels, BranchEndInsideTheImageIsCutAsAnOutlet) {
  fs::path d = tmp_dir("branch_end");
  vsph::phantom::write_nifti(whole_heart(true), d / "heart.nii.gz");
  json kase = label_case(d / "heart.nii.gz");
  kase["inputs"]["labels"]["lumen"] = 6;
  kase["inputs"]["junctions"] = {{{"name", "inlet"}, {"label", "left_ventricle"}}};
  auto r = run_segment(kase, d);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(read_json(d / "out" / "landmarks.json")["openings"].size(), 2u);
  kase["inputs"]["open_branch_ends"] = true;
  r = run_segment(kase, d);
  ASSERT_EQ(r.rc, 0) << r.err;
  json L = read_json(d / "out" / "landmarks.json");
  ASSERT_EQ(L["openings"].size(), 3u) << L.dump();
  const json b = opening(L, "branch_end_1");
  std::cout << "branch end: " << b.dump() << "\n";
  EXPECT_EQ(b["kind"], "outlet");
  EXPECT_GT(v3(b["normal"]).dot(Vector3d(0, -1, 0)), std::cos(10 * M_PI / 180)) << b.dump();
  const Vector3d c = v3(b["centre"]);
  EXPECT_LT(std::hypot(c.x() - 32, c.z() - 55), 1.0) << b.dump();
  EXPECT_GT(c.y(), 4.0) << b.dump();
  EXPECT_LT(c.y(), 11.0) << b.dump();
  EXPECT_NEAR(b["diameter_mm"].get<double>(), 8.0, 1.2) << b.dump();
  EXPECT_EQ(caps_off_plane(d / "out").first, 0);
}
