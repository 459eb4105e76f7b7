// Open boundaries in a 2-D channel (plane Poiseuille geometry, dynamic-boundary walls): a plug
// inflow imposed in the inlet buffer with a pulsatile mean U(t) = U0 (1 + 0.4 sin(2 pi t / T))
// (after a smooth start) and a fixed pressure in the outlet buffer (Tafuni et al. 2018).
// Checks, per cycle after the first: mass balance in - out - accumulated within 1 % of the
// inflow (issue 5), with in = rho0 H int U dt (the imposed flow), out = the mass flux through
// the outlet buffer, accumulated = change of the lumen mass (fluid + buffers weighted by
// depth). At Re = U0 H / nu = 1 and Womersley number 1.25 the flow is nearly quasi-steady, so the
// profile near the outlet must have developed from the plug towards the Poiseuille shape
// 6 y (H - y) / H^2 (normalised by its mean): L2 error within 5 % (a tolerance of ours at 10
// particles across; the plug is 45 % off).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "sph_case.hpp"
#include "valvesph/solver/boundary/open_boundary_model.hpp"

using namespace vsph::solver;
using namespace vsph::solver::boundary;

TEST(ChannelOpenBoundaries, MassBalancePerCycleAndDevelopedProfile) {
  const int N = 10;
  const double H = 1e-3, dp = H / N, L = 30 * dp, D = 4 * dp, rho0 = 1000, nu = 1e-5;
  const double U0 = 0.01, T = 0.1, t_ramp = 0.05;
  System s;
  testcase::init_store(s);  // fluid 0, wall 1
  const int inb = s.store.add_body("inlet_buffer", "fluid", {{"depth", D}});
  const int outb = s.store.add_body("outlet_buffer", "fluid", {{"depth", D}});
  s.store.add_int("opening_id", 1, "1");
  testcase::add_lattice(s, 0, {D, 0, 0}, {L - D, H, dp}, dp);
  testcase::add_lattice(s, 1, {0, -3 * dp, 0}, {L, 0, dp}, dp);
  testcase::add_lattice(s, 1, {0, H, 0}, {L, H + 3 * dp, dp}, dp);
  testcase::add_lattice(s, inb, {0, 0, 0}, {D, H, dp}, dp);
  const size_t first_out = s.store.size();
  testcase::add_lattice(s, outb, {L - D, 0, 0}, {L, H, dp}, dp);
  for (size_t i = first_out; i < s.store.size(); ++i) s.store.ints("opening_id")[i] = 1;
  s.store.add_real("mass", 1, "kg");
  std::fill_n(s.store.real("mass"), s.store.size(), rho0 * dp * dp);  // per unit depth
  const double zc = 0.5 * dp;
  s.store.attributes["openings"] = {{{"name", "in"},
                                     {"kind", "inlet"},
                                     {"centre", {0, H / 2, zc}},
                                     {"normal", {-1, 0, 0}},
                                     {"area", H},
                                     {"diameter", H}},
                                    {{"name", "out"},
                                     {"kind", "outlet"},
                                     {"centre", {L, H / 2, zc}},
                                     {"normal", {1, 0, 0}},
                                     {"area", H},
                                     {"diameter", H}}};
  Domain d;
  d.lo = {-6 * dp, -3 * dp, 0};
  d.hi = {L + 6 * dp, H + 3 * dp, dp};
  s.spacing = dp;
  s.configure(d, 1.4 * dp, 2);

  auto U = [&](double t) {
    const double ramp = t < t_ramp ? 0.5 * (1 - std::cos(M_PI * t / t_ramp)) : 1.0;
    return U0 * ramp * (1 + 0.4 * std::sin(2 * M_PI * t / T));
  };
  fluid::FluidParams fp;
  fp.terms.sps = false;  // laminar only (the case default adds SPS)
  fp.eos.rho0 = rho0;
  fp.eos.c0 = 10 * 1.5 * 1.4 * U0;  // 10 x the largest centre-line speed
  fp.viscosity = nu * rho0;
  fp.terms.density_diffusion = "molteni2009";
  OpenBoundaryParams bp;
  bp.eos = fp.eos;
  OpeningCondition in, out;
  in.type = OpeningCondition::Type::Velocity;
  in.velocity = U;
  out.pressure = 0.0;
  bp.conditions = {{"in", in}, {"out", out}};
  auto* ob = static_cast<OpenBoundaryModel*>(&s.add(std::make_unique<OpenBoundaryModel>(bp)));
  s.add(std::make_unique<fluid::FluidModel>(fp));
  StepControl c;
  c.dt_max = 1.0;
  Symplectic integ(c);
  integ.setup(s);

  // Mass flux (kg/s per unit depth) through the outlet buffer: sum m v.n / D.
  auto outflux = [&]() {
    const BodyRange& b = s.store.body(outb);
    const double* v = s.store.real("velocity");
    const double* m = s.store.real("mass");
    double q = 0;
    for (size_t i = b.begin; i < b.end; ++i) q += m[i] * v[3 * i] / D;
    return q;
  };
  // Imposed inflow mass over [a, b]: rho0 H int U dt (Simpson, fine steps).
  auto imposed = [&](double a, double b) {
    const int n = 2000;
    double sum = 0;
    for (int k = 0; k <= n; ++k) {
      const double t = a + (b - a) * k / n;
      sum += (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2)) * U(t);
    }
    return rho0 * H * sum * (b - a) / (3.0 * n);
  };
  double out_mass = 0, q_prev = outflux();
  for (int cycle = 0; cycle < 3; ++cycle) {
    const double t0 = s.time, M0 = ob->lumen_mass(s);
    out_mass = 0;
    const double deleted0 = ob->states()[1].tally.deleted;
    while (s.time < (cycle + 1) * T - 1e-12) {
      integ.step(s);
      const double q = outflux();
      out_mass += 0.5 * (q + q_prev) * s.dt;  // trapezoid in time
      q_prev = q;
    }
    const double in_mass = imposed(t0, s.time), acc = ob->lumen_mass(s) - M0;
    const double counted = ob->states()[1].tally.deleted - deleted0;
    const double err = (in_mass - out_mass - acc) / in_mass;
    std::printf(
        "cycle %d [%.3f, %.3f] s: in %.5g out %.5g (counted at the plane %.5g) "
        "accumulated %.5g kg/m: balance error %.4f %%\n",
        cycle, t0, s.time, in_mass, out_mass, counted, acc, 100 * err);
    if (cycle == 0) continue;  // the start-up cycle fills the channel's compressibility
    EXPECT_LT(std::fabs(err), 0.01) << "cycle " << cycle;
    // Whole particles leave at the plane: within one column of particles of the flux.
    EXPECT_NEAR(counted, out_mass, 1.5 * N * rho0 * dp * dp) << "cycle " << cycle;
  }

  // Profile near the outlet (x in [L - D - 10 dp, L - D - 2 dp]) against Poiseuille's shape.
  std::map<long, std::pair<double, int>> rows;
  const BodyRange& f = s.store.body("fluid");
  const double* x = s.store.real("position");
  const double* v = s.store.real("velocity");
  for (size_t i = f.begin; i < f.end; ++i) {
    if (x[3 * i] < L - D - 10 * dp || x[3 * i] > L - D - 2 * dp) continue;
    const long k = std::lround(x[3 * i + 1] / dp - 0.5);
    if (k < 0 || k >= N) continue;
    rows[k].first += v[3 * i], rows[k].second++;
  }
  ASSERT_EQ(rows.size(), static_cast<size_t>(N));
  double mean = 0;
  for (auto& [k, r] : rows) mean += r.first / r.second / N;
  double e2 = 0, a2 = 0, p2 = 0;
  for (auto& [k, r] : rows) {
    const double y = (k + 0.5) * dp, shape = 6 * y * (H - y) / (H * H);
    const double u = r.first / r.second / mean;
    e2 += (u - shape) * (u - shape), a2 += shape * shape, p2 += (1 - shape) * (1 - shape);
  }
  std::printf("outlet-side profile vs Poiseuille shape: L2 error %.4f (plug %.4f)\n",
              std::sqrt(e2 / a2), std::sqrt(p2 / a2));
  EXPECT_LT(std::sqrt(e2 / a2), 0.05);
}
