// Reversing flow through the inlet and outlet buffers of a 3-D straight circular pipe (Tafuni et
// al. 2018 buffers refilled by columns, the characteristic density term at the velocity inlet,
// a fixed-pressure outlet), set up as the aortic cases are: bodies fluid / wall / inlet_buffer /
// outlet_buffer, the root attribute openings, wall normal and layer (the wall-leak check on,
// stop), the models in valvesph-solve's order.
// Pipe along x, radius R = 6 dp (the lattice points with r < R: 112 per section), 14 dp between
// the opening planes, 3 dp buffers (>= 2h = 2.8 dp), 8 dp of fluid, three wall layers; h = 1.4 dp.
// 1. Plug inflow U(t) = U0 (0.25 + sin(2 pi t / T)) after a start over T / 10: reversed for 42 %
//    of each cycle (peak backflow -0.75 U0, a 1.2 dp stroke back through the 3 dp buffer).
// 2. Womersley inlet through the case file (waveform csv, profile womersley, 10 harmonics,
//    alpha 4) of a physiological-like pulse: systole, a short mean backflow at its end, diastolic
//    forward flow; the wall rows reverse for twice as long as the mean. Started from
//    Womersley's field at t = 0 (no start-up transient).
// Checks per cycle (plug: two, Womersley: one, started without a transient): mass balance in -
// out - accumulated within 1 % of the cycle's net inflow (issue 5's tolerance), in = rho0 A int
// U dt (the imposed mean, A the lattice section), out = the outlet buffer's measured flow (the
// results' flow_out), accumulated = the change of the lumen mass; no particle through the wall;
// the inlet buffer keeps 2/3 of its particles (a column of three loses at most the one the
// backflow stroke carries past the plane) and is full again (97 %) at the end. Womersley inlet:
// over its cycle, the axial velocity in the 5 dp of fluid before the outlet buffer, per radial
// bin of R / 6, against Womersley's (1955) profile for the flow through that section
// (profile_error; the pipe's acoustic compliance changes the flow along it, so the reference is
// the local flow's, not the inlet's): RMS over the bins within 10 % of the peak mean velocity at
// each of 8 phases, a tolerance of ours: at 6 particles across the radius the dynamic-boundary
// wall's slip puts the wall bin 20-40 % above the analytic value at the peaks and the core 5-10 %
// below (measured here); issue 5's 2 % profile tolerance is for the steady Poiseuille
// validation at 20 across. The plug's profile is printed only: 8 dp (0.7 D) after a plug the
// forward flow is still developing.
// Sound speed: c0 = 20 x the inlet's peak mean velocity, the aortic arch case's ratio (kC0Ratio;
// Mach 0.1 against twice that peak, a parabolic centreline): 0.15 m/s plug, 0.16 m/s pulse; the
// plug also at 0.14 m/s (the pipe's quarter-wave frequency c0 / 4L = 25 Hz, 2.5 times the
// fundamental), where an earlier version resonated (outlet flow 3x the inlet's, balance 2.4 %).
// Measured 2026-12-22: balance -0.095 / -0.093 % (plug, 0.15), -0.53 / +0.48 % (plug, 0.14),
// 0.65 % (Womersley, 0.16; profile 7.7 % RMS). The latter is a deficit of about one particle
// mass per cycle that halved with the step (at cfl 0.1, measured at c0 0.17), as a lag of the
// measurement would: the outlet flow is measured after the buffer move, so a particle deleted
// at the plane loses its last partial step and a fluid particle entering the zone drops from
// weight 1 to d / D, each O(v dt / 2D) of its mass.
// Resolution and time: dp = 0.1 mm, T = 0.1 s, ~590 steps per cycle, 3 500 particles; about
// 26 s of CPU on one core for the file (OMP_NUM_THREADS=1; more with threads on a busy machine).
// The background pressure p0 = 4 Pa is four times the largest suction measured in the inlet
// buffer (about 1 Pa), as the 2-D validation keeps the fluid in compression.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "../validation/sph_case.hpp"
#include "valvesph/solver/boundary/case_conditions.hpp"
#include "valvesph/solver/boundary/open_boundary_model.hpp"
#include "valvesph/solver/fluid/wall_leak.hpp"
#include "valvesph/solver/run/scenario.hpp"

using namespace vsph::solver;
using namespace vsph::solver::boundary;

namespace {

constexpr double kDp = 1e-4, kR = 6 * kDp, kL = 14 * kDp, kD = 3 * kDp, kRho0 = 1000;
// U0: the plug's amplitude, kUp: the pulse's systolic peak (its mean is 0.2 kUp).
constexpr double kT = 0.1, kU0 = 0.006, kUp = 0.008, kP0 = 4.0;
// c0 / the inlet's peak mean velocity, as in the aortic arch case (examples/aortic_arch/
// case.json: c0 = sound_speed_factor 10 x max_speed 2 m/s, its inlet peaking at 1 m/s).
constexpr double kC0Ratio = 20;
constexpr double kPi = 3.14159265358979323846;
// alpha = R sqrt(2 pi / (T nu)) = 4.
const double kNu = 2 * kPi * kR * kR / (kT * 16.0);

struct Pipe {
  System s;
  OpenBoundaryModel* ob = nullptr;
  Symplectic integ;
  int inb = -1, outb = -1;
  double area = 0;  // the lattice section: points with r < R times dp^2
  size_t inlet_full = 0;
};

// The pipe's particles and openings (no models yet).
std::unique_ptr<Pipe> pipe() {
  auto p = std::make_unique<Pipe>();
  System& s = p->s;
  testcase::init_store(s);  // fluid 0, wall 1
  p->inb = s.store.add_body("inlet_buffer", "fluid", {{"depth", kD}});
  p->outb = s.store.add_body("outlet_buffer", "fluid", {{"depth", kD}});
  s.store.add_int("opening_id", 1, "1");
  const double W = kR + 3 * kDp;
  auto radius = [](const double* x) { return std::hypot(x[1], x[2]); };
  auto lumen = [&](const double* x) { return radius(x) < kR; };
  const size_t section = testcase::add_lattice(s, 0, {kD, -W, -W}, {kD + kDp, W, W}, kDp, lumen);
  testcase::add_lattice(s, 0, {kD + kDp, -W, -W}, {kL - kD, W, W}, kDp, lumen);
  const size_t first_wall = s.store.size();
  testcase::add_lattice(s, 1, {0, -W, -W}, {kL, W, W}, kDp,
                        [&](const double* x) { return !lumen(x) && radius(x) < W; });
  const size_t first_in = s.store.size();
  p->inlet_full = testcase::add_lattice(s, p->inb, {0, -W, -W}, {kD, W, W}, kDp, lumen);
  const size_t first_out = s.store.size();
  testcase::add_lattice(s, p->outb, {kL - kD, -W, -W}, {kL, W, W}, kDp, lumen);
  for (size_t i = first_in; i < s.store.size(); ++i)
    s.store.ints("opening_id")[i] = i < first_out ? 0 : 1;
  s.store.add_real("mass", 1, "kg");
  std::fill_n(s.store.real("mass"), s.store.size(), kRho0 * kDp * kDp * kDp);
  // Wall normal (radial, out of the lumen) and layer k (k + 1/2) dp out (docs/contracts.md).
  s.store.add_real("normal", 3, "1", {"wall"});
  s.store.add_int("layer", 1, "1", {"wall"});
  const double* x = s.store.real("position");
  for (size_t i = first_wall; i < first_in; ++i) {
    const double r = radius(x + 3 * i);
    double* n = s.store.real("normal") + 3 * i;
    n[0] = 0, n[1] = x[3 * i + 1] / r, n[2] = x[3 * i + 2] / r;
    s.store.ints("layer")[i] = static_cast<int32_t>(std::floor((r - kR) / kDp));
  }
  p->area = static_cast<double>(section) * kDp * kDp;
  const double diameter = 2 * std::sqrt(p->area / kPi);
  s.store.attributes["spacing"] = kDp;
  s.store.attributes["openings"] = {{{"name", "in"},
                                     {"kind", "inlet"},
                                     {"centre", {0, 0, 0}},
                                     {"normal", {-1, 0, 0}},
                                     {"area", p->area},
                                     {"diameter", diameter}},
                                    {{"name", "out"},
                                     {"kind", "outlet"},
                                     {"centre", {kL, 0, 0}},
                                     {"normal", {1, 0, 0}},
                                     {"area", p->area},
                                     {"diameter", diameter}}};
  Domain d;
  d.lo = {-6 * kDp, -W, -W};
  d.hi = {kL + 6 * kDp, W, W};
  s.spacing = kDp;
  s.configure(d, 1.4 * kDp);
  return p;
}

// The models, as valvesph-solve adds them: open boundaries, fluid, wall-leak check.
void start(Pipe& p, std::map<std::string, OpeningCondition> conditions, double c0) {
  System& s = p.s;
  fluid::FluidParams fp;
  fp.terms.sps = false;  // laminar only (the case default adds SPS)
  fp.eos.rho0 = kRho0;
  fp.eos.c0 = c0;
  fp.eos.p0 = kP0;
  fp.viscosity = kNu * kRho0;
  OpenBoundaryParams bp;
  bp.eos = fp.eos;
  bp.conditions = std::move(conditions);
  p.ob = static_cast<OpenBoundaryModel*>(&s.add(std::make_unique<OpenBoundaryModel>(bp)));
  s.add(std::make_unique<fluid::FluidModel>(fp));
  s.add(std::make_unique<fluid::WallLeakCheck>(fluid::WallLeakCheckParams{}));
  StepControl sc;
  sc.dt_max = 1.0;
  p.integ = Symplectic(sc);
  p.integ.setup(s);
}

// The fluid's axial velocity in the section before the outlet buffer at one instant.
struct Snapshot {
  double t = 0;
  std::vector<double> s, u;  // r / R and axial velocity of each particle
};

Snapshot section_profile(const Pipe& p) {
  Snapshot sn;
  sn.t = p.s.time;
  const BodyRange& f = p.s.store.body("fluid");
  const double* x = p.s.store.real("position");
  const double* v = p.s.store.real("velocity");
  const double R = std::sqrt(p.area / kPi);
  for (size_t i = f.begin; i < f.end; ++i) {
    if (x[3 * i] < kL - kD - 5 * kDp) continue;
    sn.s.push_back(std::hypot(x[3 * i + 1], x[3 * i + 2]) / R);
    sn.u.push_back(v[3 * i]);
  }
  return sn;
}

double mean_of(const std::vector<double>& a) {
  double m = 0;
  for (double v : a) m += v;
  return a.empty() ? 0.0 : m / static_cast<double>(a.size());
}

struct Cycle {
  double in = 0, out = 0, acc = 0, in_measured = 0;  // kg
  size_t min_inlet = 0, inlet_at_end = 0;
  double max_leak_dp = 0;       // furthest past the lumen surface, dp
  double p_in_min = 1e9;        // inlet buffer's mean pressure (Pa, gauge): the suction
  std::vector<Snapshot> shots;  // the section, every step
};

// Runs `cycles` cycles of U; the last one records the outlet section every step.
std::vector<Cycle> run(Pipe& p, const std::function<double(double)>& U, int cycles) {
  std::vector<Cycle> res;
  System& s = p.s;
  auto* leak = static_cast<fluid::WallLeakCheck*>(s.models.back().get());
  double q_out = p.ob->states()[1].flow, q_in = p.ob->states()[0].flow;
  for (int k = 0; k < cycles; ++k) {
    Cycle cy;
    const double t0 = s.time, M0 = p.ob->lumen_mass(s);
    cy.min_inlet = s.store.body(p.inb).size();
    while (s.time < (k + 1) * kT - 1e-12) {
      p.integ.step(s);
      const double qo = p.ob->states()[1].flow, qi = p.ob->states()[0].flow;
      // Trapezoids in time: the imposed, the outlet's and the inlet's measured mass flows.
      cy.in += 0.5 * kRho0 * p.area * (U(s.time - s.dt) + U(s.time)) * s.dt;
      cy.out += 0.5 * kRho0 * (qo + q_out) * s.dt;
      cy.in_measured -= 0.5 * kRho0 * (qi + q_in) * s.dt;
      q_out = qo, q_in = qi;
      cy.min_inlet = std::min(cy.min_inlet, s.store.body(p.inb).size());
      cy.p_in_min = std::min(cy.p_in_min, p.ob->states()[0].pressure);
      if (k == cycles - 1) cy.shots.push_back(section_profile(p));
    }
    cy.acc = p.ob->lumen_mass(s) - M0;
    cy.inlet_at_end = s.store.body(p.inb).size();
    cy.max_leak_dp = leak->totals().max_distance / kDp;
    const TransferTally& ti = p.ob->states()[0].tally;
    const TransferTally& to = p.ob->states()[1].tally;
    std::printf(
        "cycle %d [%.3f, %.3f] s, %ld steps: in %.5g (measured at the inlet %.5g) out %.5g "
        "accumulated %.5g kg: balance error %.4f %% of the net inflow; inlet buffer min %zu, end "
        "%zu of %zu; inlet pressure min %.3g Pa; furthest past the wall %.2f dp; inlet totals: "
        "created %ld deleted %ld to "
        "fluid %ld to buffer %ld; outlet: created %ld deleted %ld to fluid %ld to buffer %ld\n",
        k, t0, s.time, s.step, cy.in, cy.in_measured, cy.out, cy.acc,
        100 * (cy.in - cy.out - cy.acc) / cy.in, cy.min_inlet, cy.inlet_at_end, p.inlet_full,
        cy.p_in_min, cy.max_leak_dp, ti.n_created, ti.n_deleted, ti.n_to_fluid, ti.n_to_buffer,
        to.n_created, to.n_deleted, to.n_to_fluid, to.n_to_buffer);
    res.push_back(cy);
  }
  return res;
}

// The outlet section's profile over the last cycle against Womersley's profile for the mean
// velocity through that section (its own Fourier series, `harmonics` kept), at 8 phases: per
// radial bin of width R / 6, the RMS over bins of (SPH - analytic) divided by the cycle's
// largest |mean velocity|. Returns the largest over the phases.
double profile_error(const Cycle& last, double R, int harmonics) {
  std::vector<double> tt, um;
  for (const Snapshot& sn : last.shots) tt.push_back(sn.t), um.push_back(mean_of(sn.u));
  const double t0 = last.shots.front().t - 1e-12;
  auto U = [&](double t) {  // linear in the recorded samples, periodic over the cycle
    double tc = t0 + std::fmod(t - t0 + 10 * kT, kT);
    auto it = std::lower_bound(tt.begin(), tt.end(), tc);
    if (it == tt.begin()) return um.front();
    if (it == tt.end()) return um.back();
    const size_t j = static_cast<size_t>(it - tt.begin());
    const double w = (tc - tt[j - 1]) / (tt[j] - tt[j - 1]);
    return (1 - w) * um[j - 1] + w * um[j];
  };
  inflow::WomersleyProfile wom(U, kT, R, kRho0, kNu * kRho0, harmonics);
  double peak = 0;
  for (double u : um) peak = std::max(peak, std::fabs(u));
  double worst = 0;
  for (int k = 0; k < 8; ++k) {
    const Snapshot& sn = last.shots[static_cast<size_t>(k) * last.shots.size() / 8];
    wom.normalise(sn.s);  // its discrete mean over these particles is the series exactly
    const int nb = 6;
    std::vector<double> du(nb, 0.0), sph(nb, 0.0), ana(nb, 0.0), n(nb, 0.0);
    for (size_t i = 0; i < sn.s.size(); ++i) {
      const int b = std::min(nb - 1, static_cast<int>(sn.s[i] * nb));
      const double a = wom.velocity(sn.s[i], sn.t);
      sph[b] += sn.u[i], ana[b] += a, n[b] += 1;
    }
    double e2 = 0;
    std::string line;
    for (int b = 0; b < nb; ++b) {
      const double d = (sph[b] - ana[b]) / n[b];
      e2 += d * d / nb;
      char buf[64];
      std::snprintf(buf, sizeof buf, " %.4g/%.4g", sph[b] / n[b], ana[b] / n[b]);
      line += buf;
    }
    const double e = std::sqrt(e2) / peak;
    worst = std::max(worst, e);
    std::printf("  phase %.3f: mean %.4g m/s, RMS error %.2f %% of the peak; bins SPH/analytic%s\n",
                std::fmod(sn.t, kT) / kT, mean_of(sn.u), 100 * e, line.c_str());
  }
  return worst;
}

std::function<double(double)> smooth_start(std::function<double(double)> U, double t_ramp) {
  return [U, t_ramp](double t) {
    return (t < t_ramp ? 0.5 * (1 - std::cos(kPi * t / t_ramp)) : 1.0) * U(t);
  };
}

// Physiological-like pulse (m/s at phase f in [0, 1)): sin^2 systole to kUp over [0, 0.3), a
// mean backflow to -0.1 kUp over [0.3, 0.45), a diastolic forward flow to 0.2 kUp.
double pulse(double f) {
  auto bump = [](double f, double a, double b) {
    const double s = std::sin(kPi * (f - a) / (b - a));
    return s * s;
  };
  if (f < 0.3) return kUp * bump(f, 0, 0.3);
  if (f < 0.45) return -0.1 * kUp * bump(f, 0.3, 0.45);
  return 0.2 * kUp * bump(f, 0.45, 1.0);
}

// The per-cycle checks of the header comment.
void check(const std::vector<Cycle>& cycles, size_t inlet_full) {
  for (size_t k = 0; k < cycles.size(); ++k) {
    const Cycle& cy = cycles[k];
    EXPECT_LT(std::fabs(cy.in - cy.out - cy.acc), 0.01 * cy.in) << "cycle " << k;
    EXPECT_GE(3 * cy.min_inlet, 2 * inlet_full) << "cycle " << k;
    EXPECT_LT(cy.max_leak_dp, 1.0) << "cycle " << k;
  }
  EXPECT_GE(100 * cycles.back().inlet_at_end, 97 * inlet_full);
}

}  // namespace

// At the arch case's c0 (20 x the peak 1.25 U0: 0.15 m/s) and at 0.14 m/s, the value an earlier
// version resonated at (balance 2.4 %). Measured 2026-12-22, balance per cycle: -0.095 / -0.093 %
// at 0.15, -0.53 / +0.48 % at 0.14 (issue 5's 1 % holds for both).
TEST(PipeBackflow3d, ReversingPlugInflowKeepsMassBalanceAndBuffers) {
  for (double c0 : {kC0Ratio * 1.25 * kU0, 0.14}) {
    const auto t_start = std::chrono::steady_clock::now();
    auto p = pipe();
    // A start over a tenth of the cycle (about one acoustic transit 4 L / c0).
    auto U = smooth_start([](double t) { return kU0 * (0.25 + std::sin(2 * kPi * t / kT)); }, 0.01);
    OpeningCondition in, out;
    in.type = OpeningCondition::Type::Velocity;
    in.velocity = U;
    out.pressure = 0.0;
    start(*p, {{"in", in}, {"out", out}}, c0);
    const auto cycles = run(*p, U, 2);
    const double err = profile_error(cycles.back(), std::sqrt(p->area / kPi), 10);
    std::printf(
        "plug, c0 %.3f m/s: outlet profile vs Womersley of its flow, worst RMS %.2f %% of the "
        "peak; %.1f s\n",
        c0, 100 * err,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count());
    check(cycles, p->inlet_full);
    // The backflow reaches the outlet: the section's mean velocity reverses (imposed -0.75 U0).
    double u_min = 0;
    for (const Snapshot& sn : cycles.back().shots) u_min = std::min(u_min, mean_of(sn.u));
    EXPECT_LT(u_min, -0.5 * kU0) << "c0 " << c0;
  }
}

TEST(PipeBackflow3d, WomersleyInletWithWallBackflowFromTheCaseFile) {
  const auto t_start = std::chrono::steady_clock::now();
  auto p = pipe();
  // The case file's inlet: waveform csv (sampled pulse), profile womersley.
  const auto dir = std::filesystem::temp_directory_path() / "valvesph_pipe_backflow_3d";
  std::filesystem::create_directories(dir);
  const auto csv = dir / "inlet.csv";
  {
    std::ofstream f(csv);
    f << "time_s,velocity_m_s\n";
    for (int k = 0; k < 200; ++k) f << kT * k / 200 << "," << pulse(k / 200.0) << "\n";
  }
  auto schema = vsph::Schema::make();
  declare_fluid(*schema);
  const vsph::Config c = schema->load({{"inlet",
                                        {{"waveform", "csv"},
                                         {"csv", "inlet.csv"},
                                         {"profile", "womersley"},
                                         {"womersley_harmonics", 10}}},
                                       {"outlets", {{"model", "pressure"}, {"pressure", 0.0}}}},
                                      "solver");
  auto conditions =
      case_conditions(c.section("inlet"), c.section("outlets"),
                      read_openings(p->s.store.attributes, "pipe"), csv, kT, kRho0, kNu * kRho0);
  std::filesystem::remove_all(dir);
  const auto wom = conditions.at("in").womersley;
  ASSERT_TRUE(wom);
  EXPECT_NEAR(wom->alpha(1), 4.0, 0.05);
  start(*p, conditions, kC0Ratio * kUp);  // normalises the profile over the inlet zone
  // From Womersley's field at t = 0 (no start-up transient, as the planar validation does).
  {
    const BodyRange& f = p->s.store.body("fluid");
    const double* x = p->s.store.real("position");
    double* v = p->s.store.real("velocity");
    const double R = std::sqrt(p->area / kPi);
    for (size_t i = f.begin; i < f.end; ++i)
      v[3 * i] = wom->velocity(std::hypot(x[3 * i + 1], x[3 * i + 2]) / R, 0.0);
  }
  auto mean = [wom](double t) { return wom->mean(t); };
  double wall_min = 1e9, mean_min = 1e9, wall_rev = 0, mean_rev = 0;
  for (int k = 0; k < 1000; ++k) {
    const double t = kT * 0.001 * k, uw = wom->velocity(5.5 / 6, t), um = mean(t);
    wall_min = std::min(wall_min, uw), mean_min = std::min(mean_min, um);
    wall_rev += uw < 0 ? 1e-3 : 0, mean_rev += um < 0 ? 1e-3 : 0;
  }
  std::printf(
      "imposed: wall rows (s = 0.92) min %.4g m/s, reversed %.0f %% of the cycle; mean "
      "min %.4g m/s, reversed %.0f %%\n",
      wall_min, 100 * wall_rev, mean_min, 100 * mean_rev);
  EXPECT_GT(wall_rev, mean_rev + 0.05);  // the wall reverses for longer than the mean
  const auto cycles = run(*p, mean, 1);
  const double err = profile_error(cycles.back(), std::sqrt(p->area / kPi), 10);
  std::printf("womersley: outlet profile worst RMS %.2f %% of the peak; %.1f s\n", 100 * err,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count());
  check(cycles, p->inlet_full);
  EXPECT_LT(err, 0.10);  // a tolerance of ours, see the header comment
}
