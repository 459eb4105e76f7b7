// SPS turbulence (Dalrymple & Rogers 2006) and the Tait EOS on analytic fields, through the
// fluid model as the solver runs it (h = 1.4 dp, the schema's default; C_s = 0.12, C_I = 0.0066).
// Independent references, written out here from the papers, not from the code:
//  - the velocity gradient of a linear field u = A x is A exactly;
//  - the stress (Dalrymple & Rogers 2006 eq. 11 with nu_t = (C_s dl)^2 |S|, |S| = sqrt(2 S:S)):
//    shear u = (g y, 0, 0): S_xy = g / 2, |S| = g, tau_xy / rho = (C_s dl g)^2,
//      tau_aa / rho = -(2/3) C_I dl^2 g^2;
//    pure strain u = (e x, -e y, 0): |S| = 2 e, tau_xx / rho = 4 (C_s dl e)^2 - (8/3) C_I (dl e)^2,
//      tau_yy / rho = -4 (C_s dl e)^2 - (8/3) C_I (dl e)^2, tau_zz / rho = -(8/3) C_I (dl e)^2;
//  - the SPS force (1/rho) div tau on a quadratic shear u = (a y^2, 0, 0), y > 0: S_xy = a y,
//    |S| = 2 a y, tau_xy / rho = 4 (C_s dl a)^2 y^2, tau_aa / rho = -(8/3) C_I (dl a)^2 y^2, so
//    (1/rho) div tau = (8 (C_s dl a)^2 y, -(16/3) C_I (dl a)^2 y, 0) (uniform density);
//  - Tait (Monaghan 1994): p = c0^2 rho0 / gamma [(rho / rho0)^gamma - 1] + p0.
// Particles are those of a regular lattice whose kernel support (2h) lies inside the block.
// Tolerances: the SPH gradient is not renormalised, so on a lattice it carries the kernel's
// discrete second-moment error (measured 0.86 %); physical target 2 % on G (a 2 % change of C_s,
// well inside the 0.1-0.2 range of published Smagorinsky constants); the stress is quadratic in G,
// hence 4 % (measured 1.7 %); the force adds the divergence's own lattice error, hence 5 %
// (measured 2.55 % for both parts on 2026-12-22; a 7.5 % change of the closed form fails it). The
// EOS is a closed form: 1e-12 relative. A 10 %-jittered lattice (particles after some flow) is a
// tracked bound: see the test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "valvesph/solver/fluid/fluid_model.hpp"
#include "valvesph/solver/integrator.hpp"

using namespace vsph::solver;

namespace {

constexpr double kDp = 1e-3, kH = 1.4 * kDp;
constexpr int kN = 14;

// An n^3 fluid lattice (jitter in dp) moving with u = A x; densities rho(i).
System lattice(const double A[9], double jitter, int n = kN) {
  System s;
  s.store.add_body("fluid", "fluid");
  s.store.add_real("position", 3, "m");
  s.store.add_real("velocity", 3, "m/s");
  s.store.add_real("density", 1, "kg/m^3");
  const size_t first = s.store.append(0, n * n * n);
  double* x = s.store.real("position") + 3 * first;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i, x += 3) {
        const int c[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) x[a] = (c[a] + 0.5 + jitter * u(rng)) * kDp;
      }
  const double* p = s.store.real("position");
  double* v = s.store.real("velocity");
  for (size_t n = 0; n < s.store.size(); ++n)
    for (int a = 0; a < 3; ++a)
      v[3 * n + a] =
          A[3 * a] * p[3 * n] + A[3 * a + 1] * p[3 * n + 1] + A[3 * a + 2] * p[3 * n + 2];
  std::fill_n(s.store.real("density"), s.store.size(), 1060.0);
  Domain d;
  d.lo = {-kDp, -kDp, -kDp};
  d.hi = {(n + 1) * kDp, (n + 1) * kDp, (n + 1) * kDp};
  s.spacing = kDp;
  s.configure(d, kH);
  return s;
}

bool interior(const double* x) {
  for (int a = 0; a < 3; ++a)
    if (x[a] < 2.0 * kH + kDp || x[a] > kN * kDp - 2.0 * kH - kDp) return false;
  return true;
}

fluid::FluidParams params() {
  fluid::FluidParams p;
  p.eos.rho0 = 1060, p.eos.c0 = 10, p.eos.p0 = 500;
  p.terms.sps = true;
  return p;
}

// The fluid model's sps_tau (tau / rho, xx yy zz xy yz zx) against `want` at interior
// particles: the largest error relative to the largest |want|.
double stress_error(const double A[9], double jitter, const double want[6]) {
  System s = lattice(A, jitter);
  s.add(std::make_unique<fluid::FluidModel>(params()));
  TimeIntegrator integ;
  integ.setup(s);
  integ.evaluate(s);
  const double* tau = s.store.real("sps_tau");
  const double* x = s.store.real("position");
  double scale = 0, err = 0;
  for (int q = 0; q < 6; ++q) scale = std::max(scale, std::abs(want[q]));
  size_t n = 0;
  for (size_t i = 0; i < s.store.size(); ++i) {
    if (!interior(x + 3 * i)) continue;
    ++n;
    for (int q = 0; q < 6; ++q) err = std::max(err, std::abs(tau[6 * i + q] - want[q]));
  }
  EXPECT_GT(n, 200u);
  return err / scale;
}

// The SPH velocity gradient against A at interior particles, relative to max |A|.
double gradient_error(const double A[9], double jitter) {
  System s = lattice(A, jitter);
  s.add(std::make_unique<fluid::FluidModel>(params()));
  TimeIntegrator integ;
  integ.setup(s);
  integ.evaluate(s);
  const ParticleStore& st = s.store;
  std::vector<double> G(9 * st.size());
  SoaPositions xs;
  xs.assign(st.real("position"), st.size());
  fluid::velocity_gradient(s.grid, s.kernel, xs, st.real("velocity"), st.real("mass"),
                           st.real("density"), 0, st.size(), kAllBodies, G.data());
  const double* x = st.real("position");
  double scale = 0, err = 0;
  for (int q = 0; q < 9; ++q) scale = std::max(scale, std::abs(A[q]));
  for (size_t i = 0; i < st.size(); ++i)
    if (interior(x + 3 * i))
      for (int q = 0; q < 9; ++q) err = std::max(err, std::abs(G[9 * i + q] - A[q]));
  return err / scale;
}

const double kCs = 0.12, kCi = 0.0066, kG = 50.0;  // shear rate / strain rate, 1/s
const double kShear[9] = {0, kG, 0, 0, 0, 0, 0, 0, 0};
const double kStrain[9] = {kG, 0, 0, 0, -kG, 0, 0, 0, 0};

}  // namespace

TEST(SpsAnalytic, VelocityGradientOfShearAndStrainOnALattice) {
  const double es = gradient_error(kShear, 0.0), ee = gradient_error(kStrain, 0.0);
  EXPECT_LT(es, 0.02) << "shear: largest |G - A| / |A|";
  EXPECT_LT(ee, 0.02) << "strain: largest |G - A| / |A|";
  std::printf("velocity gradient error: shear %.4f, strain %.4f\n", es, ee);
}

TEST(SpsAnalytic, StressOfShearAndStrainAgainstTheClosedForm) {
  const double l2 = kDp * kDp;
  const double shear[6] = {-2.0 / 3 * kCi * l2 * kG * kG,
                           -2.0 / 3 * kCi * l2 * kG * kG,
                           -2.0 / 3 * kCi * l2 * kG * kG,
                           kCs * kCs * l2 * kG * kG,
                           0,
                           0};
  const double iso = 8.0 / 3 * kCi * l2 * kG * kG, dev = 4 * kCs * kCs * l2 * kG * kG;
  const double strain[6] = {dev - iso, -dev - iso, -iso, 0, 0, 0};
  const double es = stress_error(kShear, 0.0, shear), ee = stress_error(kStrain, 0.0, strain);
  EXPECT_LT(es, 0.04) << "shear: largest |tau - tau_exact| / |tau_exact|";
  EXPECT_LT(ee, 0.04) << "strain: largest |tau - tau_exact| / |tau_exact|";
  std::printf("SPS stress error: shear %.4f, strain %.4f\n", es, ee);
}

TEST(SpsAnalytic, JitteredLatticeGradientTrackedBound) {
  // Tracked bound: measured 6.8 % (shear and strain) on 2026-12-22, bound 8 %; physical target
  // 2 % (header) not met: the unrenormalised gradient is not first-order consistent off-lattice.
  const double es = gradient_error(kShear, 0.1), ee = gradient_error(kStrain, 0.1);
  std::printf("velocity gradient error, 10 %% jitter: shear %.4f, strain %.4f\n", es, ee);
  EXPECT_LT(es, 0.08);
  EXPECT_LT(ee, 0.08);
}

TEST(SpsAnalytic, ForceOfAQuadraticShearAgainstTheClosedForm) {
  // A 22^3 lattice: the particles checked have full supports whose own particles have full
  // supports (4h + dp from every face). Laminar viscosity off; uniform density, so the pressure
  // term cancels on the lattice and the acceleration is the SPS term alone.
  const int n = 22;
  const double a = 3000.0;  // u = a y^2: shear rate 2 a y, about 60 1/s mid-block
  const double zero[9] = {};
  System s = lattice(zero, 0.0, n);
  const double* x = s.store.real("position");
  double* v = s.store.real("velocity");
  for (size_t i = 0; i < s.store.size(); ++i) v[3 * i] = a * x[3 * i + 1] * x[3 * i + 1];
  fluid::FluidParams p = params();
  p.terms.laminar = false;
  s.add(std::make_unique<fluid::FluidModel>(p));
  TimeIntegrator integ;
  integ.setup(s);
  integ.evaluate(s);
  const double* acc = s.store.real("acceleration");
  x = s.store.real("position");
  const double margin = 4.0 * kH + kDp, l2a2 = kDp * kDp * a * a;
  double err[3] = {}, scale[3] = {};  // per component: largest error, largest |want|
  size_t count = 0;
  for (size_t i = 0; i < s.store.size(); ++i) {
    bool deep = true;
    for (int q = 0; q < 3; ++q)
      deep = deep && x[3 * i + q] > margin && x[3 * i + q] < n * kDp - margin;
    if (!deep) continue;
    const double y = x[3 * i + 1];
    const double want[3] = {8 * kCs * kCs * l2a2 * y, -16.0 / 3 * kCi * l2a2 * y, 0.0};
    for (int q = 0; q < 3; ++q) {
      scale[q] = std::max(scale[q], std::abs(want[q]));
      err[q] = std::max(err[q], std::abs(acc[3 * i + q] - want[q]));
    }
    ++count;
  }
  ASSERT_GT(count, 100u);
  std::printf(
      "SPS force error over %zu particles: x %.4f, y %.4f (of each component's largest), "
      "z %.3g m/s^2\n",
      count, err[0] / scale[0], err[1] / scale[1], err[2]);
  EXPECT_LT(err[0] / scale[0], 0.05);  // the deviatoric part, C_s
  EXPECT_LT(err[1] / scale[1], 0.05);  // the isotropic part, C_I
  EXPECT_LT(err[2], 1e-3 * scale[0]);
}

TEST(SpsAnalytic, TaitPressureFromGivenDensities) {
  const double shear[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  System s = lattice(shear, 0.0);
  double* rho0 = s.store.real("density");
  for (size_t i = 0; i < s.store.size(); ++i) rho0[i] = 1060.0 * (0.97 + 0.06 * (i % 13) / 12.0);
  const fluid::FluidParams p = params();
  s.add(std::make_unique<fluid::FluidModel>(p));
  TimeIntegrator integ;
  integ.setup(s);
  integ.evaluate(s);
  const double* pr = s.store.real("pressure");
  const double* rho = s.store.real("density");  // after setup: the store's fields moved
  const double B = 10.0 * 10.0 * 1060.0 / 7.0;
  for (size_t i = 0; i < s.store.size(); ++i) {
    const double want = B * (std::pow(rho[i] / 1060.0, 7.0) - 1.0) + 500.0;
    ASSERT_NEAR(pr[i], want, 1e-12 * B) << "particle " << i << ", rho " << rho[i];
  }
}
