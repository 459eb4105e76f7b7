#include "valvesph/particle_gen/surface_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "valvesph/core/check.hpp"
#include "valvesph/particle_gen/cell_list.hpp"

namespace vsph::pgen {

namespace {

struct Dense {
  std::vector<Vec3> p;
  std::vector<double> w;
};

Dense dense_samples(const SurfaceIndex& s, const SamplerOptions& opt) {
  const TriMesh& m = s.mesh();
  Dense d;
  const double edge = opt.spacing / opt.samples_per_spacing;
  for (size_t f = 0; f < m.tris.size(); ++f) {
    if (opt.face_mask && !(*opt.face_mask)[f]) continue;
    const Vec3 a = m.points[m.tris[f][0]], b = m.points[m.tris[f][1]], c = m.points[m.tris[f][2]];
    const double area = 0.5 * (b - a).cross(c - a).norm();
    if (area <= 0) continue;
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int k = std::max(1, static_cast<int>(std::ceil(longest / edge)));
    const double w = area / (double(k) * k);
    // Centroids of the k^2 sub-triangles of a barycentric grid: exact area weights.
    for (int i = 0; i < k; ++i)
      for (int j = 0; i + j < k; ++j) {
        auto at = [&](double u, double v) {
          return Vec3(a + (b - a) * (u / k) + (c - a) * (v / k));
        };
        d.p.push_back(at(i + 1.0 / 3, j + 1.0 / 3));
        d.w.push_back(w);
        if (i + j <= k - 2) {
          d.p.push_back(at(i + 2.0 / 3, j + 2.0 / 3));
          d.w.push_back(w);
        }
      }
  }
  return d;
}

// Greedy Poisson-disc selection in sample order: a sample is kept if no kept one is within r.
std::vector<Vec3> poisson(const std::vector<Vec3>& p, double r) {
  std::vector<Vec3> kept;
  kept.reserve(p.size() / 8 + 1);
  std::unordered_map<uint64_t, std::vector<uint32_t>> grid;
  auto key = [](long x, long y, long z) {
    return (uint64_t(x + (1 << 20)) << 42) | (uint64_t(y + (1 << 20)) << 21) |
           uint64_t(z + (1 << 20));
  };
  const double r2 = r * r;
  for (const Vec3& q : p) {
    const long cx = long(std::floor(q.x() / r)), cy = long(std::floor(q.y() / r)),
               cz = long(std::floor(q.z() / r));
    bool ok = true;
    for (long dx = -1; dx <= 1 && ok; ++dx)
      for (long dy = -1; dy <= 1 && ok; ++dy)
        for (long dz = -1; dz <= 1 && ok; ++dz) {
          auto it = grid.find(key(cx + dx, cy + dy, cz + dz));
          if (it == grid.end()) continue;
          for (uint32_t j : it->second)
            if ((kept[j] - q).squaredNorm() < r2) {
              ok = false;
              break;
            }
        }
    if (!ok) continue;
    grid[key(cx, cy, cz)].push_back(static_cast<uint32_t>(kept.size()));
    kept.push_back(q);
  }
  return kept;
}

// Nearest seed of every dense sample (deterministic; parallel over samples).
std::vector<int> assign(const std::vector<Vec3>& samples, const std::vector<Vec3>& seeds,
                        double cell) {
  CellList cl(seeds, cell);
  std::vector<int> owner(samples.size(), -1);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < static_cast<long>(samples.size()); ++i) {
    double best = std::numeric_limits<double>::infinity();
    int who = -1;
    cl.for_neighbours(samples[i], cell, [&](uint32_t j, double d2) {
      if (d2 < best || (d2 == best && int(j) < who)) {
        best = d2;
        who = int(j);
      }
    });
    if (who < 0)  // far from every seed (should not happen after a maximal Poisson pass)
      for (size_t j = 0; j < seeds.size(); ++j) {
        const double d2 = (seeds[j] - samples[i]).squaredNorm();
        if (d2 < best) {
          best = d2;
          who = int(j);
        }
      }
    owner[i] = who;
  }
  return owner;
}

}  // namespace

double masked_area(const SurfaceIndex& s, const std::vector<bool>* mask) {
  double a = 0;
  for (size_t f = 0; f < s.mesh().tris.size(); ++f)
    if (!mask || (*mask)[f]) a += s.face_area(static_cast<int>(f));
  return a;
}

SurfaceSamples sample_surface(const SurfaceIndex& surface, const SamplerOptions& opt) {
  VSPH_CHECK(opt.spacing > 0, "sampler: spacing must be > 0");
  Dense d = dense_samples(surface, opt);
  SurfaceSamples out;
  if (d.p.empty()) return out;
  double total = 0;
  for (double w : d.w) total += w;
  const size_t target =
      std::max<size_t>(1, size_t(std::llround(total / (opt.spacing * opt.spacing))));

  // Bisection on the Poisson radius so that the seed count meets the target.
  double lo = 0.5 * opt.spacing, hi = 2.0 * opt.spacing;
  std::vector<Vec3> seeds = poisson(d.p, opt.spacing);
  for (int it = 0; it < 20 && seeds.size() != target; ++it) {
    const double r = 0.5 * (lo + hi);
    seeds = poisson(d.p, r);
    if (seeds.size() > target)
      lo = r;
    else
      hi = r;
    if (std::abs(double(seeds.size()) - double(target)) <= 0.002 * target) break;
  }

  const double cell = 2.5 * opt.spacing;
  std::vector<int> owner;
  for (int it = 0; it < opt.iterations; ++it) {
    owner = assign(d.p, seeds, cell);
    std::vector<Vec3> c(seeds.size(), Vec3::Zero());
    std::vector<double> w(seeds.size(), 0.0);
    for (size_t i = 0; i < d.p.size(); ++i) {
      c[owner[i]] += d.w[i] * d.p[i];
      w[owner[i]] += d.w[i];
    }
#pragma omp parallel for schedule(static)
    for (long j = 0; j < static_cast<long>(seeds.size()); ++j)
      if (w[j] > 0) seeds[j] = surface.closest(c[j] / w[j]).point;
  }
  owner = assign(d.p, seeds, cell);
  out.points = seeds;
  out.area.assign(seeds.size(), 0.0);
  for (size_t i = 0; i < d.p.size(); ++i) out.area[owner[i]] += d.w[i];
  // A seed that owns no sample represents no area: drop it.
  std::vector<Vec3> pts;
  std::vector<double> ar;
  for (size_t j = 0; j < seeds.size(); ++j)
    if (out.area[j] > 0) {
      pts.push_back(seeds[j]);
      ar.push_back(out.area[j]);
    }
  out.points = std::move(pts);
  out.area = std::move(ar);
  out.face.resize(out.points.size());
  for (size_t j = 0; j < out.points.size(); ++j) out.face[j] = surface.closest(out.points[j]).face;
  return out;
}

}  // namespace vsph::pgen
