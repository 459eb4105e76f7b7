// Areas on a plane: a disc, the open strip between two projected sheets, volume beyond the
// plane, and the least-squares annulus plane.
#include <gtest/gtest.h>

#include <cmath>

#include "valvesph/metrics/orifice.hpp"

using namespace vsph::metrics;
using Vec2 = Eigen::Vector2d;

namespace {

// Mean half-width of the union of discs of radius r centred every s along a line:
// (1/s) int_{-s/2}^{s/2} sqrt(r^2 - x^2) dx (closed form of the circular segment integral).
double mean_half_width(double r, double s) {
  double a = s / 2;
  return (a * std::sqrt(r * r - a * a) + r * r * std::asin(a / r)) / s;
}

std::vector<Vec2> rectangle(double x0, double x1, double y0, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

}  // namespace

TEST(Orifice, DiscArea) {
  PlaneFrame f = PlaneFrame::make(Vec3(0.01, 0, 0), Vec3(1, 1, 0));
  PlaneRaster d = PlaneRaster::disc(f, 12e-3, 0.05e-3);
  EXPECT_NEAR(d.interior_area(), M_PI * 144e-6, 0.002 * M_PI * 144e-6);
  EXPECT_NEAR(d.open_area({}, 1e-3), d.interior_area(), 0.0);
}

TEST(Orifice, GapBetweenTwoSheets) {
  // Sheets in the plane z = 0 at pitch s, rows y <= 0 and y >= D, inside x in [0, Lx].
  const double s = 0.5e-3, D = 3e-3, Lx = 20e-3, r = 0.71 * s;
  std::vector<Vec3> pts;
  for (int i = 0; i * s <= Lx + 1e-12; ++i)
    for (int j = 0; j <= 20; ++j) {
      pts.emplace_back(i * s, -j * s, 0);
      pts.emplace_back(i * s, D + j * s, 0);
    }
  PlaneFrame f = PlaneFrame::make(Vec3::Zero(), Vec3::UnitZ());
  PlaneRaster raster(f, rectangle(0, Lx, -5e-3, D + 5e-3), s / 10);
  double expected = Lx * (D - 2 * mean_half_width(r, s));
  EXPECT_NEAR(raster.open_area(pts, r), expected, 0.02 * expected);
}

TEST(Orifice, VolumeBeyondPlane) {
  // A flat sheet 2 mm on the -normal side over a 10 x 6 mm ring: volume = 10 * 6 * 2 mm^3.
  const double s = 0.5e-3;
  std::vector<Vec3> pts;
  for (int i = -4; i <= 24; ++i)
    for (int j = -4; j <= 16; ++j) pts.emplace_back(i * s, j * s, -2e-3);
  PlaneFrame f = PlaneFrame::make(Vec3::Zero(), Vec3::UnitZ());
  PlaneRaster raster(f, rectangle(0, 10e-3, 0, 6e-3), s / 5);
  EXPECT_NEAR(raster.volume_beyond(pts, 0.71 * s), 120e-9, 0.01 * 120e-9);
  // Points on the +normal side add nothing.
  for (Vec3& p : pts) p.z() = -p.z();
  EXPECT_EQ(raster.volume_beyond(pts, 0.71 * s), 0.0);
}

TEST(Orifice, FittedAnnulusPlane) {
  Vec3 n = Vec3(0.2, -0.3, 1).normalized();
  PlaneFrame truth = PlaneFrame::make(Vec3(1e-3, 2e-3, 3e-3), n);
  std::vector<Vec3> ring;
  for (int k = 0; k < 90; ++k) {
    double a = 2 * M_PI * k / 90;
    ring.push_back(truth.origin + 15e-3 * (std::cos(a) * truth.e1 + 0.8 * std::sin(a) * truth.e2));
  }
  PlaneFrame f = fit_plane(ring, -n);
  EXPECT_NEAR(f.normal.dot(-n), 1.0, 1e-12);  // oriented as asked
  EXPECT_NEAR((f.origin - truth.origin).norm(), 0.0, 1e-12);
  PlaneRaster e(f, ordered_ring(f, ring), 0.05e-3);
  EXPECT_NEAR(e.interior_area(), M_PI * 15e-3 * 12e-3, 0.005 * M_PI * 180e-6);  // ellipse
}
