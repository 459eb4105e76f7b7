// Oscillating cantilever plate (Gray, Monaghan & Swift 2001, CMAME 190; numbers in
// shared/reference/README.md), in units of its thickness t: length 10 t, clamped over 3 t, first
// mode kL = 1.875. Independent reference: Euler-Bernoulli plate theory in plane strain,
// omega^2 = E t^2 k^4 / (12 rho (1 - nu^2)) (the plate is periodic across its width, started in
// its first mode at a tip amplitude of 0.1 t: the linear regime). Period = twice the time of the
// tip's first zero crossing. At L/t = 10 shear and rotary inertia lower the theory's frequency
// by about 1 %, inside the tolerances below.
//
// PeriodConvergesToPlateTheory (Gray's material, E 2 MPa, nu 0.3975, rho 1000; cubic lattice,
// h = 1.3 dp, no viscosity): 4, 5, 6, 7 and 8 layers (+28.4, +19.2, +13.6, +10.5, +8.4 % on
// 22 Dec 2026), least-squares fit T = T_inf + C (dp/t)^p through the five (power_law_fit.hpp).
// Asserted: T_inf within 3 % of theory (issue 6's tolerance), every run within 0.5 % of theory of
// the fitted law (a sixth of that tolerance: runs that do not follow one power law cannot pass;
// today 0.18 %), the order p in [1.5, 2.5] (around the order 2 of a kernel gradient corrected to
// first-order consistency, Bonet & Lok 1999; today 1.82), and each finer run closer.
//
// ProductionLeafletSheet: the sheet the mitral cases run (production_leaflet.hpp, read from
// examples/mitral_008: 3 layers through 1 mm, columns 0.5 mm apart, h 0.7 mm, E 1.5 MPa,
// nu 0.49, artificial viscosity alpha 1, hourglass control off). Tracked bound: measured
// +168.1 % on 22 Dec 2026 (bending stiffness (T/T_theory)^-2 = 0.14 of theory), asserted below
// +175 % (margin 3 % of the ratio T / T_theory); the physical target, 3 % (issue 6), is not
// met. The phantom's sheet (1 mm columns, h 1.4 mm) does not swing back within 8 theory periods
// (next to no bending stiffness, test_clamped_patch.cpp), so it is printed, not asserted.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "power_law_fit.hpp"
#include "production_leaflet.hpp"
#include "structure_fixtures.hpp"
#include "valvesph/structure/solid_stepper.hpp"
#include "valvesph/structure/tlsph_reference.hpp"

using namespace vsph::structure;
using namespace vsph::structure::testing;

namespace {

// Gray et al. 2001's plate in units of its thickness t: length 10 t, clamped over 3 t.
constexpr double kLength = 10.0, kClamp = 3.0, kKL = 1.875;

// Euler-Bernoulli plate in plane strain: omega^2 = E t^2 k^4 / (12 rho (1 - nu^2)), k L = 1.875.
double plate_theory_period(const NeoHookean& m, double t) {
  const double k = kKL / (kLength * t), nu = m.poisson_ratio;
  const double w2 = m.youngs_modulus * t * t * std::pow(k, 4) / (12.0 * m.density * (1 - nu * nu));
  return 2.0 * std::numbers::pi / std::sqrt(w2);
}

// First-mode shape of a clamped-free beam, 1 at the tip (Gray et al. 2001 initial velocity).
double mode_shape(double x, double L) {
  const double k = kKL / L, M = std::sin(kKL) + std::sinh(kKL), N = std::cos(kKL) + std::cosh(kKL);
  auto f = [&](double s) {
    return M * (std::cos(k * s) - std::cosh(k * s)) - N * (std::sin(k * s) - std::sinh(k * s));
  };
  return f(x) / f(L);
}

struct PlateRun {
  double period = 0.0, theory = 0.0;
  size_t particles = 0, steps = 0;
};

// The plate on `sheet`, periodic across its width (4 columns), started in its first mode with
// a tip amplitude of 0.1 t; period = twice the time of the tip's first zero crossing.
PlateRun run_plate(const SheetLattice& sheet, SolidModel model) {
  const double t = sheet.thickness, ds = sheet.spacing, dz = sheet.layer_gap();
  const double L = kLength * t;
  const int nx = int(std::lround((kLength + kClamp) * t / ds)), nw = 4;
  EXPECT_GT(nw * ds, 2.0 * sheet.h) << "periodic width within the kernel support";
  SolidBody b;
  for (int k = 0; k < nw; ++k)
    for (int j = 0; j < sheet.layers; ++j)
      for (int i = 0; i < nx; ++i) {
        const Vec3 X((i + 0.5) * ds - kClamp * t, (j + 0.5) * dz - 0.5 * t, (k + 0.5) * ds);
        b.add(X, ds * ds * dz, model.material.density * ds * ds * dz, 0, X.x() < 0.0);
      }
  model.kernel = WendlandC2(sheet.h);
  model.configure();
  build_reference(b, model.kernel, {Vec3(0, 0, nw * ds), Vec3(0, 0, -nw * ds)});
  PlateRun r;
  r.theory = plate_theory_period(model.material, t);
  const double tip_speed = 0.1 * t * 2.0 * std::numbers::pi / r.theory;
  for (size_t i = 0; i < b.size(); ++i)
    if (!b.fixed[i]) b.v[i] = Vec3(0, tip_speed * mode_shape(b.X[i].x(), L), 0);
  std::vector<size_t> tip;  // the last column, averaged over the thickness
  for (size_t i = 0; i < b.size(); ++i)
    if (b.X[i].x() > L - ds) tip.push_back(i);
  auto tip_y = [&] {
    double y = 0;
    for (size_t i : tip) y += b.x[i].y() - b.X[i].y();
    return y / double(tip.size());
  };
  r.particles = b.size();
  const double dt = sheet_dt(model, sheet, tip_speed);
  StepHooks hooks;
  StepState state;
  double time = 0.0, y_prev = 0.0;
  while (time < 8.0 * r.theory) {  // the SPH plate may be several times slower
    step(b, model, hooks, time, dt, state);
    time += dt;
    ++r.steps;
    const double y = tip_y();
    if (r.steps > 10 && (y_prev > 0) != (y > 0)) {  // y = A sin(w t): half a period
      r.period = 2.0 * (time - dt * y / (y - y_prev));
      break;
    }
    y_prev = y;
  }
  return r;
}

SolidModel gray_material() {
  SolidModel m;
  m.material = {2.0e6, 0.3975, 1000.0};
  m.viscosity.alpha = 0.0;  // undamped: the period is what is measured
  return m;
}

}  // namespace

TEST(CantileverPlate, PeriodConvergesToPlateTheory) {
  std::vector<double> d, T;
  double T0 = 0.0;
  for (int layers : {4, 5, 6, 7, 8}) {
    const PlateRun r = run_plate(SheetLattice::cubic(0.02, layers, 1.3), gray_material());
    T0 = r.theory;
    std::printf(
        "cantilever plate H/dp=%d: %zu particles, %zu steps, T=%.5f s, plate theory %.5f s, "
        "error %+.2f %%\n",
        layers, r.particles, r.steps, r.period, r.theory, 100 * (r.period / r.theory - 1));
    ASSERT_GT(r.period, 0.0) << layers << " layers: no zero crossing";
    if (!T.empty()) {
      EXPECT_LT(r.period, T.back()) << layers << " layers: no closer to theory";
    }
    d.push_back(1.0 / layers);
    T.push_back(r.period);
  }
  expect_power_law_convergence("cantilever plate period (d = dp / t)", d, T, T0, 0.03, 0.005, 1.5,
                               2.5);
}

TEST(CantileverPlate, ProductionLeafletSheet) {
  for (const char* ex : {"mitral_008", "mitral_phantom"}) {
    const ProductionLeaflet p = production_leaflet(ex);
    const PlateRun r = run_plate(p.sheet, p.solid());
    const double err = r.period / r.theory - 1;
    std::printf(
        "cantilever plate, %s sheet (%d layers, columns %.2f mm, h %.2f mm): %zu particles, "
        "%zu steps, T=%.5f s (0: none within 8 theory periods), plate theory %.5f s, error "
        "%+.1f %%, bending stiffness %.3f of theory; physical target 3 %% not met\n",
        ex, p.sheet.layers, 1e3 * p.sheet.spacing, 1e3 * p.sheet.h, r.particles, r.steps, r.period,
        r.theory, 100 * err, r.period > 0 ? std::pow(r.theory / r.period, 2) : 0.0);
    if (std::string(ex) == "mitral_008") {
      ASSERT_GT(r.period, 0.0);
      EXPECT_LT(std::abs(err), 1.75) << "tracked bound: +168.1 % on 22 Dec 2026";
    }
  }
}
