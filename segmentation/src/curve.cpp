#include "valvesph/segmentation/curve.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "valvesph/core/check.hpp"

namespace vsph::seg {

double PlaneFrame::azimuth(const Vector3d& p) const {
  Vector3d d = p - centre;
  double a = std::atan2(d.dot(e2), d.dot(e1));
  return a < 0 ? a + 2 * std::numbers::pi : a;
}

PlaneFrame PlaneFrame::flipped() const {
  PlaneFrame f = *this;
  f.normal = -normal;
  f.e2 = -e2;
  return f;
}

PlaneFrame fit_plane(const std::vector<Vector3d>& pts) {
  VSPH_CHECK(pts.size() >= 3, "plane fit needs at least 3 points, got " << pts.size());
  PlaneFrame f;
  f.centre.setZero();
  for (const auto& p : pts) f.centre += p;
  f.centre /= static_cast<double>(pts.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) C += (p - f.centre) * (p - f.centre).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);  // ascending eigenvalues
  f.normal = es.eigenvectors().col(0).normalized();
  f.e1 = es.eigenvectors().col(2).normalized();
  f.e2 = f.normal.cross(f.e1);
  return f;
}

namespace {
Eigen::RowVectorXd basis(double t, int h) {
  Eigen::RowVectorXd b(2 * h + 1);
  b(0) = 1;
  for (int k = 1; k <= h; ++k) {
    b(2 * k - 1) = std::cos(k * t);
    b(2 * k) = std::sin(k * t);
  }
  return b;
}
}  // namespace

Vector3d ClosedCurve::at(double theta) const {
  const int h = static_cast<int>((coef.rows() - 1) / 2);
  return (basis(theta, h) * coef).transpose();
}

Polyline ClosedCurve::sample(int n) const {
  Polyline p;
  p.closed = true;
  for (int i = 0; i < n; ++i) p.points.push_back(at(2 * std::numbers::pi * i / n));
  return p;
}

ClosedCurve fit_closed_curve(const std::vector<Vector3d>& pts, const PlaneFrame& frame,
                             int harmonics) {
  // Bin means (1 degree) first so dense and sparse parts of the ring weigh alike.
  const int nb = 360;
  std::vector<Vector3d> sum(nb, Vector3d::Zero());
  std::vector<int> cnt(nb, 0);
  for (const auto& p : pts) {
    int b = static_cast<int>(frame.azimuth(p) / (2 * std::numbers::pi) * nb) % nb;
    sum[b] += p;
    ++cnt[b];
  }
  std::vector<double> th;
  std::vector<Vector3d> mp;
  for (int b = 0; b < nb; ++b)
    if (cnt[b]) {
      Vector3d m = sum[b] / cnt[b];
      th.push_back(frame.azimuth(m));
      mp.push_back(m);
    }
  const int nc = 2 * harmonics + 1;
  VSPH_CHECK(static_cast<int>(th.size()) >= 2 * nc,
             "annulus: points cover only " << th.size() << " of 360 degrees around the valve axis");
  Eigen::MatrixXd A(th.size(), nc), B(th.size(), 3);
  for (size_t i = 0; i < th.size(); ++i) {
    A.row(i) = basis(th[i], harmonics);
    B.row(i) = mp[i].transpose();
  }
  ClosedCurve c;
  c.frame = frame;
  // Small ridge term keeps gaps in the ring from exciting high harmonics.
  Eigen::MatrixXd AtA = A.transpose() * A;
  for (int k = 1; k < nc; ++k)
    AtA(k, k) += 1e-3 * th.size() * ((k + 1) / 2) * ((k + 1) / 2) / (harmonics * harmonics);
  c.coef = AtA.ldlt().solve(A.transpose() * B);
  return c;
}

// Annular height, highest to lowest annulus point (Salgo et al. 2002, Circulation 106:711),
// measured normal to the annulus's least-squares plane.
double annular_height(const std::vector<Vector3d>& curve) {
  const PlaneFrame f = fit_plane(curve);
  double lo = 1e300, hi = -1e300;
  for (const auto& p : curve) lo = std::min(lo, f.height(p)), hi = std::max(hi, f.height(p));
  return hi - lo;
}

}  // namespace vsph::seg
