// Bad inputs: one line on stderr naming the file and the problem, nonzero exit, no output.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>

#include "../shared_data.hpp"
#include "seg_test_util.hpp"
#include "tiny_images.hpp"
#include "valvesph/phantom/phantoms.hpp"

using namespace segtest;

namespace {

// Runs the case and checks the failure contract; returns the message.
std::string expect_failure(const json& kase, const std::string& name,
                           const std::string& must_contain, const std::string& shell_prefix = "") {
  fs::path d = tmp_dir(name);
  auto r = run_segment(kase, d, shell_prefix);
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
    fs::path img = d / "rod.mha";
    tiny::write(img,
                tiny::mha_header("ElementSpacing = " + std::string(sp) + "\n") + tiny::block());
    expect_failure(aorta_case({{"label_map", img.string()}}), std::string("spacing_") + sp[0],
                   img.string());
  }
}

// Label maps ITK would read wrongly without a word (short data as zeros, bad spacing as 1 mm),
// abort on (a NaN sform) or allocate gigabytes for (a few bytes claiming 800^3 voxels).
TEST(SegmentBadInput, LabelMapHeadersItkWouldRepair) {
  fs::path d = tmp_dir("header_src");
  const std::string v = tiny::block(), nii = tiny::nifti({}, v);
  // The good file reads; each copy below spoils one thing of it.
  tiny::write(d / "good.nii", nii);
  auto r = run_segment(aorta_case({{"label_map", (d / "good.nii").string()}}), tmp_dir("good"));
  ASSERT_EQ(r.rc, 0) << r.err;
  tiny::write(d / "cut.nii", nii.substr(0, nii.size() - 100));
  tiny::write(d / "short.nii.gz", tiny::gzip(nii.substr(0, nii.size() - 100)));
  tiny::Nifti bad;
  bad.pixdim[0] = 0;
  tiny::write(d / "pixdim0.nii", tiny::nifti(bad, v));
  bad.pixdim[0] = std::nanf("");
  tiny::write(d / "pixdim_nan.nii", tiny::nifti(bad, v));
  bad.pixdim[0] = 0.5f;
  bad.srow = std::array<float, 12>{std::nanf(""), 0, 0, 0, 0, 0.6f, 0, 0, 0, 0, 2.0f, 0};
  tiny::write(d / "sform_nan.nii", tiny::nifti(bad, v));
  tiny::write(d / "cut.mha", tiny::mha_header("ElementSpacing = 0.5 0.6 2\n") + v.substr(50));
  for (auto [file, want] : {std::pair{"cut.nii", "voxel data is cut short"},
                            {"short.nii.gz", "voxel data is cut short"},
                            {"pixdim0.nii", "pixdim[1] is 0"},
                            {"pixdim_nan.nii", "pixdim[1] is nan"},
                            {"sform_nan.nii", "srow_x[0] is nan"},
                            {"cut.mha", "voxel data is cut short"}}) {
    const std::string e =
        expect_failure(aorta_case({{"label_map", (d / file).string()}}), file, want);
    EXPECT_NE(e.find((d / file).string()), std::string::npos) << e;
  }
  // A few bytes claiming 800^3 voxels: refused before anything is allocated, for memory
  // under a 2 GB address-space limit, else for the data it lacks.
  tiny::Nifti big;
  big.dims = {800, 800, 800};
  tiny::write(d / "big.nii.gz", tiny::gzip(tiny::nifti(big, "")));
  const json kase = aorta_case({{"label_map", (d / "big.nii.gz").string()}});
  std::string e = expect_failure(kase, "big_limited",
                                 "needs about 4.6 GB of memory (800 x 800 x "
                                 "800 values), more than the",
                                 "ulimit -v 2000000; ");
  EXPECT_NE(e.find((d / "big.nii.gz").string()), std::string::npos) << e;
  e = expect_failure(kase, "big", (d / "big.nii.gz").string());
  EXPECT_TRUE(e.find("of memory") != std::string::npos ||
              e.find("the decompressed data holds 0") != std::string::npos)
      << e;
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
  VALVESPH_NEED_SHARED(stl);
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

// A leaflet label a fifth off its mid-surface (an island of anterior label, far from the
// valve, holding 30 % of the anterior's voxels): the stage stops with the number; with
// segmentation.mitral_quality warn it goes on and the manifest summary holds the number.
TEST(SegmentBadInput, NoisyLeafletLabelStopsUnlessWarned) {
  auto ph = vsph::phantom::make_mitral(vsph::phantom::mitral_schema()->load(json::object(), "p"));
  auto& v = ph.volume;
  int kmin = v.size.z();  // lowest slab with any label
  for (size_t q = 0; q < v.labels.size(); ++q)
    if (v.labels[q]) kmin = std::min<int>(kmin, static_cast<int>(q / (v.size.x() * v.size.y())));
  const size_t want = static_cast<size_t>(0.3 * v.count(2));
  size_t added = 0;
  for (int k = 0; k + 4 < kmin && added < want; ++k)  // 2 mm clear of any label
    for (int j = 0; j < v.size.y() && added < want; ++j)
      for (int i = 0; i < v.size.x() && added < want; ++i, ++added) v.labels[v.index(i, j, k)] = 2;
  ASSERT_EQ(added, want) << "the phantom's grid has no room below the valve";
  fs::path d = tmp_dir("noisy_src");
  vsph::phantom::write_nifti(v, d / "valve.nii.gz");
  json kase = mitral_case(d / "valve.nii.gz");
  expect_failure(kase, "noisy", "anterior leaflet mid-surface: 0.2");
  kase["segmentation"] = {{"mitral_quality", "warn"}};
  fs::path w = tmp_dir("noisy_warn");
  auto r = run_segment(kase, w);
  ASSERT_EQ(r.rc, 0) << r.err;
  const double unused =
      read_json(w / "out" /
                "manifest.json")["summary"]["mid_surface_quality"]["anterior"]["unused_fraction"]
          .get<double>();
  EXPECT_NEAR(unused, 0.3 / 1.3, 0.02);
}
