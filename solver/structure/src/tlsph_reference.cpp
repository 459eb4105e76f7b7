#include "valvesph/structure/tlsph_reference.hpp"

#include <algorithm>

#include "valvesph/core/check.hpp"
#include "valvesph/core/point_grid.hpp"

namespace vsph::structure {
namespace {

// The pairs with j > i (and a periodic self-image once, by the sign of its shift), with
// c = V_i V_j grad_i W_ij, cut into blocks of consecutive particles (half_pairs.hpp).
void build_half_pairs(SolidBody& body) {
  HalfPairs& hp = body.half;
  const size_t n = body.size();
  hp = HalfPairs{};
  hp.offset.assign(n + 1, 0);
  long below = 0, above = 0;
  for (size_t i = 0; i < n; ++i) {
    for (int32_t k = body.offset[i]; k < body.offset[i + 1]; ++k) {
      const RefPair& p = body.pairs[size_t(k)];
      const Vec3& s = p.shift;
      const bool self_first = s[0] > 0 || (s[0] == 0 && (s[1] > 0 || (s[1] == 0 && s[2] > 0)));
      if (size_t(p.j) < i || (size_t(p.j) == i && !self_first)) {
        ++below;
        continue;
      }
      ++above;
      hp.j.push_back(p.j);
      for (int c = 0; c < 3; ++c) hp.c.push_back(body.volume[i] * body.pair_a[3 * size_t(k) + c]);
      if (body.shifted)
        for (int c = 0; c < 3; ++c) hp.shift.push_back(s[c]);
    }
    hp.offset[i + 1] = int32_t(hp.j.size());
    hp.max_pairs = std::max(hp.max_pairs, hp.offset[i + 1] - hp.offset[i]);
  }
  VSPH_CHECK(below == above, "TL-SPH: reference pairs are not symmetric ("
                                 << above << " with j > i, " << below << " with j < i)");
  // fixed blocks (a function of n only): about 512 particles each, at most 64
  const size_t nb = std::clamp<size_t>(n / 512, 1, 64);
  hp.block.resize(nb + 1);
  for (size_t b = 0; b <= nb; ++b) hp.block[b] = int32_t(b * n / nb);
  hp.reach.assign(nb, 0);
  hp.acc.resize(nb);
  for (size_t b = 0; b < nb; ++b) {
    int32_t r = hp.block[b + 1];
    for (int32_t k = hp.offset[size_t(hp.block[b])]; k < hp.offset[size_t(hp.block[b + 1])]; ++k)
      r = std::max(r, hp.j[size_t(k)] + 1);
    hp.reach[b] = r;
    hp.acc[b].assign(size_t(r - hp.block[b]), simd::V4{});
  }
  hp.first.assign(nb, 0);
  for (size_t b = 0; b < nb; ++b) {
    size_t q = 0;
    while (q < b && hp.reach[q] <= hp.block[b]) ++q;
    hp.first[b] = int32_t(q);
  }
}

}  // namespace

void build_reference(SolidBody& body, const WendlandC2& kernel,
                     const std::vector<Vec3>& periodic_shifts, int min_neighbours) {
  const size_t n = body.size();
  body.resize_derived();
  std::vector<Vec3> shifts{Vec3::Zero()};
  shifts.insert(shifts.end(), periodic_shifts.begin(), periodic_shifts.end());
  const double radius = kernel.support();
  PointGrid grid(body.X, radius);

  std::vector<std::vector<RefPair>> lists(n);
#pragma omp parallel for schedule(dynamic, 64)
  for (size_t i = 0; i < n; ++i) {
    for (const Vec3& s : shifts) {
      // image of j near i: X_j + s, so search around X_i - s
      grid.for_each_within(body.X[i] - s, radius, [&](int32_t j) {
        if ((size_t)j == i && s.isZero()) return;
        if (body.bond[j] != body.bond[i]) return;
        RefPair p;
        p.j = j;
        p.shift = s;
        p.X = body.X[j] + s - body.X[i];
        p.w = kernel.w(p.X.norm());
        p.g_ij = kernel_gradient(kernel, -p.X);  // grad_i W(X_i - X_j)
        lists[i].push_back(p);
      });
    }
  }
  // Bonet & Lok (1999) gradient correction: B_i = sum_j V_j X_ij (x) grad W_ij, g = B_i^-T grad W.
  std::vector<Mat3> Binv(n);
  for (size_t i = 0; i < n; ++i) {
    VSPH_CHECK((int)lists[i].size() >= min_neighbours,
               "TL-SPH: particle " << i << " has " << lists[i].size()
                                   << " reference neighbours (spacing too coarse for h?)");
    Mat3 B = Mat3::Zero();
    for (const RefPair& p : lists[i]) B += body.volume[p.j] * p.X * p.g_ij.transpose();
    const double d = B.determinant();
    VSPH_CHECK(std::abs(d) > 1e-8, "TL-SPH: singular gradient correction at particle "
                                       << i << " (neighbours in one plane or line?)");
    Binv[i] = B.inverse();
  }
  body.offset.assign(n + 1, 0);
  for (size_t i = 0; i < n; ++i) body.offset[i + 1] = body.offset[i] + int32_t(lists[i].size());
  const size_t m = size_t(body.offset[n]);
  body.pairs.resize(m);
  body.pair_j.resize(m);
  body.pair_a.resize(3 * m);
  body.BinvT.resize(n);
  body.shifted = false;
  for (size_t i = 0; i < n; ++i) {
    body.BinvT[i] = Binv[i].transpose();
    for (size_t k = 0; k < lists[i].size(); ++k) {
      RefPair p = lists[i][k];
      const size_t q = size_t(body.offset[i]) + k;
      const Vec3 a = body.volume[p.j] * p.g_ij;  // V_j grad_i W_ij, uncorrected
      body.pair_j[q] = p.j;
      for (int c = 0; c < 3; ++c) body.pair_a[3 * q + c] = a[c];
      body.shifted = body.shifted || !p.shift.isZero();
      p.g_ji = Binv[p.j].transpose() * (-p.g_ij);  // grad_j W(X_j - X_i) = -grad_i W
      p.g_ij = Binv[i].transpose() * p.g_ij;
      body.pairs[q] = p;
    }
  }
  build_half_pairs(body);
}

}  // namespace vsph::structure
