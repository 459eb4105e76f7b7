// Oscillating cantilever plate (Gray, Monaghan & Swift 2001, CMAME 190; numbers in
// shared/reference/README.md): L = 0.2, H = 0.02, clamped over 0.06, rho 1000, E 2 MPa,
// nu 0.3975, first mode kL = 1.875. Set-up here: 3D plate, periodic across its width (plane
// strain, as the plate theory assumes), started with the first-mode velocity profile at a small
// amplitude (tip speed 0.05 m/s, tip amplitude ~0.1 H: the linear regime the closed form
// omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)) holds in). Period = twice the time of the first
// zero crossing of the tip deflection. Tolerance 3 % (issue 6) on the
// period extrapolated from two spacings, the error shrinking with dp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <tuple>

#include "structure_fixtures.hpp"
#include "valvesph/structure/solid_stepper.hpp"
#include "valvesph/structure/tlsph_reference.hpp"

using namespace vsph::structure;

namespace {

constexpr double kL = 0.2, kH = 0.02, kClamp = 0.06, kRho = 1000.0, kE = 2.0e6, kNu = 0.3975;
constexpr double kTipSpeed = 0.05;

double plate_theory_period() {
  const double k = 1.875 / kL;
  const double w2 = kE * kH * kH * std::pow(k, 4) / (12.0 * kRho * (1.0 - kNu * kNu));
  return 2.0 * std::numbers::pi / std::sqrt(w2);
}

// First-mode shape of a clamped-free beam, 1 at the tip (Gray et al. 2001 initial velocity).
double mode_shape(double x) {
  const double k = 1.875 / kL, kl = 1.875;
  const double M = std::sin(kl) + std::sinh(kl), N = std::cos(kl) + std::cosh(kl);
  auto f = [&](double s) {
    return M * (std::cos(k * s) - std::cosh(k * s)) - N * (std::sin(k * s) - std::sinh(k * s));
  };
  return f(x) / f(kL);
}

struct PlateRun {
  double period = 0.0;
  size_t particles = 0, steps = 0;
  double dt = 0.0;
};

PlateRun run_plate(int layers) {
  const double dp = kH / layers;
  const int nx = int(std::lround((kL + kClamp) / dp)), nz = 4;
  SolidBody b;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < layers; ++j)
      for (int i = 0; i < nx; ++i) {
        const Vec3 X((i + 0.5) * dp - kClamp, (j + 0.5) * dp - 0.5 * kH, (k + 0.5) * dp);
        b.add(X, dp * dp * dp, kRho * dp * dp * dp, 0, X.x() < 0.0);
      }
  SolidModel model;
  model.material = {kE, kNu, kRho};
  model.kernel = WendlandC2(1.3 * dp);
  model.viscosity.alpha = 0.0;  // undamped: the period is what is measured
  model.configure();
  build_reference(b, model.kernel, {Vec3(0, 0, nz * dp), Vec3(0, 0, -nz * dp)});
  for (size_t i = 0; i < b.size(); ++i)
    if (!b.fixed[i]) b.v[i] = Vec3(0, kTipSpeed * mode_shape(b.X[i].x()), 0);

  // tip: the particles of the last column, mid-thickness average
  std::vector<size_t> tip;
  for (size_t i = 0; i < b.size(); ++i)
    if (b.X[i].x() > kL - dp) tip.push_back(i);
  auto tip_y = [&] {
    double y = 0;
    for (size_t i : tip) y += b.x[i].y() - b.X[i].y();
    return y / tip.size();
  };

  PlateRun r;
  r.particles = b.size();
  r.dt = model.stable_dt(kTipSpeed);
  const double T0 = plate_theory_period();
  StepHooks hooks;
  StepState state;
  double t = 0.0, y_prev = 0.0;
  int crossings = 0;
  while (t < 1.0 * T0) {
    step(b, model, hooks, t, r.dt, state);
    t += r.dt;
    ++r.steps;
    const double y = tip_y();
    if (r.steps > 10 && ((y_prev > 0) != (y > 0))) {
      if (++crossings == 1) {  // y = A sin(w t): the first crossing is at half a period
        r.period = 2.0 * (t - r.dt * y / (y - y_prev));  // linear interpolation
        break;
      }
    }
    y_prev = y;
  }
  return r;
}

}  // namespace

TEST(CantileverPlate, PeriodConvergesToPlateTheory) {
  // Two spacings; the discretisation error of the bending period falls as dp^2 (observed order
  // checked below), so the Richardson extrapolation T(0) = (T2 r^2 - T1)/(r^2 - 1) estimates the
  // converged SPH period, which must lie within 3 % of plate theory (issue 6). Finer spacings
  // (H/dp = 12 and up reach 3 % directly) cost too much for CI.
  const double T0 = plate_theory_period();
  const PlateRun a = run_plate(4), b = run_plate(6);
  const double ea = std::abs(a.period - T0) / T0, eb = std::abs(b.period - T0) / T0;
  const double r = 6.0 / 4.0;
  const double order = std::log((a.period - T0) / (b.period - T0)) / std::log(r);
  const double extrapolated = (b.period * r * r - a.period) / (r * r - 1.0);
  const double ee = std::abs(extrapolated - T0) / T0;
  for (const auto& [layers, run, err] : {std::tuple{4, a, ea}, std::tuple{6, b, eb}})
    std::printf(
        "cantilever plate H/dp=%d: %zu particles, dt=%.3e s, %zu steps, T=%.5f s, "
        "plate theory %.5f s, error %.2f %%\n",
        layers, run.particles, run.dt, run.steps, run.period, T0, 100 * err);
  std::printf("cantilever plate: observed order %.2f, extrapolated T=%.5f s, error %.2f %%\n",
              order, extrapolated, 100 * ee);
  ASSERT_GT(a.period, 0.0);
  ASSERT_GT(b.period, 0.0);
  EXPECT_LT(eb, ea) << "error does not shrink with spacing";
  EXPECT_GT(order, 1.0);
  EXPECT_LT(ee, 0.03);
}
