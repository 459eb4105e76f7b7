// Pressurised circular patch of leaflet thickness (t = 1 mm) clamped at its rim: centre
// deflection of the quasi-static TL-SPH solution against thick-plate theory (issue 6, 10 %).
// Regime: small deflection (w0 = 0.05 t: membrane stiffening changes w0 by < 0.1 %), so the
// reference is the clamped circular plate under uniform load with transverse shear
// (Reissner-Mindlin; e.g. Wang, Reddy & Lee, Shear Deformable Beams and Plates, 2000, ch. 5):
//   w0 = q a^4 / (64 D) + q a^2 / (4 kappa G t),  D = E t^3 / (12 (1 - nu^2)), kappa = 5/6,
// the first term Kirchhoff's. At a/t = 4 the shear term is 22 % of w0 (nu = 0.3); thick-plate
// theories differ by a few % of w0 there, inside the 10 % tolerance. nu = 0.3 (not the leaflets'
// 0.49) keeps the elastic wave speed, hence the step count, low; the bending physics is the
// same. Particles lie on rings (a clean circular clamp); the rim is 3 fixed rings (the kernel
// support); the pressure acts on the top layer along its current normals (the leaflet load).
// Like the cantilever plate (same discretisation), TL-SPH bending is too compliant at a few
// layers through the thickness, the error falling as (dp/t)^p with p ~ 1.6-2: 4, 5 and 6 layers
// (3 are too coarse), the error must shrink with each, and the zero-spacing value extrapolated
// from the three (order fitted) must be within 10 % of the theory.
// Quasi-static: the load ramps over 0.4 T1 (T1 the first plate mode) with mass-proportional
// damping 1.2 omega1 (about critical for the softer SPH plate), run to 2.1 T1; the deflection at
// the end must differ by < 1 % from that at 1.8 T1 (settled; the resolutions differ by 10-30 %).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "valvesph/structure/pressure_load.hpp"
#include "valvesph/structure/solid_stepper.hpp"
#include "valvesph/structure/tlsph_reference.hpp"

using namespace vsph::structure;

namespace {

constexpr double kT = 1.0e-3, kE = 1.5e6, kNu = 0.3, kRho = 1100.0;
constexpr double kAoverT = 4.0;
constexpr double kA = kAoverT * kT;
constexpr double kPi = std::numbers::pi;

double flexural_rigidity() { return kE * kT * kT * kT / (12.0 * (1.0 - kNu * kNu)); }
double kirchhoff_deflection(double q) { return q * std::pow(kA, 4) / (64.0 * flexural_rigidity()); }

// Reissner-Mindlin centre deflection (header), kappa = 5/6.
double plate_deflection(double q) {
  const double G = kE / (2.0 * (1.0 + kNu)), kappa = 5.0 / 6.0;
  return kirchhoff_deflection(q) + q * kA * kA / (4.0 * kappa * G * kT);
}

// First axisymmetric mode of the clamped plate: omega = 10.216 / a^2 sqrt(D / (rho t)).
double first_mode_omega() {
  return 10.216 / (kA * kA) * std::sqrt(flexural_rigidity() / (kRho * kT));
}

struct PatchRun {
  double w0 = 0.0, w_settle = 0.0;  // centre deflection at the end and at 1.8 T1
  size_t particles = 0, steps = 0;
};

PatchRun run_patch(int layers, double q) {
  const double dp = kT / layers;
  const int free_rings = int(std::lround(kA / dp - 0.5));  // rings 0..free_rings: r < a
  SolidBody b;
  std::vector<size_t> centre;
  for (int l = 0; l < layers; ++l) {
    const double z = (l + 0.5) * dp - 0.5 * kT;
    for (int k = 0; k <= free_rings + 3; ++k) {
      const int m = k == 0 ? 1 : int(std::lround(2.0 * kPi * k));
      const double area = k == 0 ? kPi * 0.25 * dp * dp : 2.0 * kPi * k * dp * dp / m;
      for (int s = 0; s < m; ++s) {
        const double phi = 2.0 * kPi * (s + 0.5 * (k % 2)) / m;
        const Vec3 X(k * dp * std::cos(phi), k * dp * std::sin(phi), z);
        if (k == 0) centre.push_back(b.size());
        b.add(X, area * dp, kRho * area * dp, 0, k > free_rings);
        if (l == layers - 1) {  // top face: the pressure acts here, along -z
          b.normal0.back() = Vec3::UnitZ();
          b.area0.back() = area;
          b.loaded.back() = k <= free_rings;
        }
      }
    }
  }
  SolidModel model;
  model.material = {kE, kNu, kRho};
  model.kernel = WendlandC2(1.3 * dp);
  const double omega = first_mode_omega(), T1 = 2.0 * kPi / omega;
  model.damping = 1.2 * omega;
  model.configure();
  build_reference(b, model.kernel);

  const double dt = model.stable_dt(), ramp = 0.4 * T1, t_end = 2.1 * T1;
  StepHooks hooks;
  hooks.external = [&](SolidBody& body, double t) {
    const double s = std::min(t / ramp, 1.0);
    add_pressure_load(body, q * (0.5 - 0.5 * std::cos(kPi * s)));
  };
  auto deflection = [&] {
    double w = 0.0;
    for (size_t i : centre) w += b.X[i].z() - b.x[i].z();
    return w / double(centre.size());
  };
  PatchRun r;
  r.particles = b.size();
  StepState state;
  bool settled = false;
  for (double t = 0.0; t < t_end; t += dt) {
    step(b, model, hooks, t, dt, state);
    ++r.steps;
    if (!settled && t + dt >= 1.8 * T1) {
      r.w_settle = deflection();
      settled = true;
    }
  }
  r.w0 = deflection();
  return r;
}

// w(L) = w_inf + C L^-p through three resolutions: p by bisection on the ratio of differences.
std::pair<double, double> extrapolate(const std::vector<double>& L, const std::vector<double>& w) {
  const double target = (w[0] - w[1]) / (w[1] - w[2]);
  auto ratio = [&](double p) {
    return (std::pow(L[0], -p) - std::pow(L[1], -p)) / (std::pow(L[1], -p) - std::pow(L[2], -p));
  };
  double lo = 0.1, hi = 8.0;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (ratio(mid) < target ? lo : hi) = mid;  // ratio grows with p
  }
  const double p = 0.5 * (lo + hi);
  const double C = (w[1] - w[2]) / (std::pow(L[1], -p) - std::pow(L[2], -p));
  return {w[2] - C * std::pow(L[2], -p), p};
}

}  // namespace

TEST(ClampedPatch, CentreDeflectionConvergesToThickPlateTheory) {
  const double q = 0.05 * kT / plate_deflection(1.0);  // w0 = 0.05 t: linear plate regime
  const double w_ref = plate_deflection(q);
  const std::vector<double> layers{4, 5, 6};
  std::vector<double> w;
  for (double L : layers) {
    const PatchRun r = run_patch(int(L), q);
    const double err = (r.w0 - w_ref) / w_ref;
    const double drift = std::abs(r.w0 - r.w_settle) / std::abs(r.w0);
    std::printf(
        "clamped patch a/t=%.0f, %.0f layers: %zu particles, %zu steps, q=%.1f Pa, w0=%.4e m, "
        "theory %.4e m (Kirchhoff part %.4e), error %+.2f %%, change over the last 0.3 T1 "
        "%.3f %%\n",
        kAoverT, L, r.particles, r.steps, q, r.w0, w_ref, kirchhoff_deflection(q), 100.0 * err,
        100.0 * drift);
    EXPECT_LT(drift, 0.01) << L << " layers: not settled (quasi-static)";
    if (!w.empty()) {
      EXPECT_LT(std::abs(r.w0 - w_ref), std::abs(w.back() - w_ref))
          << L << " layers: the error does not shrink with spacing";
    }
    w.push_back(r.w0);
  }
  const auto [w_inf, order] = extrapolate(layers, w);
  const double err = (w_inf - w_ref) / w_ref;
  std::printf("clamped patch: observed order %.2f, extrapolated w0=%.4e m, error %+.2f %%\n", order,
              w_inf, 100.0 * err);
  EXPECT_GT(order, 1.0);
  EXPECT_LT(std::abs(err), 0.10);
}
