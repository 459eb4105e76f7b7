// A SimVascular-like model made here: a closed tapered tube in cm whose triangles carry
// ModelFaceID (1 wall, 2 and 3 caps), with the project's .mdl (XML) naming the faces beside
// it. It runs with inputs.surface alone; without the .mdl the case lists the cap face ids;
// declared in mm it stops naming the unit; as a cap_surface only the listed ids are caps.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "seg_test_util.hpp"
#include "valvesph/segmentation/vtk_io.hpp"

using namespace segtest;
using Eigen::Vector3d;
using vsph::seg::TriMesh;

namespace {
Vector3d v3(const json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

const int kN = 48;
const double kR0 = 1.3, kR1 = 1.0, kH = 10.0;  // cm

// Tube rings from tube_mesh, closed by fans on centre points sharing the end rings.
TriMesh sv_model() {
  TriMesh m = tube_mesh(kN, 20, kR0, kR1, kH);
  auto& face = m.cell_data["ModelFaceID"];
  face.assign(m.tris.size(), 1);
  const int c0 = static_cast<int>(m.points.size()), c1 = c0 + 1, top = 20 * kN;
  m.points.push_back({0, 0, 0});
  m.points.push_back({0, 0, kH});
  for (int i = 0; i < kN; ++i) {
    m.tris.push_back({c0, (i + 1) % kN, i});
    face.push_back(2);
    m.tris.push_back({c1, top + i, top + (i + 1) % kN});
    face.push_back(3);
  }
  return m;
}

void write_mdl(const fs::path& p) {
  std::ofstream f(p);
  f << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<format version=\"1.0\" />\n"
       "<model type=\"PolyData\">\n  <timestep id=\"0\">\n"
       "    <model_element type=\"PolyData\" num_sampling=\"0\">\n      <faces>\n"
       "        <face id=\"1\" name=\"wall_aorta\" type=\"wall\" visible=\"true\" />\n"
       "        <face id=\"2\" name=\"cap_aorta\" type=\"cap\" visible=\"true\" />\n"
       "        <face id=\"3\" name=\"cap_aorta_2\" type=\"cap\" visible=\"true\" />\n"
       "      </faces>\n    </model_element>\n  </timestep>\n</model>\n";
}

json sv_case(const fs::path& vtp, const std::string& unit) {
  return {{"id", "sv"},
          {"scenario", "aortic_fsi"},
          {"inputs", {{"surface", vtp.string()}, {"unit", unit}}}};
}

double ngon(double r) { return 0.5 * kN * r * r * std::sin(2 * M_PI / kN); }
}  // namespace

TEST(SimVascularModel, FacesNamedByItsMdl) {
  fs::path d = tmp_dir("sv_mdl");
  vsph::seg::write_vtp(sv_model(), d / "demo.vtp");
  write_mdl(d / "demo.mdl");
  auto r = run_segment(sv_case(d / "demo.vtp", "cm"), d);
  ASSERT_EQ(r.rc, 0) << r.err;
  json L = read_json(d / "out" / "landmarks.json");
  ASSERT_EQ(L["openings"].size(), 2u) << L.dump();
  const json& in = L["openings"][0];
  const json& out = L["openings"][1];
  EXPECT_EQ(in["name"], "cap_aorta");
  EXPECT_EQ(in["kind"], "inlet");
  EXPECT_EQ(out["name"], "cap_aorta_2");
  EXPECT_EQ(out["kind"], "outlet");
  EXPECT_NEAR(in["area_mm2"].get<double>(), 100 * ngon(kR0), 1e-4 * 100 * ngon(kR0));
  EXPECT_NEAR(out["area_mm2"].get<double>(), 100 * ngon(kR1), 1e-4 * 100 * ngon(kR1));
  EXPECT_NEAR(v3(in["normal"]).z(), -1.0, 1e-9);
  EXPECT_NEAR(v3(out["normal"]).z(), 1.0, 1e-9);
  EXPECT_NEAR(v3(out["centre"]).z(), 10 * kH, 1e-4);
  // The cap triangles are the model's own: 48 per cap, tagged.
  TriMesh lumen = vsph::seg::read_surface(d / "out" / "structures" / "lumen.vtp");
  const auto& oid = lumen.cell_data.at("opening_id");
  EXPECT_EQ(std::count(oid.begin(), oid.end(), 0), kN);
  EXPECT_EQ(std::count(oid.begin(), oid.end(), 1), kN);
  // The inlet named in the case instead of the largest cap.
  json kase = sv_case(d / "demo.vtp", "cm");
  kase["inputs"]["inlet_face"] = "cap_aorta_2";
  r = run_segment(kase, d);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(read_json(d / "out" / "landmarks.json")["openings"][1]["kind"], "inlet");
}

TEST(SimVascularModel, WithoutMdlTheCaseListsCapIds) {
  fs::path d = tmp_dir("sv_ids");
  vsph::seg::write_vtp(sv_model(), d / "model.vtp");
  auto r = run_segment(sv_case(d / "model.vtp", "cm"), d);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("are not named: put the SimVascular .mdl beside it (model.mdl) or list "
                       "the cap face ids in inputs.cap_ids"),
            std::string::npos)
      << r.err;
  json kase = sv_case(d / "model.vtp", "cm");
  kase["inputs"]["cap_ids"] = {2, 3};
  r = run_segment(kase, d);
  ASSERT_EQ(r.rc, 0) << r.err;
  json L = read_json(d / "out" / "landmarks.json");
  ASSERT_EQ(L["openings"].size(), 2u);
  EXPECT_EQ(L["openings"][0]["name"], "cap_2");
  EXPECT_EQ(L["openings"][0]["kind"], "inlet");
  EXPECT_EQ(L["openings"][1]["name"], "cap_3");
  // The same file as a cap_surface of itself: only the listed ids are caps (before, the wall
  // was taken for one).
  kase["inputs"]["cap_surface"] = (d / "model.vtp").string();
  kase["inputs"]["cap_array"] = "ModelFaceID";
  r = run_segment(kase, d);
  ASSERT_EQ(r.rc, 0) << r.err;
  L = read_json(d / "out" / "landmarks.json");
  ASSERT_EQ(L["openings"].size(), 2u);
  EXPECT_NEAR(L["openings"][0]["area_mm2"].get<double>(), 100 * ngon(kR0), 1e-3 * 100 * ngon(kR0));
}

TEST(SimVascularModel, CmModelDeclaredAsMmNamesTheUnit) {
  fs::path d = tmp_dir("sv_unit");
  vsph::seg::write_vtp(sv_model(), d / "demo.vtp");
  write_mdl(d / "demo.mdl");
  auto r = run_segment(sv_case(d / "demo.vtp", "mm"), d);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("looks like cm declared as 'mm'"), std::string::npos) << r.err;
  r = run_segment(sv_case(d / "demo.vtp", "m"), d);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("looks like cm declared as 'm'"), std::string::npos) << r.err;
}

// An .mdl that misses a face of the model, or types a face as neither wall nor cap.
TEST(SimVascularModel, BadMdlIsNamed) {
  fs::path d = tmp_dir("sv_bad_mdl");
  vsph::seg::write_vtp(sv_model(), d / "demo.vtp");
  std::ofstream(d / "demo.mdl") << "<faces>\n<face id=\"1\" name=\"wall_aorta\" type=\"wall\"/>\n"
                                   "<face id=\"2\" name=\"cap_aorta\" type=\"cap\"/>\n</faces>\n";
  auto r = run_segment(sv_case(d / "demo.vtp", "cm"), d);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("demo.mdl: face id 3 of"), std::string::npos) << r.err;
  std::ofstream(d / "demo.mdl") << "<face id=\"1\" name=\"wall_aorta\" type=\"wall\"/>\n"
                                   "<face id=\"2\" name=\"cap_aorta\" type=\"cap\"/>\n"
                                   "<face id=\"3\" name=\"outflow\" type=\"inflow\"/>\n";
  r = run_segment(sv_case(d / "demo.vtp", "cm"), d);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("face 'outflow' (id 3) is neither a wall nor a cap"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(d / "out" / "landmarks.json"));
}
