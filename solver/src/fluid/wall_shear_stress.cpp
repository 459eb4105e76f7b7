#include "valvesph/solver/fluid/wall_shear_stress.hpp"

#include <cmath>

#include "valvesph/solver/parallel.hpp"

namespace vsph::solver::fluid {

void wall_shear_stress(const System& s, BodyMask walls, BodyMask fluid, const WallShearParams& p,
                       double* wss) {
  const ParticleStore& st = s.store;
  const double* x = st.real("position");
  const double* v = st.real("velocity");
  const double* rho = st.real("density");
  const double* normal = st.has("normal") ? st.real("normal") : nullptr;
  const int32_t* layer = st.has("layer") ? st.ints("layer") : nullptr;
  const double* tau = st.has("sps_tau") ? st.real("sps_tau") : nullptr;
  const double dp = s.spacing;
  for (size_t b = 0; b < st.bodies().size(); ++b) {
    if (!(walls & body_bit(static_cast<int>(b)))) continue;
    const BodyRange& br = st.body(static_cast<int>(b));
    parallel_for(br.begin, br.end, [&](size_t i) {
      double* out = wss + 3 * i;
      out[0] = out[1] = out[2] = 0.0;
      // Direction to the fluid: the kernel-weighted centroid of the fluid neighbours.
      double c[3] = {0, 0, 0}, wsum = 0;
      int count = 0;
      s.grid.for_each_neighbour(x + 3 * i, x, fluid, i,
                                [&](size_t, double dx, double dy, double dz, double r2) {
                                  double w = s.kernel.w(std::sqrt(r2));
                                  c[0] -= w * dx, c[1] -= w * dy, c[2] -= w * dz;
                                  wsum += w;
                                  ++count;
                                });
      if (count < p.min_neighbours) return;
      double n[3];
      double cl = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
      if (cl <= 0.0) return;
      if (normal) {
        const double* nn = normal + 3 * i;
        double sgn = (nn[0] * c[0] + nn[1] * c[1] + nn[2] * c[2]) >= 0.0 ? 1.0 : -1.0;
        for (int k = 0; k < 3; ++k) n[k] = sgn * nn[k];
      } else {
        for (int k = 0; k < 3; ++k) n[k] = c[k] / cl;
      }
      // Wall surface offset: (layer + 1/2) dp in front of this particle.
      double dmin = 1e300;
      if (!layer)
        s.grid.for_each_neighbour(x + 3 * i, x, fluid, i,
                                  [&](size_t, double dx, double dy, double dz, double) {
                                    dmin = std::min(dmin, -(n[0] * dx + n[1] * dy + n[2] * dz));
                                  });
      const double lay = layer ? layer[i] : std::max(0.0, std::round(dmin / dp - 1.0));
      if (lay > 0.5) return;  // only the layer that faces the fluid carries the wall surface
      const double off = 0.5 * dp;
      // Weighted least squares u_t(d) = a d + b d^2 (no-slip: u_t(0) = wall velocity).
      double S2 = 0, S3 = 0, S4 = 0, R1[3] = {0, 0, 0}, R2[3] = {0, 0, 0}, T[3] = {0, 0, 0};
      const double* vw = v + 3 * i;
      s.grid.for_each_neighbour(
          x + 3 * i, x, fluid, i, [&](size_t j, double dx, double dy, double dz, double r2) {
            double d = -(n[0] * dx + n[1] * dy + n[2] * dz) - off;
            if (d <= 0.0) return;
            double w = s.kernel.w(std::sqrt(r2));
            double u[3] = {v[3 * j] - vw[0], v[3 * j + 1] - vw[1], v[3 * j + 2] - vw[2]};
            double un = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
            for (int k = 0; k < 3; ++k) u[k] -= un * n[k];
            S2 += w * d * d, S3 += w * d * d * d, S4 += w * d * d * d * d;
            for (int k = 0; k < 3; ++k) R1[k] += w * d * u[k], R2[k] += w * d * d * u[k];
            if (tau) {
              const double* t = tau + 6 * j;  // xx yy zz xy yz zx, tau/rho
              double tn[3] = {t[0] * n[0] + t[3] * n[1] + t[5] * n[2],
                              t[3] * n[0] + t[1] * n[1] + t[4] * n[2],
                              t[5] * n[0] + t[4] * n[1] + t[2] * n[2]};
              for (int k = 0; k < 3; ++k) T[k] += w * rho[j] * tn[k];
            }
          });
      double det = S2 * S4 - S3 * S3;
      double a[3] = {0, 0, 0};
      if (std::fabs(det) > 1e-6 * S2 * S4) {
        for (int k = 0; k < 3; ++k) a[k] = (R1[k] * S4 - R2[k] * S3) / det;
      } else if (S2 > 0.0) {
        for (int k = 0; k < 3; ++k) a[k] = R1[k] / S2;  // one distance only: linear fit
      }
      double ts[3] = {T[0] / wsum, T[1] / wsum, T[2] / wsum};
      double tsn = ts[0] * n[0] + ts[1] * n[1] + ts[2] * n[2];
      for (int k = 0; k < 3; ++k) out[k] = p.viscosity * a[k] + (ts[k] - tsn * n[k]);
    });
  }
}

}  // namespace vsph::solver::fluid
