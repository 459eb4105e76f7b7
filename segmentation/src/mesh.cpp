#include "valvesph/segmentation/mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include "valvesph/core/check.hpp"

namespace vsph::seg {
namespace {

uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<uint64_t>(a) << 32) | static_cast<uint32_t>(b);
}

}  // namespace

double triangle_area(const TriMesh& m, size_t t) {
  const auto& f = m.tris[t];
  return 0.5 * (m.points[f[1]] - m.points[f[0]]).cross(m.points[f[2]] - m.points[f[0]]).norm();
}

double surface_area(const TriMesh& m) {
  double a = 0;
  for (size_t t = 0; t < m.tris.size(); ++t) a += triangle_area(m, t);
  return a;
}

// V = (1/6) sum_t p0 . (p1 x p2), the divergence theorem applied to a closed triangulation.
double signed_volume(const TriMesh& m) {
  double v = 0;
  for (const auto& f : m.tris) v += m.points[f[0]].dot(m.points[f[1]].cross(m.points[f[2]]));
  return v / 6.0;
}

EdgeStats edge_stats(const TriMesh& m) {
  std::unordered_map<uint64_t, int> count;
  count.reserve(m.tris.size() * 2);
  for (const auto& f : m.tris)
    for (int e = 0; e < 3; ++e) ++count[edge_key(f[e], f[(e + 1) % 3])];
  EdgeStats s;
  for (const auto& [k, c] : count) {
    if (c == 1) ++s.boundary;
    if (c > 2) ++s.non_manifold;
  }
  return s;
}

bool is_closed(const TriMesh& m) {
  EdgeStats s = edge_stats(m);
  return !m.tris.empty() && s.boundary == 0 && s.non_manifold == 0;
}

std::vector<std::vector<int>> boundary_loops(const TriMesh& m) {
  std::unordered_map<uint64_t, int> count;
  for (const auto& f : m.tris)
    for (int e = 0; e < 3; ++e) ++count[edge_key(f[e], f[(e + 1) % 3])];
  std::unordered_map<int, int> next;  // boundary edges in triangle order a -> b
  for (const auto& f : m.tris)
    for (int e = 0; e < 3; ++e) {
      int a = f[e], b = f[(e + 1) % 3];
      if (count[edge_key(a, b)] == 1) next[a] = b;
    }
  std::vector<std::vector<int>> loops;
  while (!next.empty()) {
    int start = next.begin()->first, v = start;
    std::vector<int> loop;
    while (true) {
      auto it = next.find(v);
      if (it == next.end()) break;
      loop.push_back(v);
      int w = it->second;
      next.erase(it);
      v = w;
      if (v == start) break;
    }
    if (loop.size() >= 3) loops.push_back(loop);
  }
  return loops;
}

std::vector<Vector3d> cap_loops(TriMesh& m, const std::vector<std::vector<int>>& loops) {
  std::vector<Vector3d> centres;
  for (const auto& loop : loops) {
    Vector3d c = Vector3d::Zero();
    for (int v : loop) c += m.points[v];
    c /= static_cast<double>(loop.size());
    const int ci = static_cast<int>(m.points.size());
    m.points.push_back(c);
    for (auto& [name, v] : m.point_data) v.push_back(v.empty() ? 0.0 : v.back());
    for (size_t i = 0; i < loop.size(); ++i) {
      // The loop runs a -> b in its triangles; the cap uses b -> a to stay consistently oriented.
      m.tris.push_back({loop[(i + 1) % loop.size()], loop[i], ci});
      for (auto& [name, v] : m.cell_data) v.push_back(-1);
    }
    centres.push_back(c);
  }
  return centres;
}

std::vector<std::vector<int>> triangle_neighbours(const TriMesh& m) {
  std::map<std::pair<int, int>, std::vector<int>> by_edge;
  for (size_t t = 0; t < m.tris.size(); ++t)
    for (int e = 0; e < 3; ++e) {
      int a = m.tris[t][e], b = m.tris[t][(e + 1) % 3];
      by_edge[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(t));
    }
  std::vector<std::vector<int>> adj(m.tris.size());
  for (const auto& [e, ts] : by_edge)
    for (int a : ts)
      for (int b : ts)
        if (a != b) adj[a].push_back(b);
  return adj;
}

void flip_orientation(TriMesh& m) {
  for (auto& f : m.tris) std::swap(f[1], f[2]);
}

Eigen::Matrix<double, 3, 2> bounds(const TriMesh& m) {
  Eigen::Matrix<double, 3, 2> b;
  b.col(0).setConstant(1e300);
  b.col(1).setConstant(-1e300);
  for (const auto& p : m.points) {
    b.col(0) = b.col(0).cwiseMin(p);
    b.col(1) = b.col(1).cwiseMax(p);
  }
  return b;
}

TriMesh submesh(const TriMesh& m, const std::vector<bool>& keep) {
  TriMesh out;
  out.name = m.name;
  for (const auto& [name, v] : m.point_data) out.point_data[name];
  for (const auto& [name, v] : m.cell_data) out.cell_data[name];
  std::vector<int> map(m.points.size(), -1);
  for (size_t t = 0; t < m.tris.size(); ++t) {
    if (!keep[t]) continue;
    std::array<int, 3> f;
    for (int q = 0; q < 3; ++q) {
      const int p = m.tris[t][q];
      if (map[p] < 0) {
        map[p] = static_cast<int>(out.points.size());
        out.points.push_back(m.points[p]);
        for (const auto& [name, v] : m.point_data) out.point_data[name].push_back(v[p]);
      }
      f[q] = map[p];
    }
    out.tris.push_back(f);
    for (const auto& [name, v] : m.cell_data) out.cell_data[name].push_back(v[t]);
  }
  return out;
}

InsideTest::InsideTest(const TriMesh& m, int bins) : m_(m), bins_(bins) {
  auto b = bounds(m);
  lo_ = b.col(0).head<2>() - Eigen::Vector2d::Constant(1e-6);
  cell_ = (b.col(1).head<2>() - lo_ + Eigen::Vector2d::Constant(1e-6)) / bins;
  grid_.resize(static_cast<size_t>(bins) * bins);
  for (size_t t = 0; t < m.tris.size(); ++t) {
    Eigen::Vector2d tlo(1e300, 1e300), thi(-1e300, -1e300);
    for (int v : m.tris[t]) {
      tlo = tlo.cwiseMin(m.points[v].head<2>());
      thi = thi.cwiseMax(m.points[v].head<2>());
    }
    int i0 = std::clamp(static_cast<int>((tlo.x() - lo_.x()) / cell_.x()), 0, bins - 1);
    int i1 = std::clamp(static_cast<int>((thi.x() - lo_.x()) / cell_.x()), 0, bins - 1);
    int j0 = std::clamp(static_cast<int>((tlo.y() - lo_.y()) / cell_.y()), 0, bins - 1);
    int j1 = std::clamp(static_cast<int>((thi.y() - lo_.y()) / cell_.y()), 0, bins - 1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        grid_[i + static_cast<size_t>(bins) * j].push_back(static_cast<int>(t));
  }
}

void InsideTest::crossings(double x, double y, std::vector<double>& z) const {
  z.clear();
  // Jitter the ray off vertices and edges by an amount far below any mesh feature.
  x += 1.234567e-7;
  y += 7.654321e-8;
  int i = static_cast<int>((x - lo_.x()) / cell_.x()),
      j = static_cast<int>((y - lo_.y()) / cell_.y());
  if (i < 0 || j < 0 || i >= bins_ || j >= bins_) return;
  for (int t : grid_[i + static_cast<size_t>(bins_) * j]) {
    const auto& f = m_.tris[t];
    const Vector3d &a = m_.points[f[0]], &b = m_.points[f[1]], &c = m_.points[f[2]];
    double d = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (std::abs(d) < 1e-300) continue;
    double u = ((b.x() - x) * (c.y() - y) - (c.x() - x) * (b.y() - y)) / d;
    double v = ((c.x() - x) * (a.y() - y) - (a.x() - x) * (c.y() - y)) / d;
    double w = 1 - u - v;
    if (u < 0 || v < 0 || w < 0) continue;
    z.push_back(u * a.z() + v * b.z() + w * c.z());
  }
  std::sort(z.begin(), z.end());
}

bool InsideTest::inside(const Vector3d& p) const {
  std::vector<double> z;
  crossings(p.x(), p.y(), z);
  size_t above = static_cast<size_t>(z.end() - std::upper_bound(z.begin(), z.end(), p.z()));
  return above % 2 == 1;
}

void InsideTest::column(double x, double y, double z0, double dz, int n,
                        std::vector<char>& in) const {
  std::vector<double> z;
  crossings(x, y, z);
  in.assign(n, 0);
  size_t c = 0;
  for (int k = 0; k < n; ++k) {
    double zk = z0 + k * dz;
    while (c < z.size() && z[c] < zk) ++c;
    in[k] = static_cast<char>(c % 2 == 1);
  }
}

double voxelised_volume(const TriMesh& m, double h) {
  auto b = bounds(m);
  InsideTest test(m, 128);
  const int nx = static_cast<int>(std::ceil((b(0, 1) - b(0, 0)) / h)) + 1;
  const int ny = static_cast<int>(std::ceil((b(1, 1) - b(1, 0)) / h)) + 1;
  const int nz = static_cast<int>(std::ceil((b(2, 1) - b(2, 0)) / h)) + 1;
  size_t count = 0;
  std::vector<char> in;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      test.column(b(0, 0) + (i + 0.5) * h, b(1, 0) + (j + 0.5) * h, b(2, 0) + 0.5 * h, h, nz, in);
      for (char c : in) count += c;
    }
  return static_cast<double>(count) * h * h * h;
}

std::vector<Polyline> plane_section(const TriMesh& m, const Vector3d& point,
                                    const Vector3d& normal) {
  const Vector3d n = normal.normalized();
  std::vector<double> d(m.points.size());
  for (size_t i = 0; i < m.points.size(); ++i) {
    d[i] = (m.points[i] - point).dot(n);
    if (d[i] == 0) d[i] = 1e-12;  // a vertex on the plane counts as above it
  }
  // Each crossed triangle gives a segment between two crossed edges; chain by edge keys.
  std::unordered_map<uint64_t, std::vector<uint64_t>> adj;
  std::unordered_map<uint64_t, Vector3d> pos;
  for (const auto& f : m.tris) {
    uint64_t keys[2];
    int nk = 0;
    for (int e = 0; e < 3; ++e) {
      int a = f[e], b = f[(e + 1) % 3];
      if ((d[a] > 0) != (d[b] > 0) && nk < 2) {
        uint64_t k = edge_key(a, b);
        if (!pos.count(k)) {
          double s = d[a] / (d[a] - d[b]);
          pos[k] = m.points[a] + s * (m.points[b] - m.points[a]);
        }
        keys[nk++] = k;
      }
    }
    if (nk == 2) {
      adj[keys[0]].push_back(keys[1]);
      adj[keys[1]].push_back(keys[0]);
    }
  }
  std::vector<Polyline> loops;
  std::unordered_map<uint64_t, bool> used;
  for (const auto& [start, nb] : adj) {
    if (used[start]) continue;
    Polyline loop;
    uint64_t prev = start, cur = start;
    used[start] = true;
    loop.points.push_back(pos[start]);
    while (true) {
      uint64_t nxt = 0;
      bool found = false;
      for (uint64_t c : adj[cur])
        if (!used[c]) {
          nxt = c;
          found = true;
          break;
        }
      if (!found) break;
      prev = cur;
      cur = nxt;
      used[cur] = true;
      loop.points.push_back(pos[cur]);
    }
    (void)prev;
    loop.closed = true;
    if (loop.points.size() >= 3) loops.push_back(loop);
  }
  return loops;
}

double loop_area(const Polyline& loop, const Vector3d& normal, Vector3d* centroid) {
  const Vector3d n = normal.normalized();
  const Vector3d o = loop.points.front();
  double area = 0;
  Vector3d c = Vector3d::Zero();
  for (size_t i = 1; i + 1 < loop.points.size(); ++i) {
    const Vector3d &a = loop.points[i], &b = loop.points[i + 1];
    double ai = 0.5 * (a - o).cross(b - o).dot(n);
    area += ai;
    c += ai * (o + a + b) / 3.0;
  }
  if (centroid) *centroid = std::abs(area) > 0 ? Vector3d(c / area) : o;
  return std::abs(area);
}

double polyline_length(const Polyline& p) {
  double L = 0;
  for (size_t i = 0; i + 1 < p.points.size(); ++i) L += (p.points[i + 1] - p.points[i]).norm();
  if (p.closed && p.points.size() > 2) L += (p.points.front() - p.points.back()).norm();
  return L;
}

}  // namespace vsph::seg

namespace vsph::seg {
namespace {

// Closest point of triangle abc to p (Ericson 2005, Real-Time Collision Detection, 5.1.5).
Vector3d closest_on_triangle(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                             const Vector3d& c) {
  Vector3d ab = b - a, ac = c - a, ap = p - a;
  double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  Vector3d bp = p - b;
  double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  Vector3d cp = p - c;
  double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  double den = 1 / (va + vb + vc);
  return a + ab * (vb * den) + ac * (vc * den);
}

}  // namespace

std::vector<double> distances_to_mesh(const TriMesh& m, const std::vector<Vector3d>& pts) {
  auto b = bounds(m);
  const Vector3d lo = b.col(0);
  const Vector3d ext = b.col(1) - b.col(0);
  // Cells of about the mean edge length hold the triangles overlapping them.
  double h = std::cbrt(std::max(ext.prod(), 1e-9) / std::max<size_t>(1, m.tris.size())) * 2;
  Eigen::Vector3i n = (ext / h).array().ceil().cast<int>().max(1);
  std::vector<std::vector<int>> grid(static_cast<size_t>(n.prod()));
  auto cell = [&](const Vector3d& p) {
    Eigen::Vector3i c = ((p - lo) / h).array().floor().cast<int>();
    return Eigen::Vector3i(c.cwiseMax(0).cwiseMin(n - Eigen::Vector3i::Ones()));
  };
  auto id = [&](const Eigen::Vector3i& c) {
    return c.x() + static_cast<size_t>(n.x()) * (c.y() + static_cast<size_t>(n.y()) * c.z());
  };
  for (size_t t = 0; t < m.tris.size(); ++t) {
    Vector3d tlo = m.points[m.tris[t][0]], thi = tlo;
    for (int v : m.tris[t]) tlo = tlo.cwiseMin(m.points[v]), thi = thi.cwiseMax(m.points[v]);
    Eigen::Vector3i c0 = cell(tlo), c1 = cell(thi);
    for (int k = c0.z(); k <= c1.z(); ++k)
      for (int j = c0.y(); j <= c1.y(); ++j)
        for (int i = c0.x(); i <= c1.x(); ++i) grid[id({i, j, k})].push_back(static_cast<int>(t));
  }
  std::vector<double> out(pts.size());
#pragma omp parallel for schedule(dynamic, 256)
  for (long long q = 0; q < static_cast<long long>(pts.size()); ++q) {
    const Vector3d& p = pts[q];
    Eigen::Vector3i c = cell(p);
    double best = 1e300;
    for (int r = 0; r <= n.maxCoeff(); ++r) {
      for (int k = c.z() - r; k <= c.z() + r; ++k)
        for (int j = c.y() - r; j <= c.y() + r; ++j)
          for (int i = c.x() - r; i <= c.x() + r; ++i) {
            if (std::max({std::abs(i - c.x()), std::abs(j - c.y()), std::abs(k - c.z())}) != r)
              continue;
            if (i < 0 || j < 0 || k < 0 || i >= n.x() || j >= n.y() || k >= n.z()) continue;
            for (int t : grid[id({i, j, k})]) {
              const auto& f = m.tris[t];
              double d =
                  (closest_on_triangle(p, m.points[f[0]], m.points[f[1]], m.points[f[2]]) - p)
                      .squaredNorm();
              best = std::min(best, d);
            }
          }
      // Cells beyond ring r are at least r * h from p (also when p lies outside the box).
      if (best < 1e300 && std::sqrt(best) <= r * h) break;
    }
    out[q] = std::sqrt(best);
  }
  return out;
}

}  // namespace vsph::seg
