#include "valvesph/segmentation/leaflet_surface.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>

#include "valvesph/core/check.hpp"

namespace vsph::seg {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Geodesic distance inside the label from the annulus (Dijkstra on the 26-connected voxels),
// started at the voxels touching the annulus with their Euclidean distance to its curve.
std::vector<double> geodesic_from_annulus(const LabelGrid& g, int32_t label, int32_t annulus_label,
                                          const Polyline& ring, std::vector<size_t>& voxels,
                                          std::vector<char>& is_seed) {
  voxels.clear();
  for (size_t i = 0; i < g.labels.size(); ++i)
    if (g.labels[i] == label) voxels.push_back(i);
  VSPH_CHECK(!voxels.empty(), g.source.string() << ": label " << label << " is absent or empty");
  std::vector<double> dcurve(voxels.size());
  is_seed.assign(g.labels.size(), 0);
  double dmin = kInf;
  for (size_t v = 0; v < voxels.size(); ++v) {
    Vector3d p = g.world(voxels[v]);
    double d = kInf;
    for (const auto& q : ring.points) d = std::min(d, (p - q).squaredNorm());
    dcurve[v] = std::sqrt(d);
    dmin = std::min(dmin, dcurve[v]);
  }
  const double h = g.spacing.maxCoeff();
  std::vector<double> dist(g.labels.size(), kInf);  // indexed by voxel (only label voxels used)
  using Item = std::pair<double, size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  for (size_t v = 0; v < voxels.size(); ++v) {
    Eigen::Vector3i c = g.ijk(voxels[v]);
    bool seed = dcurve[v] <= dmin + 1.5 * h;
    for (int dk = -1; dk <= 1 && !seed && annulus_label >= 0; ++dk)
      for (int dj = -1; dj <= 1 && !seed; ++dj)
        for (int di = -1; di <= 1 && !seed; ++di)
          if (g.inside(c.x() + di, c.y() + dj, c.z() + dk) &&
              g.labels[g.index(c.x() + di, c.y() + dj, c.z() + dk)] == annulus_label)
            seed = true;
    if (seed) {
      dist[voxels[v]] = dcurve[v];
      is_seed[voxels[v]] = 1;
      q.push({dcurve[v], voxels[v]});
    }
  }
  while (!q.empty()) {
    auto [d, idx] = q.top();
    q.pop();
    if (d > dist[idx]) continue;
    Eigen::Vector3i c = g.ijk(idx);
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          int i = c.x() + di, j = c.y() + dj, k = c.z() + dk;
          if ((di | dj | dk) == 0 || !g.inside(i, j, k)) continue;
          size_t n = g.index(i, j, k);
          if (g.labels[n] != label) continue;
          double nd = d + g.spacing.cwiseProduct(Vector3d(di, dj, dk)).norm();
          if (nd < dist[n]) {
            dist[n] = nd;
            q.push({nd, n});
          }
        }
  }
  return dist;
}

// Taubin lambda/mu smoothing (Taubin 1995, SIGGRAPH "A signal processing approach to fair
// surface design"): a shrink step and an inflate step, so the sheet keeps its extent.
void taubin(std::vector<Vector3d>& p, const std::vector<std::vector<int>>& nb,
            const std::vector<char>& fixed, int iterations) {
  for (int it = 0; it < iterations; ++it)
    for (double f : {0.5, -0.53}) {
      std::vector<Vector3d> q = p;
      for (size_t i = 0; i < p.size(); ++i) {
        if (fixed[i] || nb[i].empty()) continue;
        Vector3d m = Vector3d::Zero();
        for (int j : nb[i]) m += p[j];
        q[i] = p[i] + f * (m / static_cast<double>(nb[i].size()) - p[i]);
      }
      p.swap(q);
    }
}

}  // namespace

LeafletSurface leaflet_mid_surface(const LabelGrid& g, int32_t label, int32_t annulus_label,
                                   const ClosedCurve& annulus, const ChartOptions& o) {
  const PlaneFrame& frame = annulus.frame;
  const double two_pi = 2 * std::numbers::pi;
  const int nc = o.columns;
  Polyline ring = annulus.sample(720);
  std::vector<size_t> voxels;
  std::vector<char> is_seed;
  std::vector<double> dist = geodesic_from_annulus(g, label, annulus_label, ring, voxels, is_seed);

  // Chart azimuth about an axis moved from the annulus centre away from this leaflet's
  // attachment, so a leaflet reaching past the valve centre (closed valves coapt beyond it)
  // keeps a single-valued azimuth; the annulus stays star-shaped about that axis.
  Vector3d attach = Vector3d::Zero();
  size_t nseed = 0;
  for (size_t idx : voxels)
    if (is_seed[idx]) attach += g.world(idx), ++nseed;
  VSPH_CHECK(nseed > 0, g.source.string() << ": label " << label << " does not touch the annulus");
  attach /= static_cast<double>(nseed);
  Vector3d shift = frame.centre - attach;
  shift -= shift.dot(frame.normal) * frame.normal;
  // Past the leaflet too: a fixed fraction puts the axis inside a leaflet whose attachment arc
  // is wide or that reaches far across (a network prediction of a closed valve: the azimuth
  // then wraps and the chart fans the surface over the orifice). The axis goes just beyond
  // the leaflet voxels within kStrip of the line, by kClear (a voxel there spans h / kClear of
  // azimuth, a few columns), but stays inside the annulus (kInside of the ring's distance that
  // way) so the annulus remains star-shaped about it. The farthest kStrip * 2 mm^2 x 1 mm of
  // voxels do not count: a thin bridge or spur must not push the axis out.
  constexpr double kStrip = 3.0, kClear = 3.0, kInside = 0.9;
  const Vector3d u = shift.normalized();
  std::vector<double> along;  // strip voxels' distance along u
  for (size_t idx : voxels) {
    if (!std::isfinite(dist[idx])) continue;
    Vector3d d = g.world(idx) - frame.centre;
    d -= d.dot(frame.normal) * frame.normal;
    const double a = d.dot(u);
    if ((d - a * u).norm() < kStrip) along.push_back(a);
  }
  const size_t spur = static_cast<size_t>(2 * kStrip / g.voxel_volume());
  double reach = o.chart_shift * shift.norm(), ring_reach = 0;
  if (along.size() > spur) {
    std::nth_element(along.begin(), along.end() - 1 - spur, along.end());
    reach = std::max(reach, *(along.end() - 1 - spur) + kClear);
  }
  for (const auto& q : ring.points) {
    Vector3d d = q - frame.centre;
    d -= d.dot(frame.normal) * frame.normal;
    if ((d - d.dot(u) * u).norm() < kStrip) ring_reach = std::max(ring_reach, d.dot(u));
  }
  PlaneFrame chart = frame;
  chart.centre = frame.centre + std::min(reach, kInside * ring_reach) * u;
  // Annulus point at each chart azimuth: the densely sampled ring point nearest in azimuth.
  Polyline fine = annulus.sample(4 * 720);
  std::vector<double> fine_az(fine.points.size());
  for (size_t i = 0; i < fine.points.size(); ++i) fine_az[i] = chart.azimuth(fine.points[i]);
  auto annulus_at = [&](double th) {
    size_t best = 0;
    double bd = 1e300;
    for (size_t i = 0; i < fine_az.size(); ++i) {
      double d = std::fmod(std::abs(fine_az[i] - th), two_pi);
      d = std::min(d, two_pi - d);
      if (d < bd) bd = d, best = i;
    }
    return fine.points[best];
  };

  // Chart bins: (column, row) -> weighted sum of voxel centres and weight. A voxel near the
  // axis spans more azimuth than a column: it is shared among the columns it spans, so the
  // columns converging there all reach the free edge instead of ending where they get
  // thinner than a voxel.
  struct Bin {
    Vector3d sum = Vector3d::Zero();
    double n = 0;
  };
  const double h = g.spacing.maxCoeff();
  std::vector<std::vector<Bin>> bins(nc);
  LeafletSurface out;
  out.annulus_contact.assign(nc, 0.0);
  std::vector<int> contact(nc, 0);  // per chart column: voxels next to the annulus
  for (size_t idx : voxels) {
    if (!std::isfinite(dist[idx])) continue;
    Vector3d p = g.world(idx);
    const double az = chart.azimuth(p);
    int c = std::min(nc - 1, static_cast<int>(az / two_pi * nc));
    int r = static_cast<int>(dist[idx] / o.row_mm);
    Vector3d d = p - chart.centre;
    d -= d.dot(chart.normal) * chart.normal;
    const double span = std::min(two_pi, h / std::max(d.norm(), 1e-9));  // azimuth it spans
    int c0 = c, c1 = c;
    if (span > two_pi / nc) {
      c0 = static_cast<int>(std::floor((az - 0.5 * span) / two_pi * nc));
      c1 = std::max(c0, static_cast<int>(std::floor((az + 0.5 * span) / two_pi * nc)));
    }
    for (int k = c0; k <= c1; ++k) {
      auto& col = bins[((k % nc) + nc) % nc];
      if (static_cast<int>(col.size()) <= r) col.resize(r + 1);
      col[r].sum += p / (c1 - c0 + 1);
      col[r].n += 1.0 / (c1 - c0 + 1);
    }
    if (r < 2) {
      out.annulus_contact[std::min(nc - 1, static_cast<int>(frame.azimuth(p) / two_pi * nc))] += 1;
      contact[c] += 1;
    }
    ++out.voxels;
  }
  VSPH_CHECK(out.voxels > 0, g.source.string()
                                 << ": label " << label << " does not touch the annulus anywhere");
  // The leaflet's arc: the chart columns of its attachment (the widest circular run of columns
  // with voxels next to the annulus, gaps of up to kGap columns bridged) and arc_margin_mm
  // either side for commissural tissue past the attachment's ends. Label voxels in other
  // columns lie across the orifice from the attachment (a label spilling over the orifice,
  // a coaptation zone wrapped round the other leaflet, bleed into it): they are not charted,
  // since their azimuth belongs to the other leaflet's arc.
  const int kGap = 3,
            kMargin = static_cast<int>(std::ceil(o.arc_margin_mm * nc / polyline_length(ring)));
  auto widest_run = [nc](auto&& on) {  // (start, length) of the widest circular run of on(c)
    int start = 0, len = 0;
    for (int c = 0; c < nc; ++c) {
      if (!on(c) || on((c + nc - 1) % nc)) continue;
      int n = 0;
      while (n < nc && on((c + n) % nc)) ++n;
      if (n > len) start = c, len = n;
    }
    if (len == 0 && on(0)) len = nc;  // on everywhere
    return std::pair{start, len};
  };
  auto touches = [&](int c) {
    for (int k = -kGap / 2; k <= kGap / 2; ++k)
      if (contact[(c + k + nc) % nc] > 0) return true;
    return false;
  };
  auto [arc_start, arc_len] = widest_run(touches);
  std::vector<char> in_arc(nc, arc_len + 2 * kMargin >= nc);
  for (int k = -kMargin; k < arc_len + kMargin; ++k) in_arc[((arc_start + k) % nc + nc) % nc] = 1;
  std::vector<double> total(nc, 0);
  for (int c = 0; c < nc; ++c)
    for (const Bin& b : bins[c]) total[c] += b.n;
  double uncharted = 0;
  for (int c = 0; c < nc; ++c)
    if (!in_arc[c]) uncharted += total[c];
  out.uncharted_voxels = static_cast<size_t>(std::lround(uncharted));
  auto used = [&](int c) { return in_arc[c] && total[c] >= 3; };
  // Every arc column with voxels, in order from the end of the widest run of unused ones.
  auto [gap_start, gap_len] = widest_run([&](int c) { return !used(c); });
  const int first = (gap_start + gap_len) % nc;
  for (int k = 0; k < nc; ++k) {
    int c = (first + k) % nc;
    if (used(c)) out.columns.push_back(c);
  }
  VSPH_CHECK(out.columns.size() >= 3,
             g.source.string() << ": label " << label << " spans too few azimuths for a surface");
  // Column lengths, trimmed by a running median so single stray rows do not spike the edge;
  // trailing rows holding under one voxel do not count (near the axis a voxel is shared among
  // columns: a thin bridge running on from the free edge would otherwise lengthen several).
  const int ncol = static_cast<int>(out.columns.size());
  std::vector<int> len(ncol);
  for (int i = 0; i < ncol; ++i) {
    auto& col = bins[out.columns[i]];
    int r = static_cast<int>(col.size()) - 1;
    while (r > 0 && col[r].n < 1) --r;
    len[i] = r + 1;
  }
  std::vector<int> trimmed(ncol);
  for (int i = 0; i < ncol; ++i) {
    std::vector<int> w;
    for (int k = std::max(0, i - 2); k <= std::min(ncol - 1, i + 2); ++k) w.push_back(len[k]);
    std::nth_element(w.begin(), w.begin() + w.size() / 2, w.end());
    trimmed[i] = std::max(1, std::min(len[i], w[w.size() / 2]));
    const auto& col = bins[out.columns[i]];
    while (trimmed[i] > 0 && col[trimmed[i] - 1].n == 0) --trimmed[i];  // end on data
  }
  // Nodes: the annulus point of the column, then one per row (empty rows interpolated).
  std::vector<Vector3d> pts;
  std::vector<double> vox_volume;
  out.nodes.resize(ncol);
  for (int i = 0; i < ncol; ++i) {
    const int c = out.columns[i];
    const double th = two_pi * (c + 0.5) / nc;
    out.nodes[i].push_back(static_cast<int>(pts.size()));
    pts.push_back(annulus_at(th));
    vox_volume.push_back(0);
    auto& col = bins[c];
    std::vector<int> rows;
    for (int r = 0; r < trimmed[i]; ++r)
      if (col[r].n > 0) rows.push_back(r);
    if (!rows.empty()) {  // from the first row with voxels (the annulus tube fills rows before)
      out.cells += trimmed[i] - rows.front();
      out.empty_cells += trimmed[i] - rows.front() - rows.size();
    }
    for (int r = 0; r < trimmed[i]; ++r) {
      Vector3d p;
      if (col[r].n > 0) {
        p = col[r].sum / col[r].n;
      } else {
        auto hi = std::upper_bound(rows.begin(), rows.end(), r);
        int r1 = *hi, r0 = hi == rows.begin() ? -1 : *(hi - 1);
        Vector3d p0 = r0 < 0 ? pts[out.nodes[i][0]] : Vector3d(col[r0].sum / col[r0].n);
        Vector3d p1 = col[r1].sum / col[r1].n;
        p = p0 + (p1 - p0) * double(r - r0) / double(r1 - r0);
      }
      out.nodes[i].push_back(static_cast<int>(pts.size()));
      pts.push_back(p);
      vox_volume.push_back(col[r].n * g.voxel_volume());
    }
  }
  // Triangulate neighbouring columns; the shorter column's last node fans to the longer one.
  TriMesh& m = out.mesh;
  auto add = [&](int a, int b, int c, int col) {
    m.tris.push_back({a, b, c});
    out.tri_column.push_back(col);
  };
  for (int i = 0; i + 1 < ncol; ++i) {
    const auto &A = out.nodes[i], &B = out.nodes[i + 1];
    const size_t n = std::min(A.size(), B.size());
    for (size_t r = 0; r + 1 < n; ++r) {
      add(A[r], B[r], B[r + 1], i);
      add(A[r], B[r + 1], A[r + 1], i);
    }
    for (size_t r = n - 1; r + 1 < B.size(); ++r) add(A[n - 1], B[r], B[r + 1], i);
    for (size_t r = n - 1; r + 1 < A.size(); ++r) add(B[n - 1], A[r + 1], A[r], i);
  }
  // Chart-grid neighbours for smoothing; annulus nodes stay on the annulus.
  std::vector<std::vector<int>> nb(pts.size());
  std::vector<char> fixed(pts.size(), 0);
  for (int i = 0; i < ncol; ++i) {
    const auto& A = out.nodes[i];
    fixed[A[0]] = 1;
    for (size_t r = 0; r < A.size(); ++r) {
      if (r > 0) nb[A[r]].push_back(A[r - 1]);
      if (r + 1 < A.size()) nb[A[r]].push_back(A[r + 1]);
      for (int di : {-1, 1}) {
        int k = i + di;
        if (k < 0 || k >= ncol) continue;
        const auto& K = out.nodes[k];
        nb[A[r]].push_back(K[std::min(r, K.size() - 1)]);
      }
    }
  }
  taubin(pts, nb, fixed, o.smoothing_iterations);
  m.points = pts;

  // Segmented thickness: voxel volume of the chart cell over the mid-surface area it covers.
  std::vector<double> area(pts.size(), 0.0);
  for (size_t t = 0; t < m.tris.size(); ++t)
    for (int v : m.tris[t]) area[v] += triangle_area(m, t) / 3.0;
  std::vector<double> th(pts.size(), 0.0);
  for (size_t v = 0; v < pts.size(); ++v) th[v] = area[v] > 0 ? vox_volume[v] / area[v] : 0.0;
  for (int i = 0; i < ncol; ++i)
    if (out.nodes[i].size() > 1) th[out.nodes[i][0]] = th[out.nodes[i][1]];
  for (int it = 0; it < 5; ++it) {
    std::vector<double> s = th;
    for (size_t v = 0; v < pts.size(); ++v) {
      double acc = th[v];
      for (int j : nb[v]) acc += th[j];
      s[v] = acc / (1.0 + nb[v].size());
    }
    th.swap(s);
  }
  m.point_data["thickness_mm"] = th;

  // Normals towards the atrium (against the valve axis).
  Vector3d nsum = Vector3d::Zero();
  for (const auto& f : m.tris) nsum += (pts[f[1]] - pts[f[0]]).cross(pts[f[2]] - pts[f[0]]);
  if (nsum.dot(frame.normal) > 0) flip_orientation(m);
  return out;
}

}  // namespace vsph::seg
