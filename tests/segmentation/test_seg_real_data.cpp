// Checks against the shared real data (skipped with a message when ../shared is absent).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <numeric>

#include "../shared_data.hpp"
#include "valvesph/segmentation/aorta.hpp"
#include "valvesph/segmentation/papillary.hpp"
#include "valvesph/segmentation/vtk_io.hpp"

using namespace vsph;
using namespace vsph::seg;
namespace fs = std::filesystem;

namespace {
fs::path shared(const std::string& rel) { return fs::path(VALVESPH_SHARED_DIR) / "data" / rel; }
double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}
}  // namespace

// The MR angiography aorta: our surface of the thresholded level-set label against vmtk's own
// surface of the level set. Tolerances from the issue: mean distance < 0.5 mm (about half the
// 0.88 mm in-plane voxel), enclosed volume within 3 %.
TEST(SegRealData, MraAortaLabelSurfaceMatchesVmtk) {
  VALVESPH_NEED_SHARED(shared("aorta/aorta-label-from-levelset.mha"));
  LabelGrid g = read_label_map(shared("aorta/aorta-label-from-levelset.mha"));
  TriMesh ours = label_surface(g, 1, SurfaceOptions{});
  ASSERT_TRUE(is_closed(ours));
  TriMesh vmtk = read_surface(shared("aorta/aorta-surface.vtp"));
  for (auto& p : vmtk.points) p.x() = -p.x(), p.y() = -p.y();  // RAS -> LPS
  const double d_ours = mean(distances_to_mesh(vmtk, ours.points));
  const double d_vmtk = mean(distances_to_mesh(ours, vmtk.points));
  const double v_ours = signed_volume(ours), v_vmtk = std::abs(signed_volume(vmtk));
  std::cout << "MRA aorta: mean distance ours->vmtk " << d_ours << " mm, vmtk->ours " << d_vmtk
            << " mm; volume ours " << v_ours << " mm3, vmtk " << v_vmtk << " mm3 ("
            << 100 * (v_ours / v_vmtk - 1) << " %)\n";
  EXPECT_LT(d_ours, 0.5);
  EXPECT_LT(d_vmtk, 0.5);
  EXPECT_NEAR(v_ours / v_vmtk, 1.0, 0.03);
}

// The papillary-tip rule checked on the second patient (annulus ring + real tip points). The
// commissures and axis come from the ring alone; the ring's two long-axis ends and the two
// clusters of real tip points come unlabelled, so the pairing is fixed by anatomy's handedness:
// in a right-handed patient frame (LPS, RAS; the phantom: axis -z to the ventricle, posterior
// +y, anterolateral commissure at +x) the anterolateral side is where
// ((x - centre) x posterior) . axis < 0. The real tips must fall on opposite sides, and the rule
// is scored per named muscle, not on the better of the two pairings (that picked the same pairing
// here: it only hid that the assignment was not checked). Physical bound 15 mm, about half the
// annulus-tip distance (the rule is a population average, papillary.cpp). This patient's tips
// (23.5 and 24.4 mm below the plane, azimuth +-121 degrees from anterior) are 23.8 / 24.9 mm from
// the 4-hour points, as Sakai's cleft distances, but 32 / 34 mm from the 2-hour points (Sakai's
// trigone distance 23.5 +- 4 mm). Tracked bounds: measured 14.1 and 12.5 mm on 2026-12-22, plus
// 0.5 mm, so a worse rule or a swapped pairing (measured: see the printout) fails.
TEST(SegRealData, PapillaryRuleOnSecondPatient) {
  VALVESPH_NEED_SHARED(shared("mitral/mitral_normal_1_annulus_mm.csv"));
  auto ring = read_points_csv(shared("mitral/mitral_normal_1_annulus_mm.csv"));
  auto real = cluster_two(read_points_csv(shared("mitral/mitral_normal_1_papillary_mm.csv")));
  AnnulusOnlyLandmarks L = annulus_only_landmarks(ring);
  // The axis found from the saddle must point to the ventricle, where the real tips are.
  EXPECT_GT(L.axis_frame.height(real[0]), 10.0);
  EXPECT_GT(L.axis_frame.height(real[1]), 10.0);
  auto side = [&](const Vector3d& x) {
    return (x - L.axis_frame.centre).cross(L.posterior_dir).dot(L.axis_frame.normal);
  };
  Vector3d al = L.commissure_a, pm = L.commissure_b;
  if (side(al) > 0) std::swap(al, pm);
  ASSERT_LT(side(al), 0.0);
  ASSERT_GT(side(pm), 0.0);
  ASSERT_LT(side(real[0]) * side(real[1]), 0.0) << "both real tips on one side of the axis";
  const Vector3d real_al = side(real[0]) < 0 ? real[0] : real[1];
  const Vector3d real_pm = side(real[0]) < 0 ? real[1] : real[0];
  auto est = estimate_papillary_tips(L.axis_frame, ring, al, pm, L.posterior_dir, PapillaryRule{});
  const double e_al = (est[0] - real_al).norm(), e_pm = (est[1] - real_pm).norm();
  std::cout << "papillary rule, second patient: anterolateral tip error " << e_al
            << " mm, posteromedial " << e_pm
            << " mm (swapped pairing: " << (est[0] - real_pm).norm() << " and "
            << (est[1] - real_al).norm() << " mm); real tips " << L.axis_frame.height(real_al)
            << " and " << L.axis_frame.height(real_pm) << " mm below the annulus plane\n";
  EXPECT_LT(std::max(e_al, e_pm), 15.0);  // physical bound
  EXPECT_LT(e_al, 14.6);                  // tracked bounds
  EXPECT_LT(e_pm, 13.0);
}
