// Reversing flow through a velocity inlet (Tafuni et al. 2018 buffers, refilled by columns,
// with the characteristic density term): a 2-D channel (plane Poiseuille geometry, dynamic-
// boundary walls, 10 particles across, 26 dp of fluid between 4 dp buffers) and a fixed-
// pressure outlet.
// 1. Plug inflow U(t) = U0 (0.5 + sin(2 pi t / T)) after a smooth start, reversed for a third
//    of each cycle (peak backflow -U0 / 2), Re = U0 H / nu = 1.
// 2. Womersley profile (alpha = 3.96) of U0 (1 + sin(2 pi t / T)): the mean never reverses,
//    the wall rows do (to -0.08 U0, late deceleration), as in the physiological case; Re = 10.
// Checks per cycle after the first (which fills the channel's compressibility), as the forward
// channel validation does: mass balance in - out - accumulated within 1 % of the net inflow
// (issue 5), in = rho0 H int U dt, out = the mass flux through the outlet buffer, accumulated =
// change of the lumen mass (fluid + buffers weighted by depth); the inlet buffer keeps at least
// three quarters of its particles and is full again at the end of the cycle; the outlet flow,
// averaged over a tenth of the cycle around the forward and the reversed peaks, within 5 % of
// the peak inflow of the imposed one (a tolerance of ours: at c0 the channel's compliance,
// 0.3 % density for the largest pressure drop, delays the outlet by L / c0 = 3 ms).
// The background pressure p0 = 10 Pa is three times the largest suction at the inlet (viscous
// 12 mu U L / H^2 plus inertial rho L dU/dt, 3.2 Pa): the fluid must stay in compression or
// the tensile instability tears it off a reversing inlet.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "../validation/sph_case.hpp"
#include "valvesph/solver/boundary/open_boundary_model.hpp"

using namespace vsph::solver;
using namespace vsph::solver::boundary;

namespace {

constexpr int kN = 10;
constexpr double kH = 1e-3, kDp = kH / kN, kL = 30 * kDp, kD = 4 * kDp, kRho0 = 1000;

struct Channel {
  System s;
  OpenBoundaryModel* ob = nullptr;
  Symplectic integ;
  int inb = -1, outb = -1;
};

// The channel with inlet condition `in`; c0, the kinematic viscosity nu, background pressure
// p0 (the outlet imposes the fluid's rest pressure, SPH pressure p0).
std::unique_ptr<Channel> channel(const OpeningCondition& in, double c0, double nu, double p0) {
  auto c = std::make_unique<Channel>();
  System& s = c->s;
  testcase::init_store(s);  // fluid 0, wall 1
  c->inb = s.store.add_body("inlet_buffer", "fluid", {{"depth", kD}});
  c->outb = s.store.add_body("outlet_buffer", "fluid", {{"depth", kD}});
  s.store.add_int("opening_id", 1, "1");
  testcase::add_lattice(s, 0, {kD, 0, 0}, {kL - kD, kH, kDp}, kDp);
  testcase::add_lattice(s, 1, {0, -3 * kDp, 0}, {kL, 0, kDp}, kDp);
  testcase::add_lattice(s, 1, {0, kH, 0}, {kL, kH + 3 * kDp, kDp}, kDp);
  testcase::add_lattice(s, c->inb, {0, 0, 0}, {kD, kH, kDp}, kDp);
  const size_t first_out = s.store.size();
  testcase::add_lattice(s, c->outb, {kL - kD, 0, 0}, {kL, kH, kDp}, kDp);
  for (size_t i = first_out; i < s.store.size(); ++i) s.store.ints("opening_id")[i] = 1;
  s.store.add_real("mass", 1, "kg");
  std::fill_n(s.store.real("mass"), s.store.size(), kRho0 * kDp * kDp);  // per unit depth
  const double zc = 0.5 * kDp;
  // Area pi (H/2)^2: the Womersley profile's radius is the half-width (s = 1 at the walls).
  const double area = M_PI * 0.25 * kH * kH;
  s.store.attributes["openings"] = {{{"name", "in"},
                                     {"kind", "inlet"},
                                     {"centre", {0, kH / 2, zc}},
                                     {"normal", {-1, 0, 0}},
                                     {"area", area},
                                     {"diameter", kH}},
                                    {{"name", "out"},
                                     {"kind", "outlet"},
                                     {"centre", {kL, kH / 2, zc}},
                                     {"normal", {1, 0, 0}},
                                     {"area", area},
                                     {"diameter", kH}}};
  Domain d;
  d.lo = {-6 * kDp, -3 * kDp, 0};
  d.hi = {kL + 6 * kDp, kH + 3 * kDp, kDp};
  s.spacing = kDp;
  s.configure(d, 1.4 * kDp, 2);
  fluid::FluidParams fp;
  fp.terms.sps = false;  // laminar only (the case default adds SPS)
  fp.eos.rho0 = kRho0;
  fp.eos.c0 = c0;
  fp.viscosity = nu * kRho0;
  fp.eos.p0 = p0;
  fp.terms.density_diffusion = "molteni2009";
  OpenBoundaryParams bp;
  bp.eos = fp.eos;
  OpeningCondition out;
  out.pressure = 0.0;
  bp.conditions = {{"in", in}, {"out", out}};
  c->ob = static_cast<OpenBoundaryModel*>(&s.add(std::make_unique<OpenBoundaryModel>(bp)));
  s.add(std::make_unique<fluid::FluidModel>(fp));
  StepControl sc;
  sc.dt_max = 1.0;
  c->integ = Symplectic(sc);
  c->integ.setup(s);
  return c;
}

// Mass flux (kg/s per unit depth) out through the outlet buffer: sum m v.n / D.
double outflux(const Channel& c) {
  const BodyRange& b = c.s.store.body(c.outb);
  const double* v = c.s.store.real("velocity");
  const double* m = c.s.store.real("mass");
  double q = 0;
  for (size_t i = b.begin; i < b.end; ++i) q += m[i] * v[3 * i] / kD;
  return q;
}

// Imposed inflow mass over [a, b]: rho0 H int U dt (Simpson, fine steps).
double imposed(const std::function<double(double)>& U, double a, double b) {
  const int n = 2000;
  double sum = 0;
  for (int k = 0; k <= n; ++k) {
    const double t = a + (b - a) * k / n;
    sum += (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2)) * U(t);
  }
  return kRho0 * kH * sum * (b - a) / (3.0 * n);
}

struct Cycle {
  double in = 0, out = 0, acc = 0;  // kg/m
  size_t min_inlet = 0, inlet_at_end = 0;
  // Outlet and imposed flows (m/s, per unit H) averaged over the two phase windows.
  double out_w[2] = {0, 0}, in_w[2] = {0, 0};
};

// Runs `cycles` cycles of period T with the mean inflow U and reports each one; the windows
// are the phases [w - 0.05, w + 0.05] T for w in `windows`.
std::vector<Cycle> run(Channel& c, const std::function<double(double)>& U, double T, int cycles,
                       const double (&windows)[2]) {
  std::vector<Cycle> res;
  System& s = c.s;
  double q_prev = outflux(c);
  for (int k = 0; k < cycles; ++k) {
    Cycle cy;
    const double t0 = s.time, M0 = c.ob->lumen_mass(s);
    cy.min_inlet = s.store.body(c.inb).size();
    double wt[2] = {0, 0};
    while (s.time < (k + 1) * T - 1e-12) {
      c.integ.step(s);
      const double q = outflux(c);
      cy.out += 0.5 * (q + q_prev) * s.dt;  // trapezoid in time
      q_prev = q;
      cy.min_inlet = std::min(cy.min_inlet, s.store.body(c.inb).size());
      const double ph = s.time / T - k;
      for (int w = 0; w < 2; ++w)
        if (std::fabs(ph - windows[w]) <= 0.05) {
          cy.out_w[w] += q / (kRho0 * kH) * s.dt;
          cy.in_w[w] += U(s.time) * s.dt;
          wt[w] += s.dt;
        }
    }
    for (int w = 0; w < 2; ++w) cy.out_w[w] /= wt[w], cy.in_w[w] /= wt[w];
    cy.in = imposed(U, t0, s.time);
    cy.acc = c.ob->lumen_mass(s) - M0;
    cy.inlet_at_end = s.store.body(c.inb).size();
    const TransferTally& ti = c.ob->states()[0].tally;
    std::printf(
        "cycle %d [%.3f, %.3f] s: in %.5g out %.5g accumulated %.5g kg/m: balance error "
        "%.4f %%; inlet buffer min %zu, end %zu of %d; outlet flow %.4g / %.4g m/s (imposed "
        "%.4g / %.4g) at phases %.2f / %.2f; inlet totals: created %ld deleted %ld to fluid %ld "
        "to buffer %ld\n",
        k, t0, s.time, cy.in, cy.out, cy.acc, 100 * (cy.in - cy.out - cy.acc) / cy.in, cy.min_inlet,
        cy.inlet_at_end, 4 * kN, cy.out_w[0], cy.out_w[1], cy.in_w[0], cy.in_w[1], windows[0],
        windows[1], ti.n_created, ti.n_deleted, ti.n_to_fluid, ti.n_to_buffer);
    res.push_back(cy);
  }
  return res;
}

// The checks of the header comment for cycles 1 .. n - 1; peak: the largest inflow (m/s).
void check(const std::vector<Cycle>& cycles, double peak) {
  for (size_t k = 1; k < cycles.size(); ++k) {
    const Cycle& cy = cycles[k];
    EXPECT_LT(std::fabs(cy.in - cy.out - cy.acc), 0.01 * cy.in) << "cycle " << k;
    EXPECT_GE(cy.min_inlet, static_cast<size_t>(3 * kN)) << "cycle " << k;
    EXPECT_EQ(cy.inlet_at_end, static_cast<size_t>(4 * kN)) << "cycle " << k;
    for (int w = 0; w < 2; ++w)
      EXPECT_NEAR(cy.out_w[w], cy.in_w[w], 0.05 * peak) << "cycle " << k << ", window " << w;
  }
}

std::function<double(double)> smooth_start(std::function<double(double)> U, double t_ramp) {
  return [U, t_ramp](double t) {
    return (t < t_ramp ? 0.5 * (1 - std::cos(M_PI * t / t_ramp)) : 1.0) * U(t);
  };
}

constexpr double kU0 = 0.01, kT = 0.1, kC0 = 0.95, kP0 = 10.0;

}  // namespace

TEST(ChannelBackflow, ReversingPlugInflowKeepsMassBalanceAndBuffer) {
  auto U = smooth_start([](double t) { return kU0 * (0.5 + std::sin(2 * M_PI * t / kT)); }, 0.05);
  OpeningCondition in;
  in.type = OpeningCondition::Type::Velocity;
  in.velocity = U;
  auto c = channel(in, kC0, 1e-5, kP0);
  const auto cycles = run(*c, U, kT, 3, {0.25, 0.75});
  EXPECT_LT(cycles[2].in_w[1], -0.45 * kU0);  // the inflow does reverse
  EXPECT_LT(cycles[2].out_w[1], 0.0);         // and so does the outflow
  check(cycles, 1.5 * kU0);
}

TEST(ChannelBackflow, WomersleyInflowWithWallBackflowSurvives) {
  const double nu = 1e-6;
  // Periodic from t = 0 (the profile's harmonics are those of one cycle): no smooth start.
  auto U = [](double t) { return kU0 * (1 + std::sin(2 * M_PI * t / kT)); };
  OpeningCondition in;
  in.type = OpeningCondition::Type::Velocity;
  in.velocity = U;
  in.profile = "womersley";
  // Radius H / 2 (the openings' area pi H^2 / 4): alpha = (H / 2) sqrt(2 pi / (T nu)) = 3.96.
  in.womersley = std::make_shared<inflow::WomersleyProfile>(U, kT, 0.5 * kH, kRho0, nu * kRho0, 8);
  EXPECT_NEAR(in.womersley->alpha(1), 3.96, 0.01);
  auto c = channel(in, kC0, nu, kP0);  // its setup normalises the profile over the zone
  // The imposed mean: the profile's own (its truncated series, exactly U here).
  const auto wom = in.womersley;
  auto mean = [wom](double t) { return wom->mean(t); };
  // The wall rows (s = 0.9) reverse while the mean stays forward.
  double wall_min = 1e9, mean_min = 1e9;
  for (int k = 0; k < 100; ++k) {
    const double t = kT * 0.01 * k;
    wall_min = std::min(wall_min, wom->velocity(0.9, t));
    mean_min = std::min(mean_min, mean(t));
  }
  std::printf("imposed over a cycle: wall rows min %.4g m/s, mean min %.4g m/s\n", wall_min,
              mean_min);
  EXPECT_LT(wall_min, -0.05 * kU0);
  EXPECT_GT(mean_min, -1e-9);
  const auto cycles = run(*c, mean, kT, 2, {0.25, 0.75});
  check(cycles, 2 * kU0);
}
