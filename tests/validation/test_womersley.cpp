// Womersley flow: a channel (periodic in x and z, thin 3-D slab) driven by an oscillating body
// force F cos(w t), alpha = a sqrt(w / nu) = 5 (a the half-width). Reference: the planar form of
// Womersley 1955, u = Re{F/(i w) [1 - cosh(l y)/cosh(l a)] e^{iwt}}, l = sqrt(i w / nu), wall
// shear tau = Re{mu F/(i w) l tanh(l a) e^{iwt}}. Tolerances from issue 5: WSS amplitude 5 %,
// phase 5 degrees. The flow starts from the analytic field and is measured over the second
// period (20 particles across; the Stokes layer sqrt(2 nu / w) is 2.8 dp thick).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "sph_case.hpp"
#include "valvesph/solver/fluid/wall_shear_stress.hpp"

using namespace vsph::solver;
using cd = std::complex<double>;

namespace {

struct OscillatingForce : Model {
  double F, w;
  OscillatingForce(double f, double om) : F(f), w(om) {}
  std::string name() const override { return "oscillating_force"; }
  void compute(System& s) override {
    double* a = s.store.real("acceleration");
    const BodyRange& f = s.store.body("fluid");
    const double g = F * std::cos(w * s.eval_time);
    for (size_t i = f.begin; i < f.end; ++i) a[3 * i] += g;
  }
};

// The planar Womersley solution for a channel 0 < y < 2a (see the header comment).
struct Womersley {
  double a, nu, w, F, mu;
  cd lam() const { return std::sqrt(cd(0, w / nu)); }
  double u(double y, double t) const {
    cd v = F / cd(0, w) * (1.0 - std::cosh(lam() * (y - a)) / std::cosh(lam() * a));
    return (v * std::exp(cd(0, w * t))).real();
  }
  cd tau() const { return mu * F / cd(0, w) * lam() * std::tanh(lam() * a); }
};

// Mean x wall shear of the bottom wall's particles that carry a value.
double bottom_wall_shear(const System& s, double mu, double rho0) {
  std::vector<double> wss(3 * s.store.size());
  fluid::WallShearParams wp;
  wp.viscosity = mu;
  wp.density = rho0;
  wall_shear_stress(s, body_bit(1), body_bit(0), wp, wss.data());
  const double* x = s.store.real("position");
  const BodyRange& wr = s.store.body("wall");
  double sum = 0;
  int n = 0;
  for (size_t i = wr.begin; i < wr.end; ++i)
    if (x[3 * i + 1] < 0 && wss[3 * i] != 0.0) sum += wss[3 * i], ++n;
  EXPECT_EQ(n, 81);
  return sum / n;
}

}  // namespace

TEST(Womersley, WallShearAmplitudeAndPhase) {
  const double L = 1e-3, a = L / 2, N = 20, dp = L / N, rho0 = 1000, nu = 1e-6, alpha = 5;
  const double w = alpha * alpha * nu / (a * a), F = 0.1, mu = rho0 * nu;
  const Womersley ref{a, nu, w, F, mu};
  const cd tau_c = ref.tau();
  System s;
  testcase::add_channel_slab(s, L, dp);
  fluid::FluidParams p;
  p.terms.sps = false;  // laminar only (the case default adds SPS)
  p.eos.rho0 = rho0;
  p.eos.c0 = 20 * F / w * 1.5;
  p.viscosity = mu;
  p.terms.density_diffusion = "molteni2009";
  s.add(std::make_unique<fluid::FluidModel>(p));
  s.add(std::make_unique<OscillatingForce>(F, w));
  StepControl c;
  c.dt_max = 2 * M_PI / w / 200;
  Symplectic integ(c);
  integ.setup(s);
  {
    double* v = s.store.real("velocity");
    const double* x = s.store.real("position");
    const BodyRange& f = s.store.body("fluid");
    for (size_t i = f.begin; i < f.end; ++i) v[3 * i] = ref.u(x[3 * i + 1], 0.0);
  }
  const double T = 2 * M_PI / w;
  while (s.time < T) integ.step(s);
  // Project the bottom-wall shear on cos and sin over one period (trapezoid in time).
  double c1 = 0, s1 = 0, t_prev = s.time, f_prev = 0;
  auto sample = [&]() { return bottom_wall_shear(s, mu, rho0); };
  const double t0 = s.time;
  f_prev = sample();
  while (s.time < t0 + T) {
    integ.step(s);
    double fv = sample(), dt = s.time - t_prev;
    c1 += 0.5 * dt * (fv * std::cos(w * s.time) + f_prev * std::cos(w * t_prev));
    s1 += 0.5 * dt * (fv * std::sin(w * s.time) + f_prev * std::sin(w * t_prev));
    t_prev = s.time, f_prev = fv;
  }
  const double span = s.time - t0;
  // tau(t) = A cos(w t + phi) -> c1 = A cos(phi) span/2, s1 = -A sin(phi) span/2.
  const double A = 2 / span * std::hypot(c1, s1), phi = std::atan2(-s1, c1);
  const double A_ref = std::abs(tau_c), phi_ref = std::arg(tau_c);
  double dphi = (phi - phi_ref) * 180 / M_PI;
  dphi = std::remainder(dphi, 360.0);
  std::printf(
      "Womersley alpha %.1f: WSS amplitude %.5g Pa vs %.5g Pa (error %+.4f), phase %.2f "
      "deg vs %.2f deg (error %+.2f deg)\n",
      alpha, A, A_ref, A / A_ref - 1, phi * 180 / M_PI, phi_ref * 180 / M_PI, dphi);
  EXPECT_NEAR(A / A_ref, 1.0, 0.05);  // issue 5: amplitude within 5 %
  EXPECT_LT(std::fabs(dphi), 5.0);    // issue 5: phase within 5 degrees
}
