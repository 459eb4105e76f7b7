#include "valvesph/solver/fluid/wall_shear_stress.hpp"

#include <cmath>
#include <vector>

#include "valvesph/core/check.hpp"
#include "valvesph/solver/boundary/ghost_extrapolation.hpp"
#include "valvesph/solver/fluid/viscosity_laminar_lo_shao2002.hpp"
#include "valvesph/solver/parallel.hpp"

namespace vsph::solver::fluid {

namespace {

double dot(const double* a, double dx, double dy, double dz) {
  return a[0] * dx + a[1] * dy + a[2] * dz;
}

/// The lumen surface's area behind wall particle i over the area at its centre, the surface
/// lying t back along the outward normal n: an offset surface's area element scales as
/// det(I - t grad n) = (1 - t k1)(1 - t k2) (parallel surfaces, do Carmo 1976, Differential
/// Geometry of Curves and Surfaces, sec. 3-5), grad n from a first-order consistent fit of n
/// over the wall particles. 1 where the fit fails or the result is implausible.
double surface_area_ratio(const System& s, const SoaPositions& xs, BodyMask walls,
                          const double* normal, size_t i, double t) {
  const ParticleStore& st = s.store;
  const double* x = st.real("position");
  double value[3], g[9];  // g[3 c + a] = d n_c / d x_a
  const boundary::FitResult fit =
      boundary::fit_linear(s.grid, s.kernel, xs, st.real("mass"), st.real("density"), walls,
                           x + 3 * i, normal, 3, value, g);
  if (fit.order < 1) return 1.0;
  // A = I - t P G P, P = I - n n^T: the normal direction keeps eigenvalue 1.
  const double* n = normal + 3 * i;
  double P[9], PG[9], A[9];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) P[3 * a + b] = (a == b) - n[a] * n[b];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      PG[3 * a + b] = 0;
      for (int c = 0; c < 3; ++c) PG[3 * a + b] += P[3 * a + c] * g[3 * c + b];
    }
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      double pgp = 0;
      for (int c = 0; c < 3; ++c) pgp += PG[3 * a + c] * P[3 * c + b];
      A[3 * a + b] = (a == b) - t * pgp;
    }
  const double det = A[0] * (A[4] * A[8] - A[5] * A[7]) - A[1] * (A[3] * A[8] - A[5] * A[6]) +
                     A[2] * (A[3] * A[7] - A[4] * A[6]);
  return det > 0.25 && det < 4.0 ? det : 1.0;
}

/// Pass 1: for each particle of `walls`, its unit normal towards the fluid, whether it is a
/// surface particle (the layer facing the fluid) with enough fluid neighbours, and (with
/// normal and volume fields) the area ratio of the lumen surface behind it.
void wall_surface(const System& s, BodyMask walls, BodyMask fluid, const WallShearParams& p,
                  std::vector<double>& nrm, std::vector<char>& surface,
                  std::vector<double>& ratio) {
  const ParticleStore& st = s.store;
  const double* x = st.real("position");
  const bool curved = st.has("normal") && st.has("volume");
  const double* normal = st.has("normal") ? st.real("normal") : nullptr;
  const int32_t* layer = st.has("layer") ? st.ints("layer") : nullptr;
  const double dp = s.spacing;
  SoaPositions xs;  // the area ratios' fits search neighbours in it
  if (curved) xs.assign(x, st.size());
  for (size_t b = 0; b < st.bodies().size(); ++b) {
    if (!(walls & body_bit(static_cast<int>(b)))) continue;
    const BodyRange& br = st.body(static_cast<int>(b));
    parallel_for(br.begin, br.end, [&](size_t i) {
      // Direction to the fluid: the kernel-weighted centroid of the fluid neighbours.
      double c[3] = {0, 0, 0};
      int count = 0;
      s.grid.for_each_neighbour(x + 3 * i, x, fluid, i,
                                [&](size_t, double dx, double dy, double dz, double r2) {
                                  double w = s.kernel.w(std::sqrt(r2));
                                  c[0] -= w * dx, c[1] -= w * dy, c[2] -= w * dz;
                                  ++count;
                                });
      const double cl = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
      if (count < p.min_neighbours || cl <= 0.0) return;
      double* n = nrm.data() + 3 * i;
      if (normal) {
        const double* nn = normal + 3 * i;
        const double sgn = (nn[0] * c[0] + nn[1] * c[1] + nn[2] * c[2]) >= 0.0 ? 1.0 : -1.0;
        for (int k = 0; k < 3; ++k) n[k] = sgn * nn[k];
      } else {
        for (int k = 0; k < 3; ++k) n[k] = c[k] / cl;
      }
      // Without a layer field: the layer from the distance to the nearest fluid along n.
      double dmin = 1e300;
      if (!layer)
        s.grid.for_each_neighbour(x + 3 * i, x, fluid, i,
                                  [&](size_t, double dx, double dy, double dz, double) {
                                    dmin = std::min(dmin, -dot(n, dx, dy, dz));
                                  });
      const double lay = layer ? layer[i] : std::max(0.0, std::round(dmin / dp - 1.0));
      surface[i] = lay < 0.5;
      if (surface[i] && curved)
        ratio[i] = surface_area_ratio(s, xs, walls, normal, i, (lay + 0.5) * dp);
    });
  }
}

}  // namespace

void wall_shear_stress(const System& s, BodyMask walls, BodyMask fluid, const WallShearParams& p,
                       double* wss) {
  const ParticleStore& st = s.store;
  for (const char* f : {"mass", "density", "viscous_velocity", "laplacian_norm"})
    VSPH_CHECK(st.has(f), "wall shear stress: field '" << f << "' missing (no fluid model?)");
  const double* x = st.real("position");
  const double* v = st.real("velocity");
  const double* rho = st.real("density");
  const double* m = st.real("mass");
  const double* vvis = st.real("viscous_velocity");
  const double* lnorm = st.real("laplacian_norm");
  const double* volume = st.has("volume") ? st.real("volume") : nullptr;
  const double* tau = st.has("sps_tau") ? st.real("sps_tau") : nullptr;
  const double dp = s.spacing, h = s.kernel.h;
  const size_t n = st.size();
  std::vector<double> nrm(3 * n, 0.0);
  std::vector<char> surface(n, 0);
  std::vector<double> ratio(n, 1.0);
  wall_surface(s, walls, fluid, p, nrm, surface, ratio);

  // Pass 2, per fluid particle j: the laminar friction force the wall particles exert on it,
  // exactly the wall terms of the fluid model's Lo & Shao (2002) viscosity with its no-slip
  // ghost velocities and Laplacian normalisation, f_j = m_j l_j sum_k s_jk (u_j - u_k^visc),
  // and D_j = sum of W_ij over the surface particles i that face j (the partition's norm).
  std::vector<double> fj(3 * n, 0.0), dj(n, 0.0);
  const double nu4 = 4.0 * p.viscosity / p.density, eta2 = 0.01 * h * h;
  for (size_t b = 0; b < st.bodies().size(); ++b) {
    if (!(fluid & body_bit(static_cast<int>(b)))) continue;
    const BodyRange& br = st.body(static_cast<int>(b));
    parallel_for(br.begin, br.end, [&](size_t j) {
      double f[3] = {0, 0, 0}, d = 0;
      s.grid.for_each_neighbour(
          x + 3 * j, x, walls, j, [&](size_t k, double dx, double dy, double dz, double r2) {
            const double r = std::sqrt(r2);
            const double sv = ViscosityLaminarLoShao2002::pair<double>(
                nu4, m[k], rho[j], rho[k], s.kernel.grad_factor(r) * r2, r2, eta2);
            for (int q = 0; q < 3; ++q) f[q] += sv * (v[3 * j + q] - vvis[3 * k + q]);
            // (dx, dy, dz) = x_j - x_k: j faces k when it lies in front of k's normal.
            if (surface[k] && dot(nrm.data() + 3 * k, dx, dy, dz) > 0.0) d += s.kernel.w(r);
          });
      for (int q = 0; q < 3; ++q) fj[3 * j + q] = m[j] * lnorm[j] * f[q];
      dj[j] = d;
    });
  }

  // Pass 3, per surface particle i: the friction it takes (pairwise forces are equal and
  // opposite, Monaghan 2005, Rep. Prog. Phys. 68, sec. 2.3), tau_i = -sum_j (W_ij / D_j) f_j
  // / A_i, plus the SPS traction; then the tangential part.
  for (size_t b = 0; b < st.bodies().size(); ++b) {
    if (!(walls & body_bit(static_cast<int>(b)))) continue;
    const BodyRange& br = st.body(static_cast<int>(b));
    parallel_for(br.begin, br.end, [&](size_t i) {
      double* out = wss + 3 * i;
      out[0] = out[1] = out[2] = 0.0;
      if (!surface[i]) return;
      const double* ni = nrm.data() + 3 * i;
      double F[3] = {0, 0, 0}, T[3] = {0, 0, 0}, tw = 0;
      s.grid.for_each_neighbour(
          x + 3 * i, x, fluid, i, [&](size_t j, double dx, double dy, double dz, double r2) {
            const double w = s.kernel.w(std::sqrt(r2));
            // (dx, dy, dz) = x_i - x_j.
            if (dj[j] > 0.0 && dot(ni, dx, dy, dz) < 0.0)
              for (int q = 0; q < 3; ++q) F[q] -= w / dj[j] * fj[3 * j + q];
            if (tau) {
              const double* t = tau + 6 * j;  // xx yy zz xy yz zx, tau/rho
              const double tn[3] = {t[0] * ni[0] + t[3] * ni[1] + t[5] * ni[2],
                                    t[3] * ni[0] + t[1] * ni[1] + t[4] * ni[2],
                                    t[5] * ni[0] + t[4] * ni[1] + t[2] * ni[2]};
              for (int q = 0; q < 3; ++q) T[q] += w * rho[j] * tn[q];
              tw += w;
            }
          });
      // volume / dp is the shell's area at the particle's centre; the stress is per area of the
      // lumen surface behind it.
      const double area = volume ? volume[i] / dp * ratio[i] : dp * dp;
      double tr[3];
      for (int q = 0; q < 3; ++q) tr[q] = F[q] / area + (tw > 0.0 ? T[q] / tw : 0.0);
      const double trn = dot(ni, tr[0], tr[1], tr[2]);
      for (int q = 0; q < 3; ++q) out[q] = tr[q] - trn * ni[q];
    });
  }
}

}  // namespace vsph::solver::fluid
