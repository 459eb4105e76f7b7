#include "valvesph/particle_gen/wall_layers.hpp"

#include <algorithm>
#include <cmath>

#include "valvesph/particle_gen/cell_list.hpp"

namespace vsph::pgen {

namespace {

// Area of triangle f of `m` offset by t along its (oriented, unit) vertex normals, over its own.
double offset_area_ratio(const SurfaceIndex& s, int f, double orient, double t) {
  const TriMesh& m = s.mesh();
  Vec3 v[3], n[3];
  for (int q = 0; q < 3; ++q) {
    v[q] = m.points[m.tris[f][q]];
    SurfaceHit at;
    at.face = f;
    at.bary = Vec3::Zero();
    at.bary[q] = 1;
    n[q] = orient * s.normal_at(at);
  }
  const double a0 = (v[1] - v[0]).cross(v[2] - v[0]).norm();
  if (a0 <= 0) return 1;
  const Vec3 e1 = v[1] - v[0] + t * (n[1] - n[0]), e2 = v[2] - v[0] + t * (n[2] - n[0]);
  return e1.cross(e2).norm() / a0;
}

}  // namespace

WallLayers offset_wall_layers(const SurfaceIndex& W, const SurfaceIndex& S,
                              const SurfaceSamples& ss, double orient, double dp, int layers) {
  const size_t ns = ss.points.size();
  std::vector<Vec3> wp(ns * layers), wn(ns * layers);
  std::vector<double> wv(ns * layers);
  std::vector<char> ok(ns * layers, 0);
#pragma omp parallel for schedule(dynamic, 64)
  for (long s = 0; s < long(ns); ++s) {
    const SurfaceHit& h = ss.hit[s];
    const Vec3 n = orient * W.normal_at(h);
    for (int k = 0; k < layers; ++k) {
      const double off = (k + 0.5) * dp;
      const Vec3 w = h.point + n * off;
      const size_t q = size_t(s) * layers + k;
      wp[q] = w;
      wn[q] = n;
      // Shell volume: area x integral over [k dp, (k + 1) dp] of the offset area ratio.
      const double r0 = offset_area_ratio(W, h.face, orient, k * dp),
                   rm = offset_area_ratio(W, h.face, orient, off),
                   r1 = offset_area_ratio(W, h.face, orient, (k + 1) * dp);
      wv[q] = ss.area[s] * dp * (r0 + 4 * rm + r1) / 6;
      // Offsets that fold back towards another part of the surface, or into the lumen, go.
      ok[q] = S.closest(w).distance >= 0.9 * off && !S.inside(w);
    }
  }
  // Where offsets converge (concave outer side), thin each layer to at least dp / 2 apart.
  WallLayers out;
  const double r = 0.5 * dp;
  for (int k = 0; k < layers; ++k) {
    std::vector<Vec3> cand;
    std::vector<size_t> from;
    for (size_t s = 0; s < ns; ++s)
      if (ok[s * layers + k]) {
        cand.push_back(wp[s * layers + k]);
        from.push_back(s);
      }
    // Greedy in sample order: a candidate within r of a kept one gives the nearest its volume.
    const CellList cl(cand, r);
    std::vector<long> slot(cand.size(), -1);  // output index of the kept candidates
    for (size_t c = 0; c < cand.size(); ++c) {
      long into = -1;
      double best = r * r;
      cl.for_neighbours(cand[c], r, [&](uint32_t j, double d2) {
        if (slot[j] >= 0 && (d2 < best || (d2 == best && long(j) < into))) {
          best = d2;
          into = long(j);
        }
      });
      const size_t q = from[c] * layers + k;
      if (into >= 0) {
        out.volume[size_t(slot[into])] += wv[q];
        continue;
      }
      slot[c] = long(out.position.size());
      out.position.push_back(cand[c]);
      out.normal.push_back(wn[q]);
      out.layer.push_back(k);
      out.face.push_back(ss.hit[from[c]].face);
      out.volume.push_back(wv[q]);
    }
  }
  return out;
}

Body fixed_boundary_body(const std::string& name, const std::vector<Vec3>& p,
                         const std::vector<Vec3>& n, const std::vector<double>& v, double density) {
  Body b;
  b.name = name;
  b.kind = "boundary";
  b.count = p.size();
  b.fields.reserve(16);  // add() returns references into this vector
  auto& pos = b.add("position", 3, "m");
  auto& nor = b.add("normal", 3, "1");
  auto& vol = b.add("volume", 1, "m^3");
  auto& mass = b.add("mass", 1, "kg");
  auto& flg = b.add("flags", 1, "1", true);
  for (size_t i = 0; i < p.size(); ++i) {
    for (int d = 0; d < 3; ++d) {
      pos.real[3 * i + d] = p[i][d];
      nor.real[3 * i + d] = n[i][d];
    }
    vol.real[i] = v[i];
    mass.real[i] = density * v[i];
    flg.ints[i] = kFlagFixed;
  }
  return b;
}

}  // namespace vsph::pgen
