// The fluid model's vectorised pair loop against a direct double-precision sum of every term
// over for_each_neighbour (continuity, pressure, Monaghan artificial viscosity, Lo & Shao laminar
// viscosity with the walls' no-slip velocity and the Laplacian normalisation, SPS stress, Fourtakas
// / Molteni diffusion, fixed walls' continuity), on a jittered block of fluid over a wall with
// random velocities and densities. Tolerances: 1e-10 of the largest value in double (only the
// summation order differs), 1e-4 in float (pair arithmetic in float, single-precision epsilon 6e-8
// times ~170 pairs of both signs). The direct sum takes the model's own sps_tau and pressure
// fields: the velocity gradient, the SPS stress and the EOS behind them are checked against
// closed forms in test_sps_analytic.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "valvesph/solver/fluid/fluid_model.hpp"
#include "valvesph/solver/integrator.hpp"

using namespace vsph::solver;

namespace {

System block(double dp) {
  System s;
  s.store.add_body("fluid", "fluid");
  s.store.add_body("wall", "boundary");
  s.store.add_real("position", 3, "m");
  s.store.add_real("velocity", 3, "m/s");
  s.store.add_real("density", 1, "kg/m^3");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> fl, wl;
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i) {
        const double x = (i + 0.5) * dp, y = (j + 0.5) * dp, z = (k + 0.5) * dp;
        if (k < 2)
          wl.insert(wl.end(), {x, y, z});
        else
          fl.insert(fl.end(),
                    {x + 0.1 * dp * u(rng), y + 0.1 * dp * u(rng), z + 0.1 * dp * u(rng)});
      }
  for (int b = 0; b < 2; ++b) {
    const std::vector<double>& p = b == 0 ? fl : wl;
    const size_t first = s.store.append(b, p.size() / 3);
    std::copy(p.begin(), p.end(), s.store.real("position") + 3 * first);
    for (size_t i = first; i < first + p.size() / 3; ++i) {
      for (int c = 0; c < 3; ++c) s.store.real("velocity")[3 * i + c] = b == 0 ? 0.3 * u(rng) : 0.0;
      s.store.real("density")[i] = 1000.0 * (1.0 + 0.01 * u(rng));
    }
  }
  Domain d;
  d.lo = {-0.2 * dp, -0.2 * dp, -0.2 * dp};
  d.hi = {10.2 * dp, 10.2 * dp, 12.2 * dp};
  s.spacing = dp;
  s.configure(d, 1.4 * dp);
  s.gravity = {0, 0, -9.81};
  return s;
}

struct Direct {
  std::vector<double> acc, drho;
};

// Every term of fluid_model.cpp written out per pair in double.
Direct direct(const System& s, const fluid::FluidParams& p) {
  const ParticleStore& st = s.store;
  const size_t n = st.size();
  const double *x = st.real("position"), *v = st.real("velocity"), *rho = st.real("density"),
               *pr = st.real("pressure"), *m = st.real("mass"), *tau = st.real("sps_tau");
  const int32_t* body = st.ints(ParticleStore::kBodyField);
  const double h = s.kernel.h, eta2 = 0.01 * h * h, nu4 = 4.0 * p.viscosity / p.eos.rho0;
  const double B = p.eos.B(), gam = p.eos.gamma, k2dhc0 = 2.0 * p.terms.delta * h * p.eos.c0;
  Direct out{std::vector<double>(3 * n, 0.0), std::vector<double>(n, 0.0)};
  // Walls' no-slip velocity (Adami et al. 2012): 2 u_w - sum_f u_f W / sum_f W.
  std::vector<double> w(3 * n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    if (body[i] == 0) continue;
    double sw = 0, su[3] = {0, 0, 0};
    s.grid.for_each_neighbour(x + 3 * i, x, body_bit(0), i,
                              [&](size_t j, double, double, double, double r2) {
                                const double wk = s.kernel.w(std::sqrt(r2));
                                sw += wk;
                                for (int c = 0; c < 3; ++c) su[c] += wk * v[3 * j + c];
                              });
    for (int c = 0; c < 3; ++c) w[3 * i + c] = 2.0 * v[3 * i + c] - (sw > 0 ? su[c] / sw : 0.0);
  }
  for (size_t i = 0; i < n; ++i) {
    const bool fi = body[i] == 0;
    double a[3] = {0, 0, 0}, l[3] = {0, 0, 0}, dr = 0, dd = 0, tr = 0;
    s.grid.for_each_neighbour(
        x + 3 * i, x, fi ? kAllBodies : body_bit(0), i,
        [&](size_t j, double dx, double dy, double dz, double r2) {
          const bool fj = body[j] == 0;
          const double F = s.kernel.grad_factor(std::sqrt(r2)), g[3] = {F * dx, F * dy, F * dz};
          const double u[3] = {v[3 * i] - v[3 * j], v[3 * i + 1] - v[3 * j + 1],
                               v[3 * i + 2] - v[3 * j + 2]};
          const double Vj = m[j] / rho[j], ug = u[0] * g[0] + u[1] * g[1] + u[2] * g[2];
          dr += Vj * ug;
          if (!fi) return;
          double sp = -Vj * (pr[i] + pr[j]) / rho[i];
          const double ux = std::min(0.0, u[0] * dx + u[1] * dy + u[2] * dz);
          sp += m[j] * p.terms.alpha * h * p.eos.c0 * ux / ((r2 + eta2) * 0.5 * (rho[i] + rho[j]));
          const double sv = m[j] * nu4 * F * r2 / ((rho[i] + rho[j]) * (r2 + eta2));
          tr -= Vj * F * r2 * r2 / (r2 + eta2);
          double t[6] = {0, 0, 0, 0, 0, 0};
          if (fj)
            for (int c = 0; c < 6; ++c)
              t[c] = m[j] * (tau[6 * i + c] / rho[i] + tau[6 * j + c] / rho[j]);
          const int T[3][3] = {{0, 3, 5}, {3, 1, 4}, {5, 4, 2}};  // xx yy zz xy yz zx
          for (int c = 0; c < 3; ++c) {
            const double wj = fj ? v[3 * j + c] : w[3 * j + c];
            l[c] += sv * (v[3 * i + c] - wj);
            a[c] += sp * g[c] + t[T[c][0]] * g[0] + t[T[c][1]] * g[1] + t[T[c][2]] * g[2];
          }
          if (fj) {
            // Fourtakas et al. 2019: the hydrostatic density difference rho0 [(1 + e)^(1/gamma)
            // - 1], e = rho0 g.x_ji / B, to second order in e as the model has it.
            const double e =
                -p.eos.rho0 * (s.gravity[0] * dx + s.gravity[1] * dy + s.gravity[2] * dz) / B;
            const double dh = p.terms.density_diffusion == "fourtakas2019"
                                  ? p.eos.rho0 * (e / gam - (gam - 1.0) * e * e / (2.0 * gam * gam))
                                  : 0.0;
            dd -= k2dhc0 * ((rho[j] - rho[i]) - dh) * F * Vj;
          }
        });
    out.drho[i] = rho[i] * dr + dd;
    if (!fi) continue;
    const double ln = (tr > 2.4 && tr < 3.6) ? 3.0 / tr : 1.0;
    for (int c = 0; c < 3; ++c) out.acc[3 * i + c] = a[c] + ln * l[c] + s.gravity[c];
  }
  return out;
}

void compare(bool single, const std::string& diffusion, double tol) {
  const double dp = 1e-3;
  System s = block(dp);
  fluid::FluidParams p;
  p.eos.rho0 = 1000, p.eos.c0 = 20;
  p.viscosity = 0.05;  // large, so the laminar term is not negligible
  p.terms.alpha = 0.1;
  p.terms.sps = true;
  p.terms.density_diffusion = diffusion;
  p.single_precision = single;
  s.add(std::make_unique<fluid::FluidModel>(p));
  TimeIntegrator integ;
  integ.setup(s);
  integ.evaluate(s);
  const Direct want = direct(s, p);
  const double* acc = s.store.real("acceleration");
  const double* drho = s.store.real("density_rate");
  const BodyRange& f = s.store.body("fluid");
  double amax = 0, rmax = 0, aerr = 0, rerr = 0;
  for (size_t i = 0; i < s.store.size(); ++i) {
    rmax = std::max(rmax, std::abs(want.drho[i]));
    rerr = std::max(rerr, std::abs(drho[i] - want.drho[i]));
    if (i < f.begin || i >= f.end) continue;
    for (int c = 0; c < 3; ++c) {
      amax = std::max(amax, std::abs(want.acc[3 * i + c]));
      aerr = std::max(aerr, std::abs(acc[3 * i + c] - want.acc[3 * i + c]));
    }
  }
  EXPECT_GT(amax, 10.0);
  EXPECT_GT(rmax, 100.0);
  EXPECT_LT(aerr, tol * amax) << "largest acceleration " << amax;
  EXPECT_LT(rerr, tol * rmax) << "largest density rate " << rmax;
}

}  // namespace

TEST(FluidPairs, DoubleMatchesDirectSumFourtakas) { compare(false, "fourtakas2019", 1e-10); }
TEST(FluidPairs, DoubleMatchesDirectSumMolteni) { compare(false, "molteni2009", 1e-10); }
TEST(FluidPairs, FloatMatchesDirectSum) { compare(true, "fourtakas2019", 1e-4); }
