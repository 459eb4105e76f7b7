// The example cases on the shared real data, run through valvesph-segment.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "../shared_data.hpp"
#include "seg_test_util.hpp"
#include "valvesph/core/centreline.hpp"
#include "valvesph/core/particles.hpp"
#include "valvesph/segmentation/label_grid.hpp"
#include "valvesph/segmentation/mesh.hpp"
#include "valvesph/segmentation/vtk_io.hpp"

using namespace segtest;
using Eigen::Vector3d;

namespace {
Vector3d v3(const json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }
double value(const json& m, const std::string& k) { return m.at(k).at("value").get<double>(); }

// The annulus measured from the label map alone (label 1 voxels), not by the stage: principal
// axes of the voxel centres (the normal the least-variance one), the mean voxel position in
// 2-degree azimuth bins about their centroid as a closed polygon.
struct Ring {
  double long_axis = 0, short_axis = 0, area = 0, perimeter = 0, height = 0;
};
Ring annulus_ring(const vsph::seg::LabelGrid& g) {
  std::vector<Vector3d> p;
  for (size_t q = 0; q < g.count(); ++q)
    if (g.labels[q] == 1) p.push_back(g.world(q));
  Vector3d c = Vector3d::Zero();
  for (const auto& x : p) c += x;
  c /= static_cast<double>(p.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& x : p) cov += (x - c) * (x - c).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Vector3d n = es.eigenvectors().col(0), e1 = es.eigenvectors().col(2), e2 = n.cross(e1);
  const int nb = 180;
  std::vector<Vector3d> sum(nb, Vector3d::Zero());
  std::vector<int> cnt(nb, 0);
  for (const auto& x : p) {
    const double a = std::atan2((x - c).dot(e2), (x - c).dot(e1));
    const int b = std::min(nb - 1, static_cast<int>((a + M_PI) / (2 * M_PI) * nb));
    sum[b] += x - c, ++cnt[b];
  }
  std::vector<Vector3d> poly;
  for (int b = 0; b < nb; ++b)
    if (cnt[b]) poly.push_back(sum[b] / cnt[b]);
  Ring r;
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300, h0 = 1e300, h1 = -1e300;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vector3d &a = poly[i], &b = poly[(i + 1) % poly.size()];
    r.area += 0.5 * (a.dot(e1) * b.dot(e2) - b.dot(e1) * a.dot(e2));
    r.perimeter += (b - a).norm();
    u0 = std::min(u0, a.dot(e1)), u1 = std::max(u1, a.dot(e1));
    v0 = std::min(v0, a.dot(e2)), v1 = std::max(v1, a.dot(e2));
    h0 = std::min(h0, a.dot(n)), h1 = std::max(h1, a.dot(n));
  }
  r.area = std::abs(r.area), r.long_axis = u1 - u0, r.short_axis = v1 - v0, r.height = h1 - h0;
  return r;
}

// The example case with its shared-data path made absolute (tests may run from anywhere).
json example(const std::string& name, const std::string& key, const std::string& rel) {
  json c = read_json(fs::path(VALVESPH_SOURCE_DIR) / "examples" / name / "case.json");
  c["inputs"][key] = shared(rel).string();
  return c;
}
}  // namespace

// 3D-TEE valve 008, segmented closed: the annulus measurements against the same annulus
// measured here from the label map alone (below), plausible values (annulus diameters 20-60 mm,
// annular height 3-15 mm, leaflet areas 3-20 cm^2: wide sanity ranges only; 008's annulus,
// AP 45 mm by CW 49 mm and 18 cm^2, is larger than a normal adult's, so a normal range would
// not hold), mid-surfaces inside their labels, two commissures, six scallops with area.
TEST(SegmentRealCases, Mitral008PlausibleMeasurements) {
  VALVESPH_NEED_SHARED(shared("mitral/mv_3dtee_008_gt.nii.gz"));
  fs::path d = tmp_dir("m008");
  auto r = run_segment(example("mitral_008", "label_map", "mitral/mv_3dtee_008_gt.nii.gz"), d);
  ASSERT_EQ(r.rc, 0) << r.err;
  json M = read_json(d / "out" / "measurements.json");
  for (auto& [k, v] : M.items())
    std::cout << "  008 " << k << " = " << v["value"] << " " << v["unit"].get<std::string>()
              << "\n";
  for (const char* k : {"annulus_ap_diameter", "annulus_commissural_width"}) {
    EXPECT_GT(value(M, k), 20.0) << k;
    EXPECT_LT(value(M, k), 60.0) << k;
  }
  EXPECT_GT(value(M, "annular_height"), 3.0);
  EXPECT_LT(value(M, "annular_height"), 15.0);
  for (const char* k : {"anterior_leaflet_area", "posterior_leaflet_area"}) {
    EXPECT_GT(value(M, k), 300.0) << k;
    EXPECT_LT(value(M, k), 2000.0) << k;
  }
  for (const char* s : {"A1", "A2", "A3", "P1", "P2", "P3"})
    EXPECT_GT(value(M, std::string("scallop_") + s + "_area"), 10.0) << s;
  json L = read_json(d / "out" / "landmarks.json");
  EXPECT_EQ(L["phase"], "closed");
  Vector3d al = v3(L["commissures"]["anterolateral"]), pm = v3(L["commissures"]["posteromedial"]);
  EXPECT_GT((al - pm).norm(), 20.0);
  // Mid-surface nodes inside their own label (annulus nodes excepted: they sit on label 1).
  auto g = vsph::seg::read_label_map(shared("mitral/mv_3dtee_008_gt.nii.gz"));
  const Ring ring = annulus_ring(g);
  std::cout << "  008 independent ring (voxel " << g.spacing.transpose() << " mm): long axis "
            << ring.long_axis << " mm, short axis " << ring.short_axis << " mm, area 2d "
            << ring.area << " mm2, perimeter " << ring.perimeter << " mm, height " << ring.height
            << " mm\n";
  // Against the independent ring (voxel v = 0.5 mm): the projected areas are the same quantity,
  // within perimeter x v / 2 (2.2 %; measured 0.01 %); the heights each end within v: 2 v
  // (measured 0.17 mm). Tracked bounds where the definitions differ: the stage's circumference
  // follows its smoothed curve, the bin polygon of the 3-5 voxel thick ring zigzags (measured
  // -1.3 %, bound 2 %); AP and CW are chords (horn to facing point, commissure to commissure),
  // the ring's principal extents are not (measured -3.5 % and -1.9 %, bound 5 %). 2026-12-22.
  const double v = g.spacing.maxCoeff();
  EXPECT_NEAR(value(M, "annulus_area_2d"), ring.area, ring.perimeter * v / 2);
  EXPECT_NEAR(value(M, "annular_height"), ring.height, 2 * v);
  EXPECT_NEAR(value(M, "annulus_circumference") / ring.perimeter, 1.0, 0.02);
  EXPECT_NEAR(value(M, "annulus_ap_diameter") / ring.short_axis, 1.0, 0.05);
  EXPECT_NEAR(value(M, "annulus_commissural_width") / ring.long_axis, 1.0, 0.05);
  for (auto [file, label] :
       {std::pair{"anterior_leaflet.vtp", 2}, std::pair{"posterior_leaflet.vtp", 3}}) {
    vsph::seg::TriMesh m = vsph::seg::read_surface(d / "out" / "structures" / file);
    size_t in = 0, n = 0;
    for (const auto& p : m.points) {
      int l = g.label_at(p);
      if (l == 1) continue;
      in += l == label;
      ++n;
    }
    std::cout << "  008 " << file << ": " << 100.0 * in / n
              << " % of mid-surface nodes inside label " << label << "\n";
    EXPECT_GT(double(in) / n, 0.85)
        << file;  // labels are 3-5 voxels thick; smoothing may graze the edge
    std::set<int> regions(m.cell_data["region"].begin(), m.cell_data["region"].end());
    EXPECT_EQ(regions.size(), 3u) << file;
  }
}

// The 5-outlet arch (STL in cm): 6 openings read from the case, normals out of the lumen,
// enclosed volume equal to a ray-parity voxel count of the same surface at 0.25 mm (error of
// the count ~ area * h / 10 here, well under 1 %; tolerance 1 %).
TEST(SegmentRealCases, AorticArchOpeningsAndVolume) {
  VALVESPH_NEED_SHARED(shared("aorta/aortic_arch_5outlets_cm.stl"));
  fs::path d = tmp_dir("arch");
  auto r = run_segment(example("aortic_arch", "surface", "aorta/aortic_arch_5outlets_cm.stl"), d);
  ASSERT_EQ(r.rc, 0) << r.err;
  json L = read_json(d / "out" / "landmarks.json");
  ASSERT_EQ(L["openings"].size(), 6u);
  vsph::seg::TriMesh lumen = vsph::seg::read_surface(d / "out" / "structures" / "lumen.vtp");
  ASSERT_TRUE(vsph::seg::is_closed(lumen));
  vsph::seg::InsideTest inside(lumen);
  for (const auto& o : L["openings"]) {
    Vector3d c = v3(o["centre"]), n = v3(o["normal"]);
    EXPECT_NEAR(n.norm(), 1.0, 1e-9);
    EXPECT_TRUE(inside.inside(c - 2.0 * n)) << o["name"];
    EXPECT_FALSE(inside.inside(c + 2.0 * n)) << o["name"];
    EXPECT_GT(o["diameter_mm"].get<double>(), 3.0);
  }
  const double v = vsph::seg::signed_volume(lumen), vv = vsph::seg::voxelised_volume(lumen, 0.25);
  std::cout << "  arch volume: divergence theorem " << v << " mm3, voxel count " << vv << " mm3\n";
  EXPECT_NEAR(v / vv, 1.0, 0.01);
  json M = read_json(d / "out" / "measurements.json");
  // lumen_volume against the input STL read here (cm -> mm), not the stage's own surface: the
  // input is closed and the stage keeps it, so float round-off (1e-6); and against the voxel
  // count of the input at 0.25 mm (1 %, as above). Measured equal to 7 digits on 2026-12-22.
  vsph::seg::TriMesh input = vsph::seg::read_surface(shared("aorta/aortic_arch_5outlets_cm.stl"));
  for (auto& p : input.points) p *= 10.0;
  ASSERT_TRUE(vsph::seg::is_closed(input));
  const double v_in = vsph::seg::signed_volume(input);
  std::cout << "  arch input STL volume " << v_in << " mm3; lumen_volume "
            << value(M, "lumen_volume") << " mm3\n";
  EXPECT_NEAR(value(M, "lumen_volume"), v_in, 1e-6 * v_in);
  EXPECT_NEAR(value(M, "lumen_volume") / vsph::seg::voxelised_volume(input, 0.25), 1.0, 0.01);

  // Regions: the arch runs from the ascending aorta (+y) to the descending aorta (-y), so the
  // branches in proximal-to-distal order have decreasing y at their outlets; every triangle is
  // tagged, each branch region holds its cap and a wall of its own.
  ASSERT_TRUE(L.contains("region_openings"));
  EXPECT_EQ(L["region_openings"]["descending"], "descending");
  std::vector<double> y;
  for (const auto& b : L["region_openings"]["branches"])
    for (const auto& o : L["openings"])
      if (o["name"] == b) y.push_back(v3(o["centre"]).y());
  ASSERT_EQ(y.size(), 4u);
  EXPECT_TRUE(std::is_sorted(y.rbegin(), y.rend()));
  std::map<int, double> area, branch_cap;
  const auto &region = lumen.cell_data.at("region"), &oid = lumen.cell_data.at("opening_id");
  for (size_t t = 0; t < lumen.tris.size(); ++t) {
    area[region[t]] += vsph::seg::triangle_area(lumen, t);
    if (oid[t] >= 0 && region[t] >= vsph::kRegionBranch1 && region[t] <= vsph::kRegionBranch3)
      branch_cap[region[t]] += vsph::seg::triangle_area(lumen, t);
  }
  for (auto [tag, a] : area)
    std::cout << "  arch region " << vsph::region_name(tag) << ": " << a << " mm2\n";
  EXPECT_EQ(area.count(vsph::kRegionNone), 0u);
  for (int tag : {vsph::kRegionAscending, vsph::kRegionArch, vsph::kRegionDescending})
    EXPECT_GT(area[tag], 500.0) << vsph::region_name(tag);
  for (int tag : {vsph::kRegionBranch1, vsph::kRegionBranch2, vsph::kRegionBranch3})
    EXPECT_GT(area[tag], 3 * branch_cap[tag]) << vsph::region_name(tag);
}

// The shared arch's centreline (inlet to descending aorta): the default metrics planes' arc
// lengths (lvot 8, vena contracta 20, ascending 35 mm) land in the ascending aorta: each
// point inside the lumen, its cross-section ring at least 5 mm from the point everywhere
// (the disc does not graze the wall), and at least 95 % of the ring's nearest wall triangles
// tagged ascending. The inlet's straight axis, which the planes followed before, leaves the
// lumen there (the root bends early): at 35 mm it is outside it (printed with its distance).
TEST(SegmentRealCases, AorticArchCentrelinePlanesLandInTheAscendingAorta) {
  VALVESPH_NEED_SHARED(shared("aorta/aortic_arch_5outlets_cm.stl"));
  fs::path d = tmp_dir("arch_centreline");
  auto r = run_segment(example("aortic_arch", "surface", "aorta/aortic_arch_5outlets_cm.stl"), d);
  ASSERT_EQ(r.rc, 0) << r.err;
  const json L = read_json(d / "out" / "landmarks.json");
  ASSERT_EQ(L["centreline"]["to"], "descending");
  const auto rows = vsph::read_centreline_csv(d / "out" / "centreline.csv");
  vsph::seg::TriMesh lumen = vsph::seg::read_surface(d / "out" / "structures" / "lumen.vtp");
  vsph::seg::InsideTest inside(lumen);
  const auto& region = lumen.cell_data.at("region");
  std::vector<Vector3d> centroid(lumen.tris.size());
  for (size_t t = 0; t < lumen.tris.size(); ++t)
    centroid[t] = (lumen.points[lumen.tris[t][0]] + lumen.points[lumen.tris[t][1]] +
                   lumen.points[lumen.tris[t][2]]) /
                  3.0;
  const json& inlet = L["openings"][0];
  ASSERT_EQ(inlet["name"], "inlet");
  std::cout << "  arch centreline " << rows.back().s_mm << " mm, inlet to descending\n";
  for (double s : {8.0, 20.0, 35.0}) {
    size_t i = 0;
    while (rows[i + 1].s_mm < s) ++i;
    const auto& q = rows[i];
    EXPECT_TRUE(inside.inside(q.point)) << "s = " << s;
    EXPECT_GT(q.section_min_radius_mm, 5.0) << "s = " << s;
    size_t asc = 0, n = 0;
    for (const auto& loop : vsph::seg::plane_section(lumen, q.point, q.tangent))
      for (const Vector3d& p : loop.points) {
        if ((p - q.point).norm() > q.section_max_radius_mm + 1e-6) continue;  // another loop
        size_t best = 0;
        for (size_t t = 1; t < centroid.size(); ++t)
          if ((centroid[t] - p).squaredNorm() < (centroid[best] - p).squaredNorm()) best = t;
        ++n, asc += region[best] == vsph::kRegionAscending;
      }
    const Vector3d axis = v3(inlet["centre"]) - s * v3(inlet["normal"]);
    std::cout << "  s = " << s << " mm: centreline point " << q.point.transpose() << ", section "
              << q.section_area_mm2 << " mm2, radii " << q.section_min_radius_mm << "-"
              << q.section_max_radius_mm << " mm, " << asc << "/" << n
              << " ring points ascending; inlet-axis point " << (q.point - axis).norm()
              << " mm away, " << (inside.inside(axis) ? "inside" : "outside") << " the lumen\n";
    ASSERT_GT(n, 20u);
    EXPECT_GE(asc, 0.95 * n) << "s = " << s;
    if (s == 35.0) EXPECT_FALSE(inside.inside(axis));
  }
}

// The arch's caps written by a first run (its flat end patches, tagged from the declared
// planes) fed back as one multi-region cap file in the case's unit (cm): each cap-derived
// opening is its patch's centroid and area (float32 round trip), and against the
// section-derived one (a cross-section 2 mm inside) its centre lies within 2 mm (the probe
// depth) and its area 0.75-1.05 times (the arch's branch ends narrow: measured 0.79-0.98).
TEST(SegmentRealCases, AorticArchOpeningsFromItsCaps) {
  VALVESPH_NEED_SHARED(shared("aorta/aortic_arch_5outlets_cm.stl"));
  fs::path d = tmp_dir("arch_caps");
  json kase = example("aortic_arch", "surface", "aorta/aortic_arch_5outlets_cm.stl");
  auto r = run_segment(kase, d);
  ASSERT_EQ(r.rc, 0) << r.err;
  json L = read_json(d / "out" / "landmarks.json");
  vsph::seg::TriMesh caps = vsph::seg::read_surface(d / "out" / "structures" / "caps.vtp");
  std::set<int> ids(caps.cell_data["opening_id"].begin(), caps.cell_data["opening_id"].end());
  ASSERT_EQ(ids.size(), 6u);
  // Each tagged end patch: area and area-weighted centroid (mm).
  std::map<int, std::pair<double, Vector3d>> patch;
  for (size_t t = 0; t < caps.tris.size(); ++t) {
    const auto& f = caps.tris[t];
    const double a = vsph::seg::triangle_area(caps, t);
    auto& [area, c] =
        patch.try_emplace(caps.cell_data["opening_id"][t], 0.0, Vector3d::Zero()).first->second;
    area += a;
    c += a * (caps.points[f[0]] + caps.points[f[1]] + caps.points[f[2]]) / 3.0;
  }
  for (auto& p : caps.points) p /= 10.0;  // mm -> cm, the case's unit
  fs::path d2 = tmp_dir("arch_caps_2");
  vsph::seg::write_vtp(caps, d2 / "caps_cm.vtp");
  kase["inputs"].erase("openings");
  kase["inputs"]["cap_surface"] = (d2 / "caps_cm.vtp").string();
  kase["inputs"]["cap_array"] = "opening_id";
  r = run_segment(kase, d2);
  ASSERT_EQ(r.rc, 0) << r.err;
  json L2 = read_json(d2 / "out" / "landmarks.json");
  ASSERT_EQ(L2["openings"].size(), 6u);
  for (const auto& o : L["openings"]) {
    const json* best = nullptr;
    for (const auto& c : L2["openings"])
      if (!best || (v3(c["centre"]) - v3(o["centre"])).norm() <
                       (v3((*best)["centre"]) - v3(o["centre"])).norm())
        best = &c;
    const json& c = *best;
    const double dc = (v3(c["centre"]) - v3(o["centre"])).norm();
    const double a_sec = o["area_mm2"], a_cap = c["area_mm2"];
    std::cout << "  arch " << o["name"] << " -> cap " << c["name"] << ": centres " << dc
              << " mm apart, area section " << a_sec << " cap " << a_cap << " mm2, normals dot "
              << v3(c["normal"]).dot(v3(o["normal"])) << "\n";
    EXPECT_LT(dc, 2.0) << o["name"];
    EXPECT_GT(a_cap / a_sec, 0.75) << o["name"];
    EXPECT_LT(a_cap / a_sec, 1.05) << o["name"];
    // The first run's ids are the declared openings' order.
    const int id = static_cast<int>(&o - &L["openings"][0]);
    const auto& [area, sum] = patch.at(id);
    EXPECT_NEAR(a_cap, area, 1e-6 * area) << o["name"];
    EXPECT_LT((v3(c["centre"]) - sum / area).norm(), 1e-4) << o["name"];
    EXPECT_GT(v3(c["normal"]).dot(v3(o["normal"])), 0.95) << o["name"];
  }
}
