#include "valvesph/segmentation/papillary.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "valvesph/core/check.hpp"

namespace vsph::seg {

// Rule (documented defaults, Sakai et al. 1999, J Thorac Cardiovasc Surg 118:636, annulus to
// papillary tip ~23-27 mm; tips beneath the commissures, inside the annulus, displaced
// posteriorly): tip = C + depth * axis + f * a * (cos(alpha) c_i + sin(alpha) p_i).
std::array<Vector3d, 2> estimate_papillary_tips(const PlaneFrame& f, const Vector3d& al,
                                                const Vector3d& pm, const Vector3d& posterior_dir,
                                                const PapillaryRule& rule) {
  auto inplane = [&](const Vector3d& v) { return Vector3d(v - v.dot(f.normal) * f.normal); };
  const double alpha = rule.angle_deg * std::numbers::pi / 180.0;
  const double a = 0.5 * inplane(al - pm).norm();
  const Vector3d post = inplane(posterior_dir).normalized();
  std::array<Vector3d, 2> tips;
  int i = 0;
  for (const Vector3d* c : {&al, &pm}) {
    Vector3d ci = inplane(*c - f.centre).normalized();
    Vector3d pi = inplane(post - post.dot(ci) * ci).normalized();
    tips[i++] = f.centre + rule.depth_mm * f.normal +
                rule.radius_fraction * a * (std::cos(alpha) * ci + std::sin(alpha) * pi);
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
  const std::string f = path.string();
  std::ifstream in(path);
  VSPH_CHECK(in, f << ": landmark file does not exist or cannot be read");
  std::vector<Vector3d> pts;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ss(line);
    double x, y, z;
    if (!(ss >> x >> y >> z)) {
      VSPH_CHECK(lineno == 1, f << ":" << lineno << ": expected three numbers x,y,z in mm");
      continue;  // header
    }
    VSPH_CHECK(std::isfinite(x) && std::isfinite(y) && std::isfinite(z),
               f << ":" << lineno << ": non-finite coordinate");
    pts.emplace_back(x, y, z);
  }
  VSPH_CHECK(!pts.empty(), f << ": no points");
  return pts;
}

}  // namespace vsph::seg
