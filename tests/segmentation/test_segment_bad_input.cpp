// Bad inputs: one line on stderr naming the file and the problem, nonzero exit, no output.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>

#include "seg_test_util.hpp"
#include "valvesph/phantom/phantoms.hpp"

using namespace segtest;

namespace {

// Runs the case and checks the failure contract; returns the message.
std::string expect_failure(const json& kase, const std::string& name,
                           const std::string& must_contain) {
  fs::path d = tmp_dir(name);
  auto r = run_segment(kase, d);
  EXPECT_NE(r.rc, 0) << name;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << name << ": " << r.err;
  EXPECT_NE(r.err.find(must_contain), std::string::npos) << name << ": " << r.err;
  EXPECT_FALSE(fs::exists(d / "out")) << name;
  return r.err;
}

json mitral_case(const fs::path& map, json labels = json::object()) {
  return {{"id", "bad"},
          {"scenario", "mitral_structural"},
          {"inputs", {{"label_map", map.string()}, {"labels", labels}, {"phase", "open"}}}};
}

json aorta_case(const json& inputs) {
  return {{"id", "bad"}, {"scenario", "aortic_fsi"}, {"inputs", inputs}};
}

// A 16^3 MetaImage with a block of label 1 and the given spacing text.
fs::path write_mha(const fs::path& dir, const std::string& spacing) {
  fs::path p = dir / "block.mha";
  std::ofstream f(p, std::ios::binary);
  f << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
    << "ElementSpacing = " << spacing << "\nDimSize = 16 16 16\nElementType = MET_UCHAR\n"
    << "ElementDataFile = LOCAL\n";
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 16; ++i)
        f.put(i > 3 && i < 12 && j > 3 && j < 12 && k > 3 && k < 12 ? 1 : 0);
  return p;
}

fs::path mitral_phantom_file(const fs::path& dir) {
  return vsph::phantom::write_phantom(
      "mitral", vsph::phantom::mitral_schema()->load(json::object(), "p"), dir);
}

}  // namespace

TEST(SegmentBadInput, MissingFile) {
  expect_failure(mitral_case("/nonexistent/valve.nii.gz"), "missing", "/nonexistent/valve.nii.gz");
}

TEST(SegmentBadInput, UnreadableFile) {
  fs::path d = tmp_dir("garbage_src");
  std::ofstream(d / "valve.nii.gz") << "this is not an image";
  expect_failure(mitral_case(d / "valve.nii.gz"), "garbage", "valve.nii.gz");
}

TEST(SegmentBadInput, TruncatedNiftiGz) {
  fs::path d = tmp_dir("trunc_src");
  fs::path img = mitral_phantom_file(d);
  fs::resize_file(img, fs::file_size(img) / 2);
  std::string e = expect_failure(mitral_case(img), "truncated", "truncated");
  EXPECT_NE(e.find(img.string()), std::string::npos) << e;
}

TEST(SegmentBadInput, DeclaredLabelAbsent) {
  fs::path d = tmp_dir("label_src");
  fs::path img = mitral_phantom_file(d);
  std::string e =
      expect_failure(mitral_case(img, {{"anterior_leaflet", 9}}), "label_absent", "label 9");
  EXPECT_NE(e.find(img.string()), std::string::npos) << e;
  expect_failure(aorta_case({{"label_map", img.string()}, {"labels", {{"lumen", 7}}}}),
                 "lumen_absent", "label 7");
}

TEST(SegmentBadInput, ZeroAndNanSpacing) {
  for (const char* sp : {"0 1 1", "nan 1 1"}) {
    fs::path d = tmp_dir(std::string("spacing_src_") + sp[0]);
    fs::path img = write_mha(d, sp);
    expect_failure(aorta_case({{"label_map", img.string()}}), std::string("spacing_") + sp[0],
                   img.string());
  }
}

TEST(SegmentBadInput, OpenSurfaceThatShouldBeClosed) {
  fs::path d = tmp_dir("open_src");
  fs::path stl = d / "open_tube.stl";
  std::ofstream f(stl);
  f << "solid tube\n";
  const int n = 24;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 10; ++k) {
      auto P = [&](int a, int z) {
        double t = 2 * M_PI * (a % n) / n;
        return std::to_string(10 * std::cos(t)) + " " + std::to_string(10 * std::sin(t)) + " " +
               std::to_string(10.0 * z);
      };
      for (auto tri : {std::array<std::string, 3>{P(i, k), P(i + 1, k), P(i + 1, k + 1)},
                       std::array<std::string, 3>{P(i, k), P(i + 1, k + 1), P(i, k + 1)}})
        f << "facet normal 0 0 0\nouter loop\nvertex " << tri[0] << "\nvertex " << tri[1]
          << "\nvertex " << tri[2] << "\nendloop\nendfacet\n";
    }
  f << "endsolid tube\n";
  f.close();
  expect_failure(aorta_case({{"surface", stl.string()}, {"unit", "mm"}}), "open_surface",
                 "not closed");
}

TEST(SegmentBadInput, ImplausibleSizeForDeclaredUnit) {
  fs::path stl = shared("aorta/aortic_arch_5outlets_cm.stl");
  if (!fs::exists(stl)) GTEST_SKIP() << "shared data absent";
  for (const char* unit : {"mm", "m"}) {
    std::string e = expect_failure(aorta_case({{"surface", stl.string()}, {"unit", unit}}),
                                   std::string("unit_") + unit, "implausible");
    // The stage names the file by its normalised path (the shared folder may be "../shared").
    EXPECT_NE(e.find(stl.lexically_normal().string()), std::string::npos) << e;
  }
}

TEST(SegmentBadInput, InputsGiveExactlyOneSource) {
  expect_failure(aorta_case(json::object()), "no_input",
                 "exactly one of phantom, label_map, surface");
  expect_failure({{"id", "bad"},
                  {"scenario", "mitral_structural"},
                  {"inputs", {{"phantom", "mitral"}, {"unknown_key", 1}}}},
                 "unknown_key", "unknown_key");
}
