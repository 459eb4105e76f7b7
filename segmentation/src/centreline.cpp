#include "valvesph/segmentation/centreline.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <queue>

#include "valvesph/core/check.hpp"

namespace vsph::seg {
namespace {

constexpr double kFar = 1e20;

// Inside voxels of a closed mesh on an axis-aligned grid padded by two outside layers.
struct VoxelGrid {
  Eigen::Vector3i n;
  Vector3d origin;
  double h = 1;
  std::vector<char> in;
  std::vector<double> wall;  // distance of a voxel centre to the wall, mm (0 outside)

  size_t index(int i, int j, int k) const {
    return i + static_cast<size_t>(n.x()) * (j + static_cast<size_t>(n.y()) * k);
  }
  Vector3d centre(size_t idx) const {
    const size_t nx = n.x(), ny = n.y();
    return origin +
           h * Vector3d(double(idx % nx), double((idx / nx) % ny), double(idx / (nx * ny)));
  }
  // The voxel containing p, or -1 outside the grid.
  long voxel_of(const Vector3d& p) const {
    const Eigen::Vector3i q = ((p - origin) / h).array().round().cast<int>();
    if ((q.array() < 0).any() || (q.array() >= n.array()).any()) return -1;
    return static_cast<long>(index(q.x(), q.y(), q.z()));
  }
  double wall_at(const Vector3d& p) const {
    const long v = voxel_of(p);
    return v < 0 ? 0.0 : wall[v];
  }
};

// Squared distance transform of one line (lower envelope of parabolas; Felzenszwalb &
// Huttenlocher 2012, Theory of Computing 8:415, algorithm DT(f)).
void edt_line(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
              std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  int k = 0;
  v[0] = 0, z[0] = -kFar, z[1] = kFar;
  for (int q = 1; q < n; ++q) {
    double s;
    while (true) {
      s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * (q - v[k]));
      if (s > z[k] || k == 0) break;
      --k;
    }
    if (s <= z[k]) s = z[k];
    v[++k] = q, z[k] = s, z[k + 1] = kFar;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = double(q - v[k]) * (q - v[k]) + f[v[k]];
  }
}

// Outside voxels just past an opening (one diameter deep, 1.25 radii wide) are no wall: the
// distance map sees the lumen continue there, so it stays centred up to the cap.
bool past_opening(const Vector3d& x, const std::vector<Opening>& openings, double h) {
  for (const Opening& o : openings) {
    const double along = (x - o.centre).dot(o.normal);
    if (along > -h && along < o.diameter_mm &&
        (x - o.centre - along * o.normal).norm() < 0.625 * o.diameter_mm + 2 * h)
      return true;
  }
  return false;
}

VoxelGrid voxelise(const TriMesh& m, const std::vector<Opening>& openings, double h) {
  VoxelGrid g;
  g.h = h;
  auto b = bounds(m);
  for (const Opening& o : openings) {  // room for the continuations past the openings
    const Vector3d far = o.centre + o.diameter_mm * o.normal;
    b.col(0) = b.col(0).cwiseMin(far), b.col(1) = b.col(1).cwiseMax(far);
  }
  g.origin = b.col(0) - Vector3d::Constant(2 * h);
  for (int a = 0; a < 3; ++a) g.n[a] = static_cast<int>(std::ceil((b(a, 1) - b(a, 0)) / h)) + 5;
  const size_t N = static_cast<size_t>(g.n.x()) * g.n.y() * g.n.z();
  g.in.assign(N, 0);
  InsideTest test(m, 128);
  std::vector<char> col;
  for (int j = 0; j < g.n.y(); ++j)
    for (int i = 0; i < g.n.x(); ++i) {
      const Vector3d c = g.origin + h * Vector3d(i, j, 0);
      test.column(c.x(), c.y(), c.z(), h, g.n.z(), col);
      for (int k = 0; k < g.n.z(); ++k) g.in[g.index(i, j, k)] = col[k];
    }
  // Exact squared distance (in voxels) to the nearest outside voxel centre, axis by axis.
  std::vector<double> d2(N);
  for (size_t i = 0; i < N; ++i)
    d2[i] = g.in[i] || past_opening(g.centre(i), openings, h) ? kFar : 0.0;
  const int nmax = g.n.maxCoeff();
  std::vector<double> f, d(nmax), z(nmax + 1);
  std::vector<int> v(nmax);
  for (int a = 0; a < 3; ++a) {
    const int b1 = (a + 1) % 3, b2 = (a + 2) % 3;
    f.resize(g.n[a]), d.resize(g.n[a]);
    Eigen::Vector3i q;
    for (q[b2] = 0; q[b2] < g.n[b2]; ++q[b2])
      for (q[b1] = 0; q[b1] < g.n[b1]; ++q[b1]) {
        for (q[a] = 0; q[a] < g.n[a]; ++q[a]) f[q[a]] = d2[g.index(q.x(), q.y(), q.z())];
        edt_line(f, d, v, z);
        for (q[a] = 0; q[a] < g.n[a]; ++q[a]) d2[g.index(q.x(), q.y(), q.z())] = d[q[a]];
      }
  }
  // The wall lies about half a voxel short of the nearest outside voxel centre.
  g.wall.resize(N);
  for (size_t i = 0; i < N; ++i)
    g.wall[i] = g.in[i] ? std::max(0.5, std::sqrt(d2[i]) - 0.5) * h : 0;
  return g;
}

// The inside voxel nearest p (searched within 3 voxels), or -1.
long inside_voxel_near(const VoxelGrid& g, const Vector3d& p) {
  long best = -1;
  double bd = 1e300;
  for (int dk = -3; dk <= 3; ++dk)
    for (int dj = -3; dj <= 3; ++dj)
      for (int di = -3; di <= 3; ++di) {
        const Vector3d q = p + g.h * Vector3d(di, dj, dk);
        const long v = g.voxel_of(q);
        if (v >= 0 && g.in[v] && (g.centre(v) - p).norm() < bd)
          best = v, bd = (g.centre(v) - p).norm();
      }
  return best;
}

// Dijkstra over 26-connected inside voxels, cost ds / D^2; voxel centres from a to b.
std::vector<Vector3d> minimal_path(const VoxelGrid& g, long a, long b) {
  const size_t N = g.in.size();
  std::vector<double> cost(N, 1e300);
  std::vector<int32_t> prev(N, -1);
  std::vector<std::pair<long, double>> nb;  // index offset, length
  for (int dk = -1; dk <= 1; ++dk)
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
        if (di || dj || dk)
          nb.push_back({di + long(g.n.x()) * (dj + long(g.n.y()) * dk),
                        g.h * std::sqrt(double(di * di + dj * dj + dk * dk))});
  using Item = std::pair<double, long>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  cost[a] = 0;
  q.push({0, a});
  while (!q.empty()) {
    const auto [c, u] = q.top();
    q.pop();
    if (u == b) break;
    if (c > cost[u]) continue;
    const double wu = 1 / (g.wall[u] * g.wall[u]);
    for (const auto& [off, len] : nb) {
      const long w = u + off;  // the two outside layers keep w in the grid
      if (!g.in[w]) continue;
      const double cw = c + len * 0.5 * (wu + 1 / (g.wall[w] * g.wall[w]));
      if (cw < cost[w]) cost[w] = cw, prev[w] = static_cast<int32_t>(u), q.push({cw, w});
    }
  }
  std::vector<Vector3d> path;
  if (prev[b] < 0) return path;
  for (long u = b; u != a; u = prev[u]) path.push_back(g.centre(u));
  path.push_back(g.centre(a));
  std::reverse(path.begin(), path.end());
  return path;
}

// Points every `step` (the last interval stretched to end on the last point).
std::vector<Vector3d> resample(const std::vector<Vector3d>& p, double step) {
  std::vector<double> s(p.size(), 0);
  for (size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  const int n = std::max(2, static_cast<int>(std::round(s.back() / step)));
  std::vector<Vector3d> out;
  size_t j = 0;
  for (int k = 0; k <= n; ++k) {
    const double t = s.back() * k / n;
    while (j + 2 < p.size() && s[j + 1] < t) ++j;
    const double u = s[j + 1] > s[j] ? std::clamp((t - s[j]) / (s[j + 1] - s[j]), 0.0, 1.0) : 0;
    out.push_back(p[j] + u * (p[j + 1] - p[j]));
  }
  return out;
}

// Binomial (1 2 1)/4 passes; the two ends stay where they are.
void smooth(std::vector<Vector3d>& p, int passes) {
  for (int k = 0; k < passes; ++k) {
    std::vector<Vector3d> q = p;
    for (size_t i = 1; i + 1 < p.size(); ++i) q[i] = 0.25 * (p[i - 1] + p[i + 1]) + 0.5 * p[i];
    p.swap(q);
  }
}

Vector3d tangent_at(const std::vector<Vector3d>& p, size_t i) {
  const size_t a = i == 0 ? 0 : i - 1, b = std::min(i + 1, p.size() - 1);
  return (p[b] - p[a]).normalized();
}

struct Section {
  bool found = false;
  double area = 0, min_r = 0, max_r = 0;
  Vector3d centroid;
};

// The loop of the plane (p, t) through the lumen that encloses p (ray-crossing test in the
// plane), its area and centroid, and its nearest and farthest points' distances from p.
Section section_through(const TriMesh& m, const Vector3d& p, const Vector3d& t) {
  const Vector3d u = t.unitOrthogonal(), v = t.cross(u);
  Section out;
  for (const Polyline& l : plane_section(m, p, t)) {
    const size_t n = l.points.size();
    bool inside = false;
    for (size_t i = 0, j = n - 1; i < n; j = i++) {
      const Vector3d a = l.points[i] - p, b = l.points[j] - p;
      const double ay = a.dot(v), by = b.dot(v);
      if ((ay > 0) != (by > 0) && a.dot(u) + (b.dot(u) - a.dot(u)) * ay / (ay - by) > 0)
        inside = !inside;
    }
    if (!inside) continue;
    Section s;
    s.found = true;
    s.area = loop_area(l, t, &s.centroid);
    s.min_r = 1e300;
    for (const Vector3d& q : l.points)
      s.min_r = std::min(s.min_r, (q - p).norm()), s.max_r = std::max(s.max_r, (q - p).norm());
    // Nested loops (a wall fold) are not expected; the smallest enclosing loop is p's.
    if (!out.found || s.area < out.area) out = s;
  }
  return out;
}

// Across a run of points whose sections were not single tubes (a branch ostium pulls the
// distance map's ridge towards the branch), a cubic Hermite curve between the centred points
// on either side (each within a run of three), with their tangents; runs longer than 4 wall
// distances stay as they are.
void bridge_ostia(std::vector<Vector3d>& p, const std::vector<char>& good, const VoxelGrid& g,
                  const Vector3d& t_first, const Vector3d& t_last) {
  const size_t n = p.size();
  // A centred point alone between ostia (sections of two branches) is not trusted.
  std::vector<char> ok = good;
  for (size_t i = 1; i + 1 < n; ++i) ok[i] = good[i] && good[i - 1] && good[i + 1];
  for (size_t a = 0; a + 1 < n; ++a) {
    if (!ok[a] || ok[a + 1]) continue;
    size_t b = a + 1;
    while (!ok[b]) ++b;  // ok.back() is set
    const double L = (p[b] - p[a]).norm();
    if (b - a < 3 || L > 4 * std::max(g.wall_at(p[a]), g.wall_at(p[b]))) continue;
    const Vector3d ta = L * (a >= 2 ? (p[a] - p[a - 2]).normalized() : t_first);
    const Vector3d tb = L * (b + 2 < n ? (p[b + 2] - p[b]).normalized() : t_last);
    for (size_t k = a + 1; k < b; ++k) {
      const double u = double(k - a) / double(b - a), u2 = u * u, u3 = u2 * u;
      const Vector3d q = (2 * u3 - 3 * u2 + 1) * p[a] + (u3 - 2 * u2 + u) * ta +
                         (-2 * u3 + 3 * u2) * p[b] + (u3 - u2) * tb;
      if (g.wall_at(q) > 0) p[k] = q;
    }
    a = b - 1;
  }
}

}  // namespace

Centreline lumen_centreline(const TriMesh& lumen, const std::vector<Opening>& openings,
                            size_t from_k, size_t to_k, double voxel_mm,
                            const std::string& source) {
  const Opening &from = openings.at(from_k), &to = openings.at(to_k);
  const VoxelGrid g = voxelise(lumen, openings, voxel_mm);
  // Seeds a voxel and a half inside each opening (normals point out of the lumen).
  const long a = inside_voxel_near(g, from.centre - 1.5 * voxel_mm * from.normal);
  const long b = inside_voxel_near(g, to.centre - 1.5 * voxel_mm * to.normal);
  VSPH_CHECK(a >= 0 && b >= 0, source << ": centreline: no lumen voxel at opening '"
                                      << (a < 0 ? from.name : to.name) << "' at " << voxel_mm
                                      << " mm; lower segmentation.centreline_voxel_mm");
  std::vector<Vector3d> path = minimal_path(g, a, b);
  VSPH_CHECK(!path.empty(), source << ": centreline: the lumen voxelised at " << voxel_mm
                                   << " mm does not join openings '" << from.name << "' and '"
                                   << to.name << "'; lower segmentation.centreline_voxel_mm");
  path.insert(path.begin(), from.centre);
  path.push_back(to.centre);
  std::vector<Vector3d> p = resample(path, voxel_mm);
  smooth(p, 10);
  // One tube's cross-section centroid is its centreline; not where a branch joins the section.
  // Three rounds: each section's plane follows the tangents the previous round left.
  const Vector3d t0 = -from.normal, t1 = to.normal;  // the openings' planes are normal to the flow
  auto tangent = [&](size_t i) { return i == 0 ? t0 : i + 1 == p.size() ? t1 : tangent_at(p, i); };
  std::vector<char> ok(p.size(), 1);
  for (int round = 0; round < 3; ++round) {
    for (size_t i = 1; i + 1 < p.size(); ++i) {
      const double D = g.wall_at(p[i]);
      const Section s = section_through(lumen, p[i], tangent(i));
      ok[i] = s.found && (s.centroid - p[i]).norm() < 0.25 * D && s.max_r < 1.6 * s.min_r;
      if (ok[i]) p[i] = s.centroid;
    }
    smooth(p, 1);
  }
  bridge_ostia(p, ok, g, t0, t1);
  p = resample(p, voxel_mm);

  Centreline c{from.name, to.name, voxel_mm, {}};
  double s = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (i > 0) s += (p[i] - p[i - 1]).norm();
    const Vector3d t = tangent(i);
    // At the two ends the first whole section from half a voxel inside the opening on (a
    // ragged cut's loops may not enclose its centre), at most 5 voxels in.
    const double in = i == 0 ? voxel_mm : (i + 1 == p.size() ? -voxel_mm : 0.0);
    Section sec = section_through(lumen, p[i] + 0.5 * in * t, t);
    for (int k = 1; k < 5 && !sec.found && in != 0; ++k)
      sec = section_through(lumen, p[i] + (0.5 + k) * in * t, t);
    VSPH_CHECK(sec.found, source << ": centreline: point " << p[i].transpose() << " mm (s = " << s
                                 << " mm) has no lumen cross-section around it");
    c.points.push_back({s, p[i], t, sec.min_r, sec.area, sec.max_r});
  }
  return c;
}

}  // namespace vsph::seg
