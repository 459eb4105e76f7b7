// Label maps in the formats ITK reads besides NIfTI, written by hand here: MetaImage (.mha),
// NRRD (.nrrd, in LPS and in RAS space) and a two-layer 3D Slicer segmentation (.seg.nrrd,
// segments told apart by the Segment<N>_Name / _LabelValue / _Layer header keys). All hold the
// same cylinder of lumen (radius 8 mm along the third axis, leaving the image at both ends)
// on an anisotropic grid, so each must give the same lumen and openings.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "seg_test_util.hpp"
#include "tiny_images.hpp"
#include "valvesph/segmentation/label_grid.hpp"
#include "valvesph/segmentation/mesh.hpp"

using namespace segtest;
using Eigen::Vector3d;

namespace {

const int kNx = 24, kNy = 24, kNz = 40;
const Vector3d kSpacing(0.8, 0.9, 1.1), kOrigin(-10, 5, 20);  // mm, LPS
const double kRadius = 8;                                     // mm
const Vector3d kAxis = kOrigin + kSpacing.cwiseProduct(Vector3d(11.5, 11.5, 0));

size_t at(int i, int j, int k) { return i + kNx * (j + static_cast<size_t>(kNy) * k); }
bool in_cylinder(int i, int j) {
  return std::hypot((i - 11.5) * kSpacing.x(), (j - 11.5) * kSpacing.y()) <= kRadius;
}

// The label map's lumen volume counted here, independently of the stage: lumen voxels x voxel
// volume.
double voxel_volume() {
  size_t n = 0;
  for (int j = 0; j < kNy; ++j)
    for (int i = 0; i < kNx; ++i) n += in_cylinder(i, j);
  return static_cast<double>(n) * kNz * kSpacing.prod();
}

// Layer 0 of the segmentation: the lumen (5) and a block of thrombus (7) off it; layer 1: a
// calcification (1) overlapping the lumen's side.
std::vector<uint8_t> layer(int which, uint8_t lumen_value) {
  std::vector<uint8_t> v(static_cast<size_t>(kNx) * kNy * kNz, 0);
  for (int k = 0; k < kNz; ++k)
    for (int j = 0; j < kNy; ++j)
      for (int i = 0; i < kNx; ++i) {
        if (which == 0 && in_cylinder(i, j)) v[at(i, j, k)] = lumen_value;
        if (which == 0 && lumen_value == 5 && i < 2 && j < 2) v[at(i, j, k)] = 7;
        if (which == 1 && in_cylinder(i, j) && i < 7 && k > 10 && k < 20) v[at(i, j, k)] = 1;
      }
  return v;
}

std::string gzip(const std::vector<uint8_t>& data) {
  return tiny::gzip(std::string(data.begin(), data.end()));
}

void write_mha(const fs::path& p) {
  std::ofstream f(p, std::ios::binary);
  f << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
    << "TransformMatrix = 1 0 0 0 1 0 0 0 1\nOffset = " << kOrigin.transpose()
    << "\nAnatomicalOrientation = RAI\nElementSpacing = " << kSpacing.transpose()
    << "\nDimSize = " << kNx << " " << kNy << " " << kNz
    << "\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n";
  const auto v = layer(0, 1);
  f.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size()));
}

// Plain NRRD, gzip: in LPS space, or the same grid described in RAS (x and y negated).
void write_nrrd(const fs::path& p, bool ras) {
  const double s = ras ? -1 : 1;
  std::ofstream f(p, std::ios::binary);
  f << "NRRD0004\ntype: unsigned char\ndimension: 3\nspace: "
    << (ras ? "right-anterior-superior" : "left-posterior-superior") << "\nsizes: " << kNx << " "
    << kNy << " " << kNz << "\nspace directions: (" << s * kSpacing.x() << ",0,0) (0,"
    << s * kSpacing.y() << ",0) (0,0," << kSpacing.z() << ")\nkinds: domain domain domain\n"
    << "endian: little\nencoding: gzip\nspace origin: (" << s * kOrigin.x() << ","
    << s * kOrigin.y() << "," << kOrigin.z() << ")\n\n"
    << gzip(layer(0, 1));
}

// Two-layer segmentation as 3D Slicer writes it: a list axis of layers first.
void write_seg_nrrd(const fs::path& p) {
  const auto l0 = layer(0, 5), l1 = layer(1, 0);
  std::vector<uint8_t> both(2 * l0.size());
  for (size_t i = 0; i < l0.size(); ++i) both[2 * i] = l0[i], both[2 * i + 1] = l1[i];
  std::ofstream f(p, std::ios::binary);
  f << "NRRD0004\ntype: unsigned char\ndimension: 4\nspace: left-posterior-superior\nsizes: 2 "
    << kNx << " " << kNy << " " << kNz << "\nspace directions: none (" << kSpacing.x()
    << ",0,0) (0," << kSpacing.y() << ",0) (0,0," << kSpacing.z() << ")\n"
    << "kinds: list domain domain domain\nendian: little\nencoding: gzip\nspace origin: ("
    << kOrigin.x() << "," << kOrigin.y() << "," << kOrigin.z() << ")\n"
    << "Segment0_ID:=Segment_1\nSegment0_Name:=Aorta\nSegment0_LabelValue:=5\n"
    << "Segment0_Layer:=0\nSegment1_ID:=Segment_2\nSegment1_Name:=Calcification\n"
    << "Segment1_LabelValue:=1\nSegment1_Layer:=1\nSegment2_ID:=Segment_3\n"
    << "Segment2_Name:=Thrombus\nSegment2_LabelValue:=7\nSegment2_Layer:=0\n\n"
    << gzip(both);
}

json cylinder_case(const fs::path& map) {
  return {{"id", "cyl"}, {"scenario", "aortic_fsi"}, {"inputs", {{"label_map", map.string()}}}};
}

}  // namespace

TEST(LabelFormats, SegNrrdLayersAndSegmentsAreRead) {
  fs::path d = tmp_dir("seg_nrrd_read");
  write_seg_nrrd(d / "aorta.seg.nrrd");
  auto g = vsph::seg::read_label_map(d / "aorta.seg.nrrd");
  EXPECT_EQ(g.size, Eigen::Vector3i(kNx, kNy, kNz));
  EXPECT_LT((g.spacing - kSpacing).norm(), 1e-12);
  EXPECT_LT((g.origin - kOrigin).norm(), 1e-12);
  ASSERT_EQ(g.more_layers.size(), 1u);
  ASSERT_EQ(g.segments.size(), 3u);
  EXPECT_EQ(g.segments[1].name, "Calcification");
  EXPECT_EQ(g.segments[1].layer, 1);
  EXPECT_EQ(g.segments[2].value, 7);
  const auto l0 = layer(0, 5), l1 = layer(1, 0);
  size_t same = 0;
  for (size_t i = 0; i < l0.size(); ++i)
    same += g.labels[i] == l0[i] && g.more_layers[0][i] == l1[i];
  EXPECT_EQ(same, l0.size());
  // Selecting the lumen by name: its voxels only, the calcification layer above it ignored.
  auto sel = vsph::seg::select_segments(g, {{"Aorta", 1}}, {"inputs.segments.lumen"});
  EXPECT_EQ(sel.count_label(1), static_cast<size_t>(std::count(l0.begin(), l0.end(), 5)));
  EXPECT_EQ(sel.count_label(7), 0u);
  EXPECT_TRUE(sel.more_layers.empty());

  // RAS NRRD: ITK turns it into the same LPS grid.
  write_nrrd(d / "ras.nrrd", true);
  auto r = vsph::seg::read_label_map(d / "ras.nrrd");
  EXPECT_LT((r.world(Eigen::Vector3d(3, 4, 5)) - g.world(Eigen::Vector3d(3, 4, 5))).norm(), 1e-9);
  EXPECT_TRUE(r.segments.empty());
}

// The stage on each format: the same openings (at the cylinder's ends) and lumen volume, that
// volume against the label map's own voxel count.
TEST(LabelFormats, AllFormatsGiveTheSameLumen) {
  fs::path d = tmp_dir("formats");
  write_mha(d / "a.mha");
  write_nrrd(d / "a.nrrd", false);
  write_nrrd(d / "ras.nrrd", true);
  write_seg_nrrd(d / "a.seg.nrrd");
  json ref;
  for (const char* name : {"a.mha", "a.nrrd", "ras.nrrd", "a.seg.nrrd"}) {
    json kase = cylinder_case(d / name);
    if (std::string(name) == "a.seg.nrrd") kase["inputs"]["segments"] = {{"lumen", "Aorta"}};
    fs::path run = d / (std::string("run_") + name);
    fs::create_directories(run);
    auto r = run_segment(kase, run);
    ASSERT_EQ(r.rc, 0) << name << ": " << r.err;
    json L = read_json(run / "out" / "landmarks.json");
    json M = read_json(run / "out" / "measurements.json");
    ASSERT_EQ(L["openings"].size(), 2u) << name;
    for (const auto& o : L["openings"]) {
      const Vector3d c(o["centre"][0], o["centre"][1], o["centre"][2]);
      // Axis position within half a voxel; the ends half a voxel beyond the end voxels.
      EXPECT_LT(std::hypot(c.x() - kAxis.x(), c.y() - kAxis.y()), 0.5 * kSpacing.x()) << name;
      const double z_end = std::min(std::abs(c.z() - (kOrigin.z() - 0.55)),
                                    std::abs(c.z() - (kOrigin.z() + 39 * 1.1 + 0.55)));
      EXPECT_LT(z_end, 1e-9) << name;
    }
    const double vol = M["lumen_volume"]["value"];
    std::printf("%s: lumen_volume %.1f mm3, voxel count %.1f mm3 (%+.2f %%)\n", name, vol,
                voxel_volume(), 100 * (vol / voxel_volume() - 1));
    // Against the voxel count of the label map (independent of the stage): 2 %, as for the
    // aorta phantom (test_segment_stage.cpp), the smoothed surface moving a fraction of a voxel
    // inwards on the curved wall; measured -0.54 % on 2026-12-22.
    EXPECT_NEAR(vol / voxel_volume(), 1.0, 0.02) << name;
    if (ref.is_null()) {
      ref = M;
      // The smoothed voxel surface against the cylinder: within one voxel layer (0.9 mm).
      const double length = kNz * kSpacing.z();
      EXPECT_NEAR(vol, M_PI * kRadius * kRadius * length, 2 * M_PI * kRadius * length * 0.9);
    } else {
      EXPECT_NEAR(vol, ref["lumen_volume"]["value"].get<double>(), 1e-6 * vol) << name;
    }
  }
}

// Named segments that the file lacks, or a file without segments: one-line errors.
TEST(LabelFormats, MissingSegmentNamesAreRejected) {
  fs::path d = tmp_dir("seg_bad");
  write_seg_nrrd(d / "a.seg.nrrd");
  write_mha(d / "a.mha");
  json kase = cylinder_case(d / "a.seg.nrrd");
  kase["inputs"]["segments"] = {{"lumen", "Heart"}};
  auto r = run_segment(kase, d);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("segment 'Heart' (inputs.segments.lumen) is not in the file"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("Aorta, Calcification, Thrombus"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(d / "out"));
  kase = cylinder_case(d / "a.mha");
  kase["inputs"]["segments"] = {{"lumen", "Aorta"}};
  r = run_segment(kase, d);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("names no segments"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "out"));
}

// Caps on a label-map lumen (closed at the image border): the openings are the caps' own
// centre and area, at the ends of the cylinder.
TEST(LabelFormats, CapsOnALabelMapLumen) {
  fs::path d = tmp_dir("formats_caps");
  write_mha(d / "a.mha");
  const double z0 = kOrigin.z() - 0.55, z1 = kOrigin.z() + 39 * 1.1 + 0.55;
  for (auto [name, z] : {std::pair{"low.stl", z0}, std::pair{"high.stl", z1}}) {
    vsph::seg::TriMesh disc = disc_mesh(z, kRadius, 64, 2);
    for (auto& p : disc.points) p += Vector3d(kAxis.x(), kAxis.y(), 0);
    write_stl(disc, d / name);
  }
  json kase = cylinder_case(d / "a.mha");
  kase["inputs"]["caps"] = {{{"name", "proximal"}, {"kind", "inlet"}, {"file", "low.stl"}},
                            {{"name", "distal"}, {"file", "high.stl"}}};
  auto r = run_segment(kase, d);
  ASSERT_EQ(r.rc, 0) << r.err;
  json L = read_json(d / "out" / "landmarks.json");
  ASSERT_EQ(L["openings"].size(), 2u);
  const double area = 32 * kRadius * kRadius * std::sin(2 * M_PI / 64);  // 64-gon
  for (const auto& o : L["openings"]) {
    const bool low = o["name"] == "proximal";
    EXPECT_NEAR(o["area_mm2"].get<double>(), area, 1e-5 * area) << o["name"];
    EXPECT_NEAR(o["centre"][2].get<double>(), low ? z0 : z1, 1e-5) << o["name"];
    EXPECT_NEAR(o["normal"][2].get<double>(), low ? -1.0 : 1.0, 1e-9) << o["name"];
  }
  EXPECT_EQ(L["openings"][0]["kind"], "inlet");
}
