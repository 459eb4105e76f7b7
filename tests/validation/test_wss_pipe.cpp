// Local wall shear stress (fluid/wall_shear_stress.hpp) per wall particle on curved walls laid
// as the particles stage lays them (sph_case.hpp add_annular_pipe: fluid lattice, three layers
// of wall rings with normal, layer and volume), periodic along the axis, body-force driven,
// with DBC and with mDBC walls. Independent references:
// - Hagen-Poiseuille start-up from rest in a circular pipe (Szymanski 1932, J. Math. Pures
//   Appl. 11): tau_w(t) = rho F R / 2 [1 - sum_n 4 / l_n^2 exp(-l_n^2 nu t / R^2)], l_n the
//   zeros of J0; every wall particle is compared with it, not only the mean (the mean follows
//   from the momentum balance once the operator divides by the right area: it checks that).
// - Poiseuille flow in a concentric annulus (exact; e.g. White, Viscous Fluid Flow, 3rd ed.,
//   sec. 3-3): two different wall shears, |tau| = mu |du/dr| at r_in and r_out.
// - The operator on the exact pipe profile (no time stepping): the laminar part against
//   2 mu u_max / R, and the SPS part (Dalrymple & Rogers 2006, the default turbulence model)
//   against its value at the wall, rho (Cs dp)^2 (du/dr)^2 (at a no-slip wall |S| = |du/dr|).
// Tolerances: issue 5's WSS tolerance, 2 %, is the physical target for the mean and for each
// particle; where today's error is outside it the test asserts a tracked bound (today's
// measured error plus a margin, with the date) so a regression fails and an improvement shows.
// 8 particles per radius (8 across the annulus gap), the coarsest that resolves the profile.
// The fluid next to the wall is relaxed with the particles stage's own relax_near_wall, as in
// production: on the raw lattice the local errors were 2-3 times larger and did not shrink from
// 8 to 32 per radius. VALVESPH_WSS_STUDY=1 prints the resolution study of the report. About
// 90 s of CPU in all, the dynamic cases 15-25 s each.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "sph_case.hpp"
#include "valvesph/particle_gen/geometry.hpp"
#include "valvesph/particle_gen/lumen.hpp"
#include "wss_case.hpp"

using namespace vsph::solver;
namespace pgen = vsph::pgen;

namespace {

constexpr double kRho0 = 1000, kNu = 1e-6, kMu = kRho0 * kNu;

// The first n zeros of J0: Newton (J0' = -J1) from McMahon's estimate (k - 1/4) pi.
std::vector<double> j0_zeros(int n) {
  std::vector<double> z;
  for (int k = 1; k <= n; ++k) {
    double x = (k - 0.25) * M_PI;
    for (int it = 0; it < 20; ++it) x += std::cyl_bessel_j(0.0, x) / std::cyl_bessel_j(1.0, x);
    z.push_back(x);
  }
  return z;
}

// Start-up of pipe flow from rest under a body force F (Szymanski 1932), see the header.
struct PipeStartUp {
  double R, F;
  std::vector<double> l = j0_zeros(60);
  double u(double r, double t) const {
    const double q = r / R;
    double s = 1 - q * q;
    for (double ln : l)
      s -= 8 * std::cyl_bessel_j(0.0, ln * q) / (ln * ln * ln * std::cyl_bessel_j(1.0, ln)) *
           std::exp(-ln * ln * kNu * t / (R * R));
    return F * R * R / (4 * kNu) * s;
  }
  double tau(double t) const {
    double s = 1;
    for (double ln : l) s -= 4 / (ln * ln) * std::exp(-ln * ln * kNu * t / (R * R));
    return kRho0 * F * R / 2 * s;
  }
};

// Steady Poiseuille flow in the annulus a < r < b under a body force F (exact).
struct Annulus {
  double a, b, F;
  double u(double r) const {
    return F / (4 * kNu) * (b * b - r * r + (b * b - a * a) * std::log(r / b) / std::log(b / a));
  }
  double tau(double r) const {  // mu |du/dr|
    return kMu * F / (4 * kNu) * std::fabs(-2 * r + (b * b - a * a) / (r * std::log(b / a)));
  }
};

// A closed tube r = R, z0 < z < z1 (n facets around, m along), added to t; normals out of the
// tube (outward) or into it.
void add_tube(pgen::TriMesh& t, double R, double z0, double z1, int n, int m, bool outward) {
  const int base = static_cast<int>(t.points.size());
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i < n; ++i)
      t.points.emplace_back(R * std::cos(2 * M_PI * i / n), R * std::sin(2 * M_PI * i / n),
                            z0 + (z1 - z0) * j / m);
  const int c0 = static_cast<int>(t.points.size());
  t.points.emplace_back(0, 0, z0);
  t.points.emplace_back(0, 0, z1);
  auto id = [&](int i, int j) { return base + j * n + (i % n); };
  auto tri = [&](int a, int b, int c) {
    t.tris.push_back(outward ? std::array<int, 3>{a, b, c} : std::array<int, 3>{a, c, b});
  };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      tri(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      tri(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  for (int i = 0; i < n; ++i) {
    tri(c0, id(i + 1, 0), id(i, 0));
    tri(c0 + 1, id(i, m), id(i + 1, m));
  }
}

// The particles stage's near-wall relaxation of the fluid (pgen::relax_near_wall, its 40 steps)
// on an add_annular_pipe system: the lumen is the tube (minus the inner tube), the caps 3
// periods away; periodic in z, the fluid's images a period up and down are fixed neighbours,
// refreshed after each step.
void relax_pipe_fluid(System& s, double r_in, double r_out, double dp) {
  const double L = 9 * dp;
  pgen::TriMesh mesh;
  add_tube(mesh, r_out, -3 * L, 4 * L, 512, 7, true);
  if (r_in > 0) add_tube(mesh, r_in, -3 * L, 4 * L, 512, 7, false);
  const pgen::SurfaceIndex lumen(mesh);
  ParticleStore& st = s.store;
  double* x = st.real("position");
  const BodyRange& f = st.body("fluid");
  const BodyRange& w = st.body("wall");
  std::vector<pgen::Vec3> fluid, wall;
  std::vector<double> wv;
  for (size_t i = f.begin; i < f.end; ++i) fluid.emplace_back(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
  for (double shift : {0.0, -L, L})
    for (size_t i = w.begin; i < w.end; ++i) {
      wall.emplace_back(x[3 * i], x[3 * i + 1], x[3 * i + 2] + shift);
      wv.push_back(st.real("volume")[i]);
    }
  pgen::RelaxOptions o;
  o.dp = dp, o.h = 1.4 * dp, o.iterations = 1;
  for (int it = 0; it < 40; ++it) {
    std::vector<pgen::Vec3> images;
    for (const pgen::Vec3& p : fluid)
      for (double shift : {-L, L}) images.emplace_back(p.x(), p.y(), p.z() + shift);
    pgen::relax_near_wall(fluid, wall, wv, images, lumen, o);
    for (pgen::Vec3& p : fluid) p.z() -= L * std::floor(p.z() / L);
  }
  for (size_t i = f.begin; i < f.end; ++i)
    for (int a = 0; a < 3; ++a) x[3 * i + a] = fluid[i - f.begin][a];
}

std::vector<double> wall_shear(const System& s) { return testcase::wall_shear(s, kMu, kRho0); }

// Axial WSS of the facing (layer 0) wall particles of one wall (outer: r > r_mid) against
// tau_ref: mean, rms and worst relative error; cross: largest |circumferential| / tau_ref.
struct LocalWss {
  double mean = 0, rms = 0, worst = 0, cross = 0;
  int count = 0, zero = 0;
};

LocalWss local_wss(const System& s, const std::vector<double>& wss, bool outer, double r_mid,
                   double tau_ref) {
  const double* x = s.store.real("position");
  const int32_t* layer = s.store.ints("layer");
  const BodyRange& wr = s.store.body("wall");
  LocalWss o;
  for (size_t i = wr.begin; i < wr.end; ++i) {
    const double r = std::hypot(x[3 * i], x[3 * i + 1]);
    if (layer[i] != 0 || (r > r_mid) != outer) continue;
    const double* w = wss.data() + 3 * i;
    if (w[0] == 0.0 && w[1] == 0.0 && w[2] == 0.0) ++o.zero;
    const double e = w[2] / tau_ref - 1;
    o.mean += e, o.rms += e * e, o.worst = std::max(o.worst, std::fabs(e)), ++o.count;
    const double circ = (-x[3 * i + 1] * w[0] + x[3 * i] * w[1]) / r;
    o.cross = std::max(o.cross, std::fabs(circ / tau_ref));
  }
  o.mean /= o.count, o.rms = std::sqrt(o.rms / o.count);
  return o;
}

void print(const char* what, const LocalWss& o, double tau_ref) {
  std::printf(
      "%s: tau_ref %.5g Pa, %d wall particles (%d without a value): mean %+.4f, rms %.4f, "
      "worst %.4f, circumferential %.2e\n",
      what, tau_ref, o.count, o.zero, o.mean, o.rms, o.worst, o.cross);
}

// L2 error of the axial fluid velocity against u_ref(r).
double profile_error(const System& s, const std::function<double(double)>& u_ref) {
  const double* x = s.store.real("position");
  const double* v = s.store.real("velocity");
  const BodyRange& f = s.store.body("fluid");
  double e2 = 0, a2 = 0;
  for (size_t i = f.begin; i < f.end; ++i) {
    const double ua = u_ref(std::hypot(x[3 * i], x[3 * i + 1]));
    e2 += (v[3 * i + 2] - ua) * (v[3 * i + 2] - ua), a2 += ua * ua;
  }
  return std::sqrt(e2 / a2);
}

fluid::FluidParams water(const std::string& walls, double umax) {
  fluid::FluidParams p;
  p.eos.rho0 = kRho0;
  p.eos.c0 = 20 * umax;
  p.viscosity = kMu;
  p.terms.density_diffusion = "molteni2009";  // driving force is not hydrostatic
  p.wall_boundary = walls;
  return p;
}

// A pipe (r_in = 0) or annulus run from rest under F along z until t_end.
void run_from_rest(System& s, double r_in, double r_out, double dp, const std::string& walls,
                   double F, double umax, double t_end) {
  testcase::add_annular_pipe(s, r_in, r_out, dp, kRho0);
  relax_pipe_fluid(s, r_in, r_out, dp);
  s.gravity = {0, 0, F};
  s.add(std::make_unique<fluid::FluidModel>(water(walls, umax)));
  StepControl c;
  c.dt_max = 1.0;
  Symplectic integ(c);
  integ.setup(s);
  while (s.time < t_end - 1e-12) integ.step(s);
}

struct PipeResult {
  LocalWss wall;
  double profile = 0, tau_ref = 0;
};

// Hagen-Poiseuille from rest, `n` particles per radius, to t = 0.8 R^2 / nu (the start-up
// series is compared at that time: tau_w is then 0.7 % below steady).
PipeResult pipe_from_rest(int n, const std::string& walls) {
  const double R = 1e-3, dp = R / n, umax = 1e-3, F = 4 * kNu * umax / (R * R);
  const PipeStartUp ref{R, F};
  System s;
  run_from_rest(s, 0.0, R, dp, walls, F, umax, 0.8 * R * R / kNu);
  PipeResult o;
  o.tau_ref = ref.tau(s.time);
  o.wall = local_wss(s, wall_shear(s), true, 0.0, o.tau_ref);
  o.profile = profile_error(s, [&](double r) { return ref.u(r, s.time); });
  std::printf("pipe %s, %d per radius, t = %.3f R^2/nu: profile L2 %.4f\n", walls.c_str(), n,
              s.time * kNu / (R * R), o.profile);
  print("  wall shear", o.wall, o.tau_ref);
  return o;
}

// Upper bounds on one wall's |mean|, rms and worst relative error (LocalWss).
struct Bounds {
  double mean, rms, worst;
};

void expect_within(const LocalWss& w, const Bounds& b) {
  EXPECT_EQ(w.zero, 0);  // every facing wall particle carries a value
  EXPECT_LT(w.cross, 0.02);
  EXPECT_LT(std::fabs(w.mean), b.mean);
  EXPECT_LT(w.rms, b.rms);
  EXPECT_LT(w.worst, b.worst);
}

class WallTreatment : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(WallTreatment, HagenPoiseuilleLocalWallShear) {
  const PipeResult r = pipe_from_rest(8, GetParam());
  // Measured 2026-12-22 (DBC and mDBC alike): profile L2 1.57 % (issue 5: 2 %); WSS mean
  // +2.74 %, rms 2.89 %, worst 4.60 %, against issue 5's 2 %: tracked bounds. The mean is
  // mostly the lattice: 208 fluid particles per slice where the lumen holds 201 dp^2, so the
  // driving force is 3.5 % above rho F pi R^2 (it was -5.4 % before the operator divided by
  // the lumen surface's area, and rms 5.7 %, worst 11.1 % without the near-wall relaxation).
  EXPECT_LT(r.profile, 0.02);
  expect_within(r.wall, {0.032, 0.034, 0.052});
}

TEST_P(WallTreatment, AnnulusInnerAndOuterWallShear) {
  const double a = 0.5e-3, b = 1.5e-3, dp = (b - a) / 8, F = 4e-3;
  const Annulus ref{a, b, F};
  System s;
  // Steady: the slowest mode (k (b - a) = 3.097, the first zero of J0(ka) Y0(kb) - J0(kb) Y0(ka))
  // has decayed to 1e-5 of its start at t = 1.2 (b - a)^2 / nu.
  run_from_rest(s, a, b, dp, GetParam(), F, ref.u(0.5 * (a + b)), 1.2 * (b - a) * (b - a) / kNu);
  const std::vector<double> wss = wall_shear(s);
  const double e = profile_error(s, [&](double r) { return ref.u(r); });
  std::printf("annulus %s, 8 across the gap, r_in / r_out = 1/3: profile L2 %.4f\n",
              GetParam().c_str(), e);
  const LocalWss in = local_wss(s, wss, false, 0.5 * (a + b), ref.tau(a));
  const LocalWss out = local_wss(s, wss, true, 0.5 * (a + b), ref.tau(b));
  print("  inner wall", in, ref.tau(a));
  print("  outer wall", out, ref.tau(b));
  // Measured 2026-12-22 (DBC and mDBC alike), against issue 5's 2 %: profile L2 4.32 %
  // (tracked bound; the fluid slips at both walls); inner wall mean -3.23 %, rms 3.25 %, worst
  // 3.80 % (tracked bounds); outer wall mean -1.42 %, rms 1.58 % (within 2 %), worst 2.69 %
  // (tracked bound). The lattice holds 1.5 % less fluid than the lumen (396 per slice for
  // 402 dp^2). Before the operator divided by the lumen surface's area the means were
  // +13.4 % and -4.0 %: a WSS that ignores the walls' curvature fails here.
  EXPECT_LT(e, 0.048);
  expect_within(in, {0.036, 0.036, 0.043});
  expect_within(out, {0.02, 0.02, 0.031});
}

INSTANTIATE_TEST_SUITE_P(Walls, WallTreatment, ::testing::Values("dbc", "mdbc"));

namespace {

// The exact Hagen-Poiseuille profile u = u_max (1 - r^2 / R^2) set on the pipe's fluid, no
// body force, one evaluation of the fluid model (n per radius), then the wall shear.
std::vector<double> exact_profile_wss(System& s, double umax, bool sps, int n = 8) {
  const double R = 1e-3, dp = R / n;
  testcase::add_annular_pipe(s, 0.0, R, dp, kRho0);
  relax_pipe_fluid(s, 0.0, R, dp);
  fluid::FluidParams p = water("dbc", umax);
  p.terms.density_diffusion = "none";
  p.terms.sps = sps;
  s.add(std::make_unique<fluid::FluidModel>(p));
  Symplectic integ;
  integ.setup(s);
  testcase::set_fluid_velocity(
      s, 2, [&](const double* x) { return umax * (1 - (x[0] * x[0] + x[1] * x[1]) / (R * R)); });
  integ.evaluate(s);
  return wall_shear(s);
}

// The resolution study of the report (about 10 min of CPU, not in ctest's run): with
// VALVESPH_WSS_STUDY=1 OperatorOnTheExactProfile also prints these cases.
void resolution_study() {
  const double R = 1e-3, umax = 1e-3, tau_ref = 2 * kMu * umax / R;
  for (int n : {8, 12, 16, 24, 32}) {
    System s;
    const LocalWss w = local_wss(s, exact_profile_wss(s, umax, false, n), true, 0.0, tau_ref);
    std::printf("exact profile, %d per radius: ", n);
    print("", w, tau_ref);
  }
  for (int n : {8, 12, 16}) pipe_from_rest(n, "dbc");
}

}  // namespace

TEST(PipeWss, OperatorOnTheExactProfile) {
  if (std::getenv("VALVESPH_WSS_STUDY")) resolution_study();
  const double R = 1e-3, umax = 1e-3, tau_ref = 2 * kMu * umax / R;
  System s;
  const LocalWss w = local_wss(s, exact_profile_wss(s, umax, false), true, 0.0, tau_ref);
  print("operator on the exact pipe profile, 8 per radius", w, tau_ref);
  // The operator hands the walls the fluid model's wall friction (momentum conservation, see
  // test_poiseuille.cpp), so this measures the discrete friction of the exact profile. Issue
  // 5's 2 % not met: a tracked band around today's mean (-8.28 %, 2026-12-22; -4.9 % in the
  // flat channel), so a change either way fails and is seen, and a tracked bound on the worst
  // (11.6 %). On the raw lattice (no near-wall relaxation) it was -20.6 %, worst 30.9 %, and
  // did not converge (-16 to -18 % at 12 to 32 per radius).
  EXPECT_EQ(w.zero, 0);
  EXPECT_GT(w.mean, -0.10);
  EXPECT_LT(w.mean, -0.065);
  EXPECT_LT(w.worst, 0.13);
}

TEST(PipeWss, SpsPartOnTheExactProfile) {
  // u_max 1.11 m/s (Re_R = 1110): the SPS wall stress rho (Cs dp)^2 g^2 is half the laminar
  // mu g, g = 2 u_max / R; Cs = 0.12 and dl = dp as the solver sets them.
  const double R = 1e-3, dp = R / 8, umax = 1.11, g = 2 * umax / R;
  const double tau_lam = kMu * g, tau_sps = kRho0 * std::pow(0.12 * dp, 2) * g * g;
  System lam, sps;
  const std::vector<double> wl = exact_profile_wss(lam, umax, false);
  const std::vector<double> ws = exact_profile_wss(sps, umax, true);
  // The SPS part per particle: the two systems hold the same particles in the same order.
  std::vector<double> part(ws.size());
  for (size_t i = 0; i < ws.size(); ++i) part[i] = ws[i] - wl[i];
  const LocalWss total = local_wss(sps, ws, true, 0.0, tau_lam + tau_sps);
  const LocalWss only = local_wss(sps, part, true, 0.0, tau_sps);
  std::printf("SPS on the exact profile: laminar %.5g Pa, SPS %.5g Pa at the wall\n", tau_lam,
              tau_sps);
  print("  total", total, tau_lam + tau_sps);
  print("  SPS part", only, tau_sps);
  // The momentum the fluid model's SPS term takes from the walls: the SPS sum of the fluid's
  // accelerations (fluid-fluid pairs cancel), against what the operator reports. Today it is
  // zero (the SPS pair term skips wall neighbours), so at steady state the laminar friction
  // alone balances the driving force and the operator's SPS part comes on top of it.
  auto axial_force = [](const System& q) {
    const double* a = q.store.real("acceleration");
    const double* m = q.store.real("mass");
    double f = 0;
    for (size_t i = q.store.body("fluid").begin; i < q.store.body("fluid").end; ++i)
      f += m[i] * a[3 * i + 2];
    return f;
  };
  const double area = 2 * M_PI * R * 9 * dp;
  std::printf("  SPS force of the walls on the fluid %.3g N; operator's SPS part x area %.3g N\n",
              axial_force(sps) - axial_force(lam), -(only.mean + 1) * tau_sps * area);
  // The SPS part is the Shepard average of the fluid's tau n, 1-2 dp from the wall, where the
  // velocity gradient is also low (the wall's ghost velocities). Target 5 % (ours: the
  // Smagorinsky stress is itself an O(dp^2) model term) not met: a tracked band around
  // today's mean (-26.8 %, 2026-12-22; -43.9 % on the raw lattice) and a bound on the worst
  // (28.9 %).
  EXPECT_GT(only.mean, -0.29);
  EXPECT_LT(only.mean, -0.245);
  EXPECT_LT(only.worst, 0.31);
}
