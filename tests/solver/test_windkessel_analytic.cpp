// RCR Windkessel against its closed-form response (independent reference: the linear ODE of
// Westerhof et al. 1969 solved by hand), at the shipped defaults (outlets schema: R = 1.2e8 Pa
// s/m^3, Rp / R = 0.09, C = 1e-8 m^3/Pa, so tau = Rd C = 1.09 s) and the solver's way of driving
// it (one advance(Q, dt) per step with the flow measured at the step's end).
//
// ODE: C dpc/dt = Q(t) - (pc - pv) / Rd, outlet p = pc + Rp Q, tau = Rd C.
//  Constant Q:  pc(t) = pv + Q Rd + (pc0 - pv - Q Rd) e^(-t/tau).
//  Q = Q0 + Q1 sin(w t): try pc = pv + Q0 Rd + a sin(w t) + b cos(w t) + K e^(-t/tau);
//   the sin and cos terms give a / tau - w b = Q1 / C and w a + b / tau = 0, so
//   a = Q1 Rd / (1 + (w tau)^2), b = -w tau a, and pc(0) = pc0 gives K = pc0 - pv - Q0 Rd - b.
//  Steady state of N outlets in parallel behind one node at pressure P: Q_k = (P - pv) / R_k,
//   R_k = Rp_k + Rd_k, so Q_k / Q = (1 / R_k) / sum_j (1 / R_j) (the resistive split).
// Tolerances: the constant-Q step is exact (exponential integrator), so 1e-9 relative (round-off
// over 5e4 steps). The pulsatile case holds Q over each step at its end value, a lag of dt / 2:
// |error| <= (dt / 2) max |dp/dt| ~ (w dt / 2) |p - p_mean|, 4e-4 of the swing at dt = 1e-4 s;
// asserted at 1e-3 of the swing. The split: 1e-6 relative after 37 tau (e^-37 = 1e-16).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "valvesph/core/config.hpp"
#include "valvesph/solver/boundary/case_conditions.hpp"
#include "valvesph/solver/inflow/windkessel_rcr.hpp"
#include "valvesph/solver/run/scenario.hpp"

using vsph::solver::inflow::WindkesselRcr;

namespace {

const double kPi = 3.14159265358979323846, kMmHg = 133.322;
// Shipped defaults (solver/src/run/fluid_schema.cpp), written out so a changed default shows.
const double kR = 1.2e8, kFrac = 0.09, kC = 1e-8, kP0 = 80 * kMmHg;

WindkesselRcr defaults() {
  WindkesselRcr w;
  w.Rp = kFrac * kR, w.Rd = (1 - kFrac) * kR, w.C = kC, w.pc = kP0;
  return w;
}

}  // namespace

TEST(WindkesselAnalytic, ConstantInflowFollowsTheExponentialOverFiveTimeConstants) {
  WindkesselRcr w = defaults();
  w.pv = 5 * kMmHg;
  const double Q = 80e-6, tau = w.Rd * w.C, dt = 1e-4;  // 80 mL/s: a cardiac output
  double worst = 0.0;
  for (int k = 1; k * dt <= 5 * tau; ++k) {
    w.advance(Q, dt);
    const double t = k * dt;
    const double pc = w.pv + Q * w.Rd + (kP0 - w.pv - Q * w.Rd) * std::exp(-t / tau);
    worst = std::max(worst, std::abs(w.pressure(Q) - (pc + w.Rp * Q)));
  }
  EXPECT_LT(worst, 1e-9 * Q * kR) << "largest |p - p_exact| " << worst << " Pa";
  // Steady state: p -> pv + Q (Rp + Rd), 5 + 72 mmHg here; a flipped Q would drive it to -67.
  EXPECT_NEAR(w.pressure(Q), w.pv + Q * kR, 0.01 * Q * kR);
}

TEST(WindkesselAnalytic, PulsatileInflowMatchesTheClosedFormWithTheSolversHold) {
  WindkesselRcr w = defaults();
  const double tau = w.Rd * w.C, dt = 1e-4, om = 2 * kPi / 0.8;  // 75 beats per minute
  const double Q0 = 80e-6, Q1 = 200e-6;                          // mean 80, swing 200 mL/s
  auto Q = [&](double t) { return Q0 + Q1 * std::sin(om * t); };
  const double a = Q1 * w.Rd / (1 + om * om * tau * tau), b = -om * tau * a;
  const double K = kP0 - Q0 * w.Rd - b;
  double worst = 0.0, swing = 0.0;
  for (int k = 1; k * dt <= 5 * tau; ++k) {
    const double t = k * dt;
    w.advance(Q(t), dt);  // as end_step: the flow measured at the end of the step
    const double pc =
        Q0 * w.Rd + a * std::sin(om * t) + b * std::cos(om * t) + K * std::exp(-t / tau);
    const double exact = pc + w.Rp * Q(t);
    worst = std::max(worst, std::abs(w.pressure(Q(t)) - exact));
    swing = std::max(swing, std::abs(exact - Q0 * kR));
  }
  EXPECT_GT(swing, 10 * kMmHg);
  EXPECT_LT(worst, 1e-3 * swing) << "largest |p - p_exact| " << worst << " Pa, swing " << swing;
}

TEST(WindkesselAnalytic, FiveOutletsSplitTheFlowAsTheirResistances) {
  // Five outlets of the case's openings, areas 1 : 2 : 3 : 4 : 5 cm^2; the third overridden.
  auto schema = vsph::Schema::make();
  vsph::solver::declare_fluid(*schema);
  std::vector<vsph::solver::boundary::Opening> ops(6);
  ops[0].name = "in", ops[0].kind = "inlet", ops[0].area = 4e-4;
  for (int k = 1; k <= 5; ++k)
    ops[k].name = "o" + std::to_string(k), ops[k].kind = "outlet", ops[k].area = k * 1e-4;
  const double Rd3 = 2e9;  // with C_3 = 1e-10 m^3/Pa: tau_3 = 0.2 s
  const vsph::Config c = schema->load(
      {{"outlets",
        {{"model", "windkessel"},
         {"per_outlet", {{{"name", "o3"}, {"distal_resistance", Rd3}, {"compliance", 1e-10}}}}}}},
      "solver");
  auto cond = vsph::solver::boundary::case_conditions(c.section("inlet"), c.section("outlets"), ops,
                                                      {}, 0.8, 1060.0, 3.5e-3);
  std::vector<WindkesselRcr> w;
  for (int k = 1; k <= 5; ++k) w.push_back(cond.at(ops[k].name).windkessel);
  // The expected resistances from the schema's numbers: R_k = R A / A_k (parallel sum R), the
  // third Rp_3 + Rd3.
  std::vector<double> R(5);
  for (int k = 0; k < 5; ++k) R[k] = kR * 15.0 / (k + 1);
  R[2] = kFrac * R[2] + Rd3;
  // The lumped lumen as one node: P with sum_k (P - pc_k) / Rp_k = Q, each outlet then advanced
  // with its own flow, as end_step does.
  const double Q = 80e-6, dt = 1e-3;
  std::vector<double> q(5);
  double P = 0.0;
  for (int s = 0; s < 40000; ++s) {  // 40 s: 37 tau of the default outlets
    double num = Q, den = 0.0;
    for (const WindkesselRcr& o : w) num += o.pc / o.Rp, den += 1 / o.Rp;
    P = num / den;
    for (int k = 0; k < 5; ++k) q[k] = (P - w[k].pc) / w[k].Rp;
    for (int k = 0; k < 5; ++k) w[k].advance(q[k], dt);
  }
  double G = 0.0;
  for (double r : R) G += 1 / r;
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(q[k] / Q, (1 / R[k]) / G, 1e-6) << "outlet " << k + 1;
  EXPECT_NEAR(P, Q / G, 1e-3 * Q / G);
  EXPECT_NEAR(P - w[2].pressure(q[2]), 0.0, 1e-6 * P);  // the common pressure seen by all
}
