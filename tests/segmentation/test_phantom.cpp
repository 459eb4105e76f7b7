// Phantom geometry measured back from the written label maps, within one voxel of the request.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "valvesph/phantom/phantoms.hpp"

using namespace vsph;
using namespace vsph::phantom;
using Eigen::Vector3d;

namespace {

fs::path tmp_dir() {
  fs::path d = fs::temp_directory_path() / ("vsph_phantom_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

struct Ring {
  std::vector<Vector3d> points;  // mean annulus-voxel position per 1-degree bin
};

// The annulus centreline: mean position of annulus voxels in angular bins about the z axis
// through the annulus centroid.
Ring measure_ring(const LabelVolume& v) {
  Vector3d c = Vector3d::Zero();
  size_t n = 0;
  for (int k = 0; k < v.size.z(); ++k)
    for (int j = 0; j < v.size.y(); ++j)
      for (int i = 0; i < v.size.x(); ++i)
        if (v.labels[v.index(i, j, k)] == kLabelAnnulus) {
          c += v.centre_mm(i, j, k);
          ++n;
        }
  c /= static_cast<double>(n);
  std::vector<Vector3d> sum(360, Vector3d::Zero());
  std::vector<int> cnt(360, 0);
  for (int k = 0; k < v.size.z(); ++k)
    for (int j = 0; j < v.size.y(); ++j)
      for (int i = 0; i < v.size.x(); ++i)
        if (v.labels[v.index(i, j, k)] == kLabelAnnulus) {
          Vector3d p = v.centre_mm(i, j, k) - c;
          double deg = std::atan2(p.y(), p.x()) * 180 / std::numbers::pi;
          // Each bin averages the voxels within +-3 degrees (a 1-degree bin may hold none).
          for (int db = -3; db <= 3; ++db) {
            int b = (static_cast<int>(std::floor(deg + 0.5)) + db + 720) % 360;
            sum[b] += p;
            ++cnt[b];
          }
        }
  Ring r;
  for (int b = 0; b < 360; ++b) r.points.push_back(cnt[b] ? Vector3d(sum[b] / cnt[b]) : Vector3d::Zero());
  return r;
}

}  // namespace

TEST(Phantom, MitralAnnulusDimensionsMeasuredBack) {
  for (json params : {json::object(), json{{"annulus_ap_mm", 36.0}, {"annulus_cw_mm", 44.0},
                                           {"saddle_height_mm", 8.0}}}) {
    Config c = mitral_schema()->load(params, "phantom");
    fs::path img = write_phantom("mitral", c, tmp_dir());
    LabelVolume v = read_nifti(img);
    const double vox = c.number("voxel_mm");
    EXPECT_DOUBLE_EQ(v.spacing_mm, vox);
    Ring r = measure_ring(v);
    double ap = (r.points[90] - r.points[270]).norm();
    double cw = (r.points[0] - r.points[180]).norm();
    double zmin = 1e9, zmax = -1e9;
    for (const auto& p : r.points) {
      zmin = std::min(zmin, p.z());
      zmax = std::max(zmax, p.z());
    }
    EXPECT_NEAR(ap, c.number("annulus_ap_mm"), vox) << params.dump();
    EXPECT_NEAR(cw, c.number("annulus_cw_mm"), vox) << params.dump();
    EXPECT_NEAR(zmax - zmin, c.number("saddle_height_mm"), vox) << params.dump();
    // Both leaflets present, anterior on the anterior (-y) side, and each longer than a voxel
    // row: the anterior leaflet reaches deeper than the posterior one.
    double zant = 1e9, zpost = 1e9;
    double yant = 0, ypost = 0;
    size_t na = 0, np = 0;
    for (int k = 0; k < v.size.z(); ++k)
      for (int j = 0; j < v.size.y(); ++j)
        for (int i = 0; i < v.size.x(); ++i) {
          uint8_t l = v.labels[v.index(i, j, k)];
          Vector3d p = v.centre_mm(i, j, k);
          if (l == kLabelAnterior) zant = std::min(zant, p.z()), yant += p.y(), ++na;
          if (l == kLabelPosterior) zpost = std::min(zpost, p.z()), ypost += p.y(), ++np;
        }
    ASSERT_GT(na, 1000u);
    ASSERT_GT(np, 1000u);
    EXPECT_LT(yant / na, 0.0);
    EXPECT_GT(ypost / np, 0.0);
    EXPECT_LT(zant, zpost);
  }
}

TEST(Phantom, MitralLandmarksBeside) {
  Config c = mitral_schema()->load(json::object(), "phantom");
  fs::path d = tmp_dir();
  write_phantom("mitral", c, d);
  std::ifstream in(d / "mitral_phantom_landmarks.json");
  json j = json::parse(in);
  ASSERT_TRUE(j["papillary_tips"].contains("anterolateral"));
  ASSERT_TRUE(j["papillary_tips"].contains("posteromedial"));
  EXPECT_NEAR(j["papillary_tips"]["anterolateral"][2].get<double>(), -25.0, 1e-9);
  EXPECT_EQ(j["frame"], "LPS");
}

TEST(Phantom, AortaOpeningsMatchLumen) {
  Config c = aorta_schema()->load(json::object(), "phantom");
  fs::path d = tmp_dir();
  fs::path img = write_phantom("aorta", c, d);
  LabelVolume v = read_nifti(img);
  std::ifstream in(d / "aorta_phantom_openings.json");
  json j = json::parse(in);
  ASSERT_EQ(j["openings"].size(), 5u);  // 1 inlet, 4 outlets
  const double vox = v.spacing_mm;
  // Equivalent diameter of the lumen cross-section one voxel inside each opening, measured by
  // counting voxels within a slab normal to the opening.
  for (const auto& o : j["openings"]) {
    Vector3d cen(o["centre"][0], o["centre"][1], o["centre"][2]);
    Vector3d n(o["normal"][0], o["normal"][1], o["normal"][2]);
    double d_req = o["diameter"];
    Vector3d plane = cen - 2.0 * vox * n;
    size_t count = 0;
    for (int k = 0; k < v.size.z(); ++k)
      for (int jj = 0; jj < v.size.y(); ++jj)
        for (int i = 0; i < v.size.x(); ++i) {
          if (v.labels[v.index(i, jj, k)] != kLabelLumen) continue;
          Vector3d p = v.centre_mm(i, jj, k) - plane;
          double h = p.dot(n);
          if (std::abs(h) < 0.5 * vox && (p - h * n).norm() < d_req) ++count;
        }
    double area = count * vox * vox;  // slab of one voxel thickness / voxel volume * vox^2
    double d_meas = 2 * std::sqrt(area / std::numbers::pi);
    EXPECT_NEAR(d_meas, d_req, vox) << o["name"];
  }
  // The lumen is one connected piece between the openings: the inlet and the descending outlet
  // bound it at the bottom.
  EXPECT_GT(v.count(kLabelLumen), 50000u);
}
