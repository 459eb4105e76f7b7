#include "valvesph/metrics/orifice.hpp"

#include <algorithm>
#include <cmath>

#include "valvesph/core/check.hpp"

namespace vsph::metrics {

using Vec2 = Eigen::Vector2d;

PlaneFrame PlaneFrame::make(const Vec3& origin, const Vec3& normal) {
  PlaneFrame f;
  f.origin = origin;
  f.normal = normal.normalized();
  Vec3 a = std::abs(f.normal.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  f.e1 = (a - a.dot(f.normal) * f.normal).normalized();
  f.e2 = f.normal.cross(f.e1);
  return f;
}

Vec2 PlaneFrame::project(const Vec3& p) const {
  Vec3 d = p - origin;
  return Vec2(d.dot(e1), d.dot(e2));
}

PlaneFrame fit_plane(const std::vector<Vec3>& pts, const Vec3& orient) {
  VSPH_CHECK(pts.size() >= 3, "plane fit: " << pts.size() << " points (need 3)");
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : pts) c += p;
  c /= static_cast<double>(pts.size());
  Mat3 cov = Mat3::Zero();
  for (const Vec3& p : pts) cov += (p - c) * (p - c).transpose();
  Eigen::SelfAdjointEigenSolver<Mat3> es(cov);
  Vec3 n = es.eigenvectors().col(0);
  if (n.dot(orient) < 0) n = -n;
  return PlaneFrame::make(c, n);
}

std::vector<Vec2> ordered_ring(const PlaneFrame& f, const std::vector<Vec3>& ring) {
  std::vector<Vec2> p;
  Vec2 c = Vec2::Zero();
  for (const Vec3& q : ring) {
    p.push_back(f.project(q));
    c += p.back();
  }
  c /= static_cast<double>(p.size());
  std::sort(p.begin(), p.end(), [&](const Vec2& a, const Vec2& b) {
    return std::atan2(a.y() - c.y(), a.x() - c.x()) < std::atan2(b.y() - c.y(), b.x() - c.x());
  });
  return p;
}

AnnulusSaddle::AnnulusSaddle(const PlaneFrame& frame, const std::vector<Vec3>& ring)
    : frame_(frame), centre_(Vec2::Zero()) {
  VSPH_CHECK(ring.size() >= 3, "annulus saddle: fewer than 3 ring points");
  for (const Vec3& q : ring) centre_ += frame.project(q);
  centre_ /= static_cast<double>(ring.size());
  for (const Vec3& q : ring) {
    const Vec2 d = frame.project(q) - centre_;
    ring_.emplace_back(std::atan2(d.y(), d.x()), frame.height(q));
  }
  std::sort(ring_.begin(), ring_.end());
}

double AnnulusSaddle::height_at(const Vec3& p) const {
  const Vec2 d = frame_.project(p) - centre_;
  const double a = std::atan2(d.y(), d.x());
  // The ring's neighbours in angle, wrapping at +-pi.
  auto hi =
      std::lower_bound(ring_.begin(), ring_.end(), a,
                       [](const std::pair<double, double>& e, double v) { return e.first < v; });
  const auto& b = hi == ring_.end() ? ring_.front() : *hi;
  const auto& l = hi == ring_.begin() ? ring_.back() : *(hi - 1);
  double span = b.first - l.first, off = a - l.first;
  if (span <= 0.0) span += 2.0 * M_PI;
  if (off < 0.0) off += 2.0 * M_PI;
  return span > 0.0 ? l.second + (b.second - l.second) * off / span : l.second;
}

namespace {

// Crossing-number point-in-polygon test (Shimrat 1962, even-odd rule).
bool inside_polygon(const std::vector<Vec2>& poly, const Vec2& q) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 &a = poly[i], &b = poly[j];
    if ((a.y() > q.y()) != (b.y() > q.y()) &&
        q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

}  // namespace

PlaneRaster::PlaneRaster(const PlaneFrame& frame, const std::vector<Vec2>& ring, double cell)
    : frame_(frame), cell_(cell) {
  VSPH_CHECK(ring.size() >= 3, "orifice: ring of " << ring.size() << " points (need 3)");
  VSPH_CHECK(cell > 0, "orifice: raster cell must be positive");
  Vec2 lo = ring[0], hi = ring[0];
  for (const Vec2& p : ring) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  lo_ = lo;
  nx_ = static_cast<int>(std::ceil((hi.x() - lo.x()) / cell)) + 1;
  ny_ = static_cast<int>(std::ceil((hi.y() - lo.y()) / cell)) + 1;
  VSPH_CHECK(static_cast<double>(nx_) * ny_ < 5e7,
             "orifice: raster of " << nx_ << " x " << ny_ << " cells is too fine");
  inside_.assign(static_cast<size_t>(nx_) * ny_, 0);
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i)
      inside_[static_cast<size_t>(j) * nx_ + i] =
          inside_polygon(ring, lo_ + Vec2((i + 0.5) * cell, (j + 0.5) * cell));
}

PlaneRaster PlaneRaster::disc(const PlaneFrame& frame, double radius, double cell) {
  std::vector<Vec2> ring;
  const int n = 720;
  for (int k = 0; k < n; ++k) {
    double a = 2.0 * M_PI * k / n;
    ring.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return PlaneRaster(frame, ring, cell);
}

double PlaneRaster::interior_area() const {
  return static_cast<double>(std::count(inside_.begin(), inside_.end(), 1)) * cell_ * cell_;
}

template <class F>
void PlaneRaster::for_cells_within(const Vec2& c, double r, F&& f) const {
  int i0 = std::max(0, static_cast<int>(std::floor((c.x() - r - lo_.x()) / cell_)));
  int i1 = std::min(nx_ - 1, static_cast<int>(std::floor((c.x() + r - lo_.x()) / cell_)));
  int j0 = std::max(0, static_cast<int>(std::floor((c.y() - r - lo_.y()) / cell_)));
  int j1 = std::min(ny_ - 1, static_cast<int>(std::floor((c.y() + r - lo_.y()) / cell_)));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      Vec2 q = lo_ + Vec2((i + 0.5) * cell_, (j + 0.5) * cell_);
      if ((q - c).squaredNorm() <= r * r) f(static_cast<size_t>(j) * nx_ + i);
    }
}

double PlaneRaster::open_area(const std::vector<Vec3>& points, double r) const {
  std::vector<char> covered(inside_.size(), 0);
  for (const Vec3& p : points)
    for_cells_within(frame_.project(p), r, [&](size_t k) { covered[k] = 1; });
  size_t open = 0;
  for (size_t k = 0; k < inside_.size(); ++k) open += inside_[k] && !covered[k];
  return static_cast<double>(open) * cell_ * cell_;
}

double PlaneRaster::volume_beyond(const std::vector<Vec3>& points, double r) const {
  std::vector<double> beyond;
  for (const Vec3& p : points) beyond.push_back(-frame_.height(p));
  return volume_beyond(points, beyond, r);
}

double PlaneRaster::volume_beyond(const std::vector<Vec3>& points,
                                  const std::vector<double>& beyond, double r) const {
  std::vector<double> h(inside_.size(), 0.0);
  for (size_t i = 0; i < points.size(); ++i) {
    const double b = beyond[i];
    if (b <= 0.0) continue;
    for_cells_within(frame_.project(points[i]), r, [&](size_t k) { h[k] = std::max(h[k], b); });
  }
  double v = 0.0;
  for (size_t k = 0; k < inside_.size(); ++k)
    if (inside_[k]) v += h[k];
  return v * cell_ * cell_;
}

}  // namespace vsph::metrics
