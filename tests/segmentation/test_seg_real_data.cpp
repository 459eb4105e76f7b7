// Checks against the shared real data (skipped with a message when ../shared is absent).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numeric>

#include "valvesph/segmentation/aorta.hpp"
#include "valvesph/segmentation/papillary.hpp"
#include "valvesph/segmentation/vtk_io.hpp"

using namespace vsph;
using namespace vsph::seg;
namespace fs = std::filesystem;

namespace {
fs::path shared(const std::string& rel) { return fs::path(VALVESPH_SHARED_DIR) / "data" / rel; }
#define NEED(path)                                                                   \
  if (!fs::exists(path)) GTEST_SKIP() << "shared data absent: " << (path).string()
double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); }
}  // namespace

// The MR angiography aorta: our surface of the thresholded level-set label against vmtk's own
// surface of the level set. Tolerances from the issue: mean distance < 0.5 mm (about half the
// 0.88 mm in-plane voxel), enclosed volume within 3 %.
TEST(SegRealData, MraAortaLabelSurfaceMatchesVmtk) {
  NEED(shared("aorta/aorta-label-from-levelset.mha"));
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
