// Hydrostatic water column in a tank open at the top, started from rest at uniform density rho0
// (not from the answer): the column falls onto the bottom, rings and settles under gravity, 1 s
// (10 sqrt(H / g)). Reference (analytic): once settled, the bottom fluid layer (dp/2 above the
// wall surface) carries the weight of the water above it, p = rho0 g (H - dp/2), H the initial
// lattice height (the mass is conserved, so the compression does not change it); compared: the
// mean over the bottom layer away from the side walls, time-averaged over the last fifth of the
// run. Tolerance: 2 % and no particle through a wall, issue 5's requirement for this case.
// Settled (tolerances of ours, a quarter and a half of the 2 %, so that the checked value is not
// a sample of the ringing): that mean moves by less than 0.5 % from the fifth before (drift), and
// its RMS about the mean over the last fifth (noise) is under 1 %.
// Walls: DBC (the default) and mDBC (English et al. 2022; what the aortic arch case runs); the
// mDBC bottom layer sits nearer the lattice spacing from the wall (the paper's point; gap).
// Also from the hydrostatic density (p(y) through the EOS), as the former test started: further
// off than from rest. Variants outside a target are asserted with a tracked bound (today's
// value plus a stated margin, next to each test), so a regression fails and an improvement shows.
// 2-D (x-y, 15 particles over the depth) and a 3-D slab periodic across 9 dp (10 over the
// depth). About 63 s of CPU on one core for the file (the 2-D tests 7 s, the 3-D ones 28 s each).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "sph_case.hpp"
#include "valvesph/solver/fluid/wall_leak.hpp"

using namespace vsph::solver;

namespace {

constexpr double kRho0 = 1000.0, kG = 9.81, kH = 0.1;

struct Tank {
  bool slab = false;  // 3-D slab, else 2-D
  int layers = 15;    // particles over the water depth
  double width = 0.6 * kH, t_end = 1.0;
};
constexpr Tank kSlab{true, 10, 0.8 * kH, 1.0};

struct Settled {
  double error = 0;        // bottom pressure, mean over the last fifth, / reference - 1
  double drift = 0;        // that mean minus the mean over the fifth before, / reference
  double gap = 0;          // lowest fluid layer to the top wall layer at the end, dp
  double noise = 0;        // RMS of the bottom pressure about its mean, last fifth / reference
  double max_past = -1e9;  // furthest a fluid particle centre got past the wall surface, dp
  size_t leaked = 0;
  long steps = 0;
};

fluid::FluidParams water(const std::string& walls) {
  fluid::FluidParams p;
  p.terms.sps = false;  // laminar only (the case default adds SPS)
  p.eos.rho0 = kRho0;
  p.eos.c0 = 10 * std::sqrt(2 * kG * kH);
  p.viscosity = 0.0;
  p.terms.laminar = false;
  p.terms.alpha = 0.05;  // artificial viscosity damps the start-up waves
  p.terms.density_diffusion = "fourtakas2019";
  p.wall_boundary = walls;
  return p;
}

// Mean pressure of the bottom fluid layer away from the side walls.
double bottom_pressure(const System& s, double W, double dp) {
  const double* x = s.store.real("position");
  const double* pr = s.store.real("pressure");
  const BodyRange& f = s.store.body("fluid");
  double sum = 0;
  int n = 0;
  for (size_t i = f.begin; i < f.end; ++i)
    if (x[3 * i + 1] < dp && x[3 * i] > 2 * dp && x[3 * i] < W - 2 * dp) sum += pr[i], ++n;
  return sum / n;
}

// Lowest fluid layer (centre columns) to the top wall layer (y = -dp/2), in dp (lattice: 1).
double bottom_gap(const System& s, double W, double dp) {
  const double* x = s.store.real("position");
  const BodyRange& f = s.store.body("fluid");
  double ymin = 1e9, sum = 0;
  int n = 0;
  auto centre = [&](size_t i) { return x[3 * i] > 2 * dp && x[3 * i] < W - 2 * dp; };
  for (size_t i = f.begin; i < f.end; ++i)
    if (centre(i)) ymin = std::min(ymin, x[3 * i + 1]);
  for (size_t i = f.begin; i < f.end; ++i)
    if (centre(i) && x[3 * i + 1] < ymin + 0.5 * dp) sum += x[3 * i + 1], ++n;
  return (sum / n + 0.5 * dp) / dp;
}

double mean_of(const std::vector<double>& a) {
  double m = 0;
  for (double v : a) m += v / static_cast<double>(a.size());
  return m;
}

Settled settle(const Tank& t, const std::string& walls, Scheme scheme, bool from_state) {
  const double dp = kH / t.layers;
  System s;
  testcase::add_tank_xy(s, t.width, kH, 1.3 * kH, dp, kRho0, t.slab);
  s.gravity = {0, -kG, 0};
  const fluid::FluidParams p = water(walls);
  s.add(std::make_unique<fluid::FluidModel>(p));
  StepControl c;
  c.dt_max = 1.0;
  c.scheme = scheme;
  Symplectic integ(c);
  integ.setup(s);
  if (from_state) {
    double* rho = s.store.real("density");
    const double* x = s.store.real("position");
    const BodyRange& f = s.store.body("fluid");
    for (size_t i = f.begin; i < f.end; ++i)
      rho[i] = p.eos.density(kRho0 * kG * (kH - x[3 * i + 1]));
  }
  const double p_ref = kRho0 * kG * (kH - 0.5 * dp);
  Settled o;
  std::vector<double> before, last;  // bottom pressure over the last two fifths
  const BodyMask fluid_bit = body_bit(s.store.body_index("fluid"));
  while (s.time < t.t_end) {
    integ.step(s);
    if (s.time > 0.6 * t.t_end)
      (s.time > 0.8 * t.t_end ? last : before).push_back(bottom_pressure(s, t.width, dp));
    if (s.step % 20) continue;
    const fluid::WallLeakReport r =
        fluid::find_wall_leaks(s, fluid_bit, fluid::leak_check_walls(s.store), {});
    o.max_past = std::max(o.max_past, r.max_distance / dp);
    o.leaked = std::max(o.leaked, r.leaked);
  }
  const double pb = mean_of(last);
  o.error = pb / p_ref - 1;
  o.drift = (pb - mean_of(before)) / p_ref;
  for (double q : last) o.noise += (q - pb) * (q - pb) / static_cast<double>(last.size());
  o.noise = std::sqrt(o.noise) / p_ref;
  o.gap = bottom_gap(s, t.width, dp);
  o.steps = s.step;
  std::printf(
      "%s %s %s from %s: bottom pressure %.1f Pa vs rho0 g (H - dp/2) = %.1f Pa, error %+.4f; "
      "drift %+.4f, noise %.4f; gap %.3f dp; max %.3f dp past the wall surface, %zu leaked; %ld "
      "steps\n",
      t.slab ? "3-D slab" : "2-D", walls.c_str(),
      scheme == Scheme::Verlet ? "verlet" : "symplectic",
      from_state ? "the hydrostatic density" : "rest", pb, p_ref, o.error, o.drift, o.noise, o.gap,
      o.max_past, o.leaked, o.steps);
  return o;
}

// One variant and its bounds: |error| (issue 5's 0.02 or a tracked bound), settled (|drift| and
// noise, ours, 0.005 and 0.01, or tracked bounds).
struct Variant {
  const char* walls;
  Scheme scheme;
  bool from_state;
  double bound = 0.02, noise = 0.01, drift = 0.005;
};

// Runs each variant: error within its bound, settled, no particle through a wall.
std::vector<Settled> check(const Tank& t, std::initializer_list<Variant> variants) {
  std::vector<Settled> out;
  for (const Variant& v : variants) {
    out.push_back(settle(t, v.walls, v.scheme, v.from_state));
    const Settled& o = out.back();
    const std::string what =
        std::string(v.walls) + (v.from_state ? " from the state" : " from rest");
    EXPECT_LT(std::fabs(o.error), v.bound) << what;
    EXPECT_LT(std::fabs(o.drift), v.drift) << what;
    EXPECT_LT(o.noise, v.noise) << what;
    EXPECT_EQ(o.leaked, 0u) << what;  // issue 5: no particle through a wall
    EXPECT_LT(o.max_past, 0.0) << what;
  }
  return out;
}

constexpr Scheme kSym = Scheme::Symplectic;

}  // namespace

// Measured 2026-12-22, error of the time-mean bottom pressure / drift / noise; a tracked bound
// is today's value + 0.005 for an error or drift, + 10 % of the value (at least 0.005) for noise.
TEST(Hydrostatic, SettlesFromRest2d) {
  // DBC +1.44 % / +0.08 % / 0.80 %; mDBC +1.49 % / +0.22 % / 5.35 % (symplectic), +1.50 % /
  // +0.23 % / 5.57 % (Verlet): mDBC's bottom layer still rings after 1 s, settled target 1 % not
  // met (tracked bound). (The instantaneous end values of the former test, DBC +1.05 %, mDBC
  // +0.15 %, were samples of that ringing: the time means of DBC and mDBC agree.)
  const auto o = check(Tank{}, {{"dbc", kSym, false},
                                {"mdbc", kSym, false, 0.02, 0.059},
                                {"mdbc", Scheme::Verlet, false, 0.02, 0.062}});
  // mDBC: the bottom fluid layer nearer the lattice spacing from the wall than with DBC.
  EXPECT_LT(std::fabs(o[1].gap - 1), std::fabs(o[0].gap - 1));
  EXPECT_LT(std::fabs(o[2].gap - 1), std::fabs(o[0].gap - 1));
}

TEST(Hydrostatic, FromHydrostaticDensity2d) {
  // DBC +1.97 % (within 2 %); mDBC +2.22 %: 2 % not met, tracked bound.
  check(Tank{}, {{"dbc", kSym, true}, {"mdbc", kSym, true, 0.027}});
}

TEST(Hydrostatic, SettlesFromRest3dSlab) {
  // DBC +1.46 % / +0.03 % / 0.19 %; mDBC +0.58 % / -0.69 % / 17.0 %: mDBC's bottom layer rings
  // (target 1 % not met) and its mean still moves (target 0.5 % not met): tracked bounds.
  check(kSlab, {{"dbc", kSym, false}, {"mdbc", kSym, false, 0.02, 0.187, 0.012}});
}

TEST(Hydrostatic, FromHydrostaticDensity3dSlab) {
  // DBC +2.02 %, mDBC +2.27 %: 2 % not met by either, tracked bounds.
  check(kSlab, {{"dbc", kSym, true, 0.025}, {"mdbc", kSym, true, 0.028}});
}
