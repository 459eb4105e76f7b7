// Perturbations of a mitral label map (annulus 1, leaflets 2 and 3) that mimic a network's
// or a hurried user's segmentation: boundary noise, islands, thin bridges, holes, and one
// leaflet's label bleeding into the other. Seeded, so every run perturbs alike.
#pragma once
#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "valvesph/segmentation/label_grid.hpp"

namespace segtest {

using vsph::seg::LabelGrid;

inline bool is_leaflet(int32_t l) { return l == 2 || l == 3; }

/// A leaflet label among the 26 neighbours of voxel (i, j, k), else 0.
inline int32_t leaflet_neighbour(const LabelGrid& g, int i, int j, int k) {
  for (int dk = -1; dk <= 1; ++dk)
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
        if (g.inside(i + di, j + dj, k + dk) &&
            is_leaflet(g.labels[g.index(i + di, j + dj, k + dk)]))
          return g.labels[g.index(i + di, j + dj, k + dk)];
  return 0;
}

/// Erosion/dilation noise: each leaflet voxel touching background is cleared, and each
/// background voxel touching a leaflet takes its label, with probability p.
inline LabelGrid boundary_noise(const LabelGrid& g, double p, unsigned seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution flip(p);
  LabelGrid out = g;
  for (size_t q = 0; q < g.count(); ++q) {
    const auto c = g.ijk(q);
    const int32_t l = g.labels[q];
    if (is_leaflet(l)) {
      bool edge = false;
      for (int d = 0; d < 6 && !edge; ++d) {
        Eigen::Vector3i n = c;
        n[d / 2] += d % 2 ? 1 : -1;
        edge = g.inside(n.x(), n.y(), n.z()) && g.labels[g.index(n.x(), n.y(), n.z())] == 0;
      }
      if (edge && flip(rng)) out.labels[q] = 0;
    } else if (l == 0) {
      const int32_t nb = leaflet_neighbour(g, c.x(), c.y(), c.z());
      if (nb && flip(rng)) out.labels[q] = nb;
    }
  }
  return out;
}

/// Writes `label` on the background voxels within radius r (mm) of p.
inline void paint_ball(LabelGrid& g, const Eigen::Vector3d& p, double r, int32_t label,
                       bool over_leaflets = false) {
  const Eigen::Vector3d c = g.to_index(p);
  const int n = static_cast<int>(std::ceil(r / g.spacing.minCoeff()));
  for (int dk = -n; dk <= n; ++dk)
    for (int dj = -n; dj <= n; ++dj)
      for (int di = -n; di <= n; ++di) {
        const int i = std::lround(c.x()) + di, j = std::lround(c.y()) + dj,
                  k = std::lround(c.z()) + dk;
        if (!g.inside(i, j, k) || (g.world(Eigen::Vector3d(i, j, k)) - p).norm() > r) continue;
        int32_t& v = g.labels[g.index(i, j, k)];
        if (v == 0 || (over_leaflets && is_leaflet(v))) v = label;
      }
}

/// Voxel centres of the given label.
inline std::vector<Eigen::Vector3d> voxels_of(const LabelGrid& g, int32_t label) {
  std::vector<Eigen::Vector3d> p;
  for (size_t q = 0; q < g.count(); ++q)
    if (g.labels[q] == label) p.push_back(g.world(q));
  return p;
}

/// n islands (balls of radius 1 mm, anterior and posterior in turn) within 8 mm of random
/// leaflet voxels, off the leaflets.
inline LabelGrid islands(const LabelGrid& g, int n, unsigned seed) {
  std::mt19937 rng(seed);
  auto pa = voxels_of(g, 2), pp = voxels_of(g, 3);
  std::uniform_real_distribution<double> u(-1, 1);
  LabelGrid out = g;
  for (int k = 0; k < n; ++k) {
    const auto& src = k % 2 ? pp : pa;
    const Eigen::Vector3d c =
        src[rng() % src.size()] + 8.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    paint_ball(out, c, 1.0, k % 2 ? 3 : 2);
  }
  return out;
}

/// n thin bridges (0.5 mm radius) of anterior label from random anterior voxels 12 mm along
/// random directions, over background only.
inline LabelGrid bridges(const LabelGrid& g, int n, unsigned seed) {
  std::mt19937 rng(seed);
  auto pa = voxels_of(g, 2);
  std::normal_distribution<double> nd;
  LabelGrid out = g;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d a = pa[rng() % pa.size()];
    const Eigen::Vector3d d = Eigen::Vector3d(nd(rng), nd(rng), nd(rng)).normalized();
    for (double s = 0; s <= 12.0; s += 0.25) paint_ball(out, a + s * d, 0.5, 2);
  }
  return out;
}

/// n holes (balls of radius 1.5 mm cleared) centred on random leaflet voxels.
inline LabelGrid holes(const LabelGrid& g, int n, unsigned seed) {
  std::mt19937 rng(seed);
  auto pa = voxels_of(g, 2), pp = voxels_of(g, 3);
  LabelGrid out = g;
  for (int k = 0; k < n; ++k) {
    const auto& src = k % 2 ? pp : pa;
    paint_ball(out, src[rng() % src.size()], 1.5, 0, true);
  }
  return out;
}

/// Anterior label bleeding into the posterior leaflet: posterior voxels within `depth` mm of
/// the anterior label become anterior (the posterior voxels nearest the anterior first, as a
/// network blurs the border between two classes).
inline LabelGrid bleed(const LabelGrid& g, double depth) {
  LabelGrid out = g;
  const int steps = static_cast<int>(std::lround(depth / g.spacing.maxCoeff()));
  for (int s = 0; s < steps; ++s) {
    LabelGrid cur = out;
    for (size_t q = 0; q < g.count(); ++q) {
      if (cur.labels[q] != 3) continue;
      const auto c = g.ijk(q);
      bool touch = false;
      for (int d = 0; d < 6 && !touch; ++d) {
        Eigen::Vector3i n = c;
        n[d / 2] += d % 2 ? 1 : -1;
        touch = g.inside(n.x(), n.y(), n.z()) && cur.labels[g.index(n.x(), n.y(), n.z())] == 2;
      }
      if (touch) out.labels[q] = 2;
    }
  }
  return out;
}

}  // namespace segtest
