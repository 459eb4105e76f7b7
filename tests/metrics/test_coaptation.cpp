// Coaptation of two synthetic sheets with known contact region and gap.
#include <gtest/gtest.h>

#include <cmath>

#include "valvesph/core/check.hpp"
#include "valvesph/core/particles.hpp"
#include "valvesph/metrics/coaptation.hpp"

using namespace vsph::metrics;

namespace {

// Two vertical sheets (normal y), pitch s, x = i s (i < N), z = -k s (k < M), free edge k = 0.
// Sheet 0 at y = 0; sheet 1 touches it (y = s) for i <= Ic and stands off by g (y = s + g)
// beyond. Contact for i <= Ic and k <= Kc on both.
struct Sheets {
  double s = 0.5e-3, g = 2e-3;
  int N = 41, M = 11, Ic = 24, Kc = 5;
  LeafletSnapshot snap() const {
    LeafletSnapshot q;
    for (int lf = 0; lf < 2; ++lf)
      for (int i = 0; i < N; ++i)
        for (int k = 0; k < M; ++k) {
          double y = lf == 0 ? 0.0 : (i <= Ic ? s : s + g);
          q.x.emplace_back(i * s, y, -k * s);
          q.leaflet.push_back(lf);
          q.region.push_back(0);
          q.flags.push_back(k == 0 ? vsph::kFlagFreeEdge : 0);
          q.layer.push_back(0);
          q.volume.push_back(s * s * s);
          q.contact.push_back(i <= Ic && k <= Kc);
        }
    q.x_ref = q.x;
    return q;
  }
};

}  // namespace

TEST(Coaptation, TwoSheetsKnownOverlapAndGap) {
  Sheets sh;
  CoaptationParams p{sh.s, 0.25e-3, sh.s};  // coapted only where the edge particle touches
  const Vec3 axis = Vec3::UnitZ(), centre(10e-3, -100e-3, 0);
  CoaptationResult r = coaptation(sh.snap(), axis, centre, p);
  const double s = sh.s, g = sh.g;
  // Contact area: (Ic + 1)(Kc + 1) particles of sheet 0, s^2 of mid-surface each.
  EXPECT_NEAR(r.contact_area, 25 * 6 * s * s, 1e-15);
  // Height: centres span Kc s, plus one particle size.
  EXPECT_NEAR(r.height, 6 * s, 1e-15);
  // Sheet 0: 24 coapted segments, one mixed, 15 open; sheet 1 the same with the mixed
  // segment of length sqrt(s^2 + g^2) (its step out to the gap).
  const double mixed1 = std::hypot(s, g);
  EXPECT_NEAR(r.coapted_length, 0.5 * ((24 + 0.5) * s + 24 * s + 0.5 * mixed1), 1e-12);
  EXPECT_NEAR(r.uncoapted_length, 0.5 * ((15 + 0.5) * s + 15 * s + 0.5 * mixed1), 1e-12);
  EXPECT_NEAR(r.uncoapted_per_leaflet[0], 15.5 * s, 1e-12);
  EXPECT_NEAR(r.uncoapted_per_leaflet[1], 15 * s + 0.5 * mixed1, 1e-12);
  // Largest gap: sheet 1's open edge is s + g from sheet 0, less the touching distance s.
  EXPECT_NEAR(r.max_gap, g, 1e-12);
  EXPECT_EQ(r.free_edge_count, 82u);
}

TEST(Coaptation, FullyCoaptedAndNoFreeEdge) {
  Sheets sh;
  sh.Ic = 40;  // touching everywhere
  sh.g = 0;
  CoaptationResult r =
      coaptation(sh.snap(), Vec3::UnitZ(), Vec3(10e-3, -100e-3, 0), {sh.s, 0.25e-3, sh.s});
  EXPECT_NEAR(r.uncoapted_length, 0.0, 1e-15);
  EXPECT_NEAR(r.coapted_length, 40 * sh.s, 1e-12);
  EXPECT_EQ(r.max_gap, 0.0);
  LeafletSnapshot q = sh.snap();
  for (int& f : q.flags) f = 0;
  EXPECT_THROW(coaptation(q, Vec3::UnitZ(), Vec3::Zero(), {sh.s, 1e-3, sh.s}), vsph::Error);
}
