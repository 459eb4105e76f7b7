#include "valvesph/segmentation/papillary.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "valvesph/core/check.hpp"
#include "valvesph/core/csv.hpp"

namespace vsph::seg {

// Rule from Sakai et al. 1999 (J Thorac Cardiovasc Surg 118:636, 57 normal hearts): the
// anterolateral tip is 23.5 +- 3.7 mm from the left trigone (10 o'clock in the surgeon's view)
// and 23.2 +- 3.6 mm from the P1-P2 cleft (8 o'clock); the posteromedial tip 23.5 +- 4.0 mm
// from the right trigone (2 o'clock) and 23.5 +- 3.9 mm from the P2-P3 cleft (4 o'clock).
// A point equidistant (D) from annulus points A and B lies on a circle about their midpoint M
// of radius sqrt(D^2 - |AB|^2 / 4) in their bisector plane; the tip is its deepest point.
std::array<Vector3d, 2> estimate_papillary_tips(const PlaneFrame& f,
                                                const std::vector<Vector3d>& annulus,
                                                const Vector3d& al, const Vector3d& pm,
                                                const Vector3d& posterior_dir,
                                                const PapillaryRule& rule) {
  VSPH_CHECK(annulus.size() >= 12,
             "papillary rule: the annulus has only " << annulus.size() << " points");
  auto inplane = [&](const Vector3d& v) { return Vector3d(v - v.dot(f.normal) * f.normal); };
  const Vector3d ant = -inplane(posterior_dir).normalized();
  // Annulus point whose azimuth about the axis is nearest direction u.
  auto at_azimuth = [&](const Vector3d& u) {
    const Vector3d* best = &annulus[0];
    double c_best = -2;
    for (const auto& p : annulus)
      if (double c = inplane(p - f.centre).normalized().dot(u); c > c_best) c_best = c, best = &p;
    return *best;
  };
  std::array<Vector3d, 2> tips;
  int i = 0;
  for (const Vector3d* c : {&al, &pm}) {
    Vector3d side = inplane(*c - f.centre);
    side = (side - side.dot(ant) * ant).normalized();
    const double h60 = std::numbers::pi / 3;  // 2 clock hours
    const Vector3d a = at_azimuth(std::cos(h60) * ant + std::sin(h60) * side);
    const Vector3d b = at_azimuth(std::cos(2 * h60) * ant + std::sin(2 * h60) * side);
    const Vector3d u = (b - a).normalized(), m = 0.5 * (a + b);
    const Vector3d down = (f.normal - f.normal.dot(u) * u).normalized();
    const double half = 0.5 * (b - a).norm();
    VSPH_CHECK(rule.annulus_distance_mm > half, "papillary rule: annulus_distance_mm "
                                                    << rule.annulus_distance_mm
                                                    << " is shorter than half the distance " << half
                                                    << " mm between its annulus points");
    tips[i++] =
        m + std::sqrt(rule.annulus_distance_mm * rule.annulus_distance_mm - half * half) * down;
  }
  return tips;
}

AnnulusOnlyLandmarks annulus_only_landmarks(const std::vector<Vector3d>& ring) {
  PlaneFrame f = fit_plane(ring);  // e1 is the long in-plane axis
  ClosedCurve c = fit_closed_curve(ring, f, 6);
  Polyline s = c.sample(360);
  // Commissures: ring points farthest along +e1 and -e1.
  int ia = 0, ib = 0;
  for (int i = 0; i < 360; ++i) {
    if ((s.points[i] - f.centre).dot(f.e1) > (s.points[ia] - f.centre).dot(f.e1)) ia = i;
    if ((s.points[i] - f.centre).dot(f.e1) < (s.points[ib] - f.centre).dot(f.e1)) ib = i;
  }
  AnnulusOnlyLandmarks L;
  L.commissure_a = s.points[ia];
  L.commissure_b = s.points[ib];
  // Saddle: commissures lie on the ventricular side of the plane.
  double hc = f.height(L.commissure_a) + f.height(L.commissure_b);
  L.axis_frame = hc >= 0 ? f : f.flipped();
  // Posterior: the side of the commissural line holding the larger part of the ring's area.
  const Vector3d n = L.axis_frame.normal;
  Vector3d cl = (L.commissure_a - L.commissure_b).normalized();
  Vector3d side = n.cross(cl).normalized();
  Vector3d mid = 0.5 * (L.commissure_a + L.commissure_b);
  double area_pos = 0, area_neg = 0;
  for (int i = 0; i < 360; ++i) {
    const Vector3d &p = s.points[i], &q = s.points[(i + 1) % 360];
    double a = 0.5 * std::abs((p - f.centre).cross(q - f.centre).dot(n));
    ((0.5 * (p + q) - mid).dot(side) > 0 ? area_pos : area_neg) += a;
  }
  L.posterior_dir = area_pos >= area_neg ? side : Vector3d(-side);
  return L;
}

std::array<Vector3d, 2> cluster_two(const std::vector<Vector3d>& pts) {
  VSPH_CHECK(pts.size() >= 2, "papillary landmarks: need at least 2 points, got " << pts.size());
  size_t a = 0, b = 1;
  double best = -1;
  for (size_t i = 0; i < pts.size(); ++i)
    for (size_t j = i + 1; j < pts.size(); ++j)
      if ((pts[i] - pts[j]).squaredNorm() > best)
        best = (pts[i] - pts[j]).squaredNorm(), a = i, b = j;
  std::array<Vector3d, 2> m{pts[a], pts[b]};
  for (int it = 0; it < 20; ++it) {
    std::array<Vector3d, 2> s{Vector3d::Zero(), Vector3d::Zero()};
    std::array<int, 2> n{0, 0};
    for (const auto& p : pts) {
      int k = (p - m[0]).squaredNorm() <= (p - m[1]).squaredNorm() ? 0 : 1;
      s[k] += p;
      ++n[k];
    }
    for (int k = 0; k < 2; ++k)
      if (n[k]) m[k] = s[k] / n[k];
  }
  return m;
}

std::vector<Vector3d> read_points_csv(const std::filesystem::path& path) {
  std::vector<Vector3d> pts;
  for (const NumberRow& r : read_number_csv(path, 3, "x,y,z in mm"))
    pts.emplace_back(r.values[0], r.values[1], r.values[2]);
  VSPH_CHECK(!pts.empty(), path.string() << ": no points");
  return pts;
}

}  // namespace vsph::seg
