// Rigid bodies (solver/rigid) against analytic values.
// 1. A hinged plate in vacuum released at 60 deg under gravity (a compound pendulum): its
//    inertia about the hinge against m (a^2/12 + b^2/3); its period against the large-amplitude
//    pendulum T = 4 K(sin(theta0/2)) sqrt(I / (M g d)) (K the complete elliptic integral of the
//    first kind); its angle over the first quarter swing against the exact solution; energy.
// 2. The same plate hitting a stop at -30 deg with restitution e: the impact time and rate from
//    the pendulum's energy (I w^2 / 2 = M g d (cos theta - cos theta0)), the rebound rate
//    -e x the impact rate, and the angle it swings back to, cos theta_r = cos theta_s - e^2 (cos
//    theta_s - cos theta0).
// 3. A block fixed in a 2-D hydrostatic tank: the fluid's summed force on its particles against
//    Archimedes' buoyancy rho g V.
// 4. A cylinder denser than the water released at rest: its initial acceleration against
//    (rho_s - rho_f) g / (rho_s + C_m rho_f), C_m = 1.
// About 4 s of CPU on one core for the file (the two tanks 1.1 and 1.0 s).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <vector>

#include "sph_case.hpp"
#include "valvesph/solver/rigid/rigid_body.hpp"

using namespace vsph::solver;

namespace {

constexpr double kPi = 3.14159265358979323846, kDeg = kPi / 180.0, kG = 9.81;

// Plate a = 10 mm (x) by b = 20 mm (hanging along -y from the hinge at the origin) by 2 mm
// (z), 1 mm particles, density 2000 kg/m^3, turned by theta0 about the z axis (the hinge).
struct Pendulum {
  static constexpr double dp = 1e-3, a = 0.01, b = 0.02, c = 0.002, rho = 2000.0;
  System s;
  TimeIntegrator integ;
  rigid::RigidBodyModel* model = nullptr;
  Pendulum(double theta0, double lo, double hi, double e, double dt)
      : integ(StepControl{Scheme::Symplectic, 40, dt}) {
    s.store.add_body("plate", "rigid_body");
    s.store.add_real("position", 3, "m");
    testcase::add_lattice(s, 0, {-a / 2, -b, -c / 2}, {a / 2, 0, c / 2}, dp);
    double* x = s.store.real("position");
    const double cs = std::cos(theta0), sn = std::sin(theta0);
    for (size_t i = 0; i < s.store.size(); ++i) {
      const double px = x[3 * i], py = x[3 * i + 1];
      x[3 * i] = cs * px - sn * py, x[3 * i + 1] = sn * px + cs * py;
    }
    Domain d;
    d.lo = {-0.05, -0.05, -0.05};
    d.hi = {0.05, 0.05, 0.05};
    s.spacing = dp;
    s.configure(d, 1.4 * dp);
    s.gravity = {0, -kG, 0};
    rigid::RigidBodyParams p;
    p.body = "plate";
    p.constraint = rigid::Constraint::Hinge;
    p.density = rho;
    p.hinge.angle0 = theta0;
    p.hinge.angle_min = lo, p.hinge.angle_max = hi, p.hinge.restitution = e;
    model = static_cast<rigid::RigidBodyModel*>(
        &s.add(std::make_unique<rigid::RigidBodyModel>(std::vector<rigid::RigidBodyParams>{p})));
    integ.setup(s);
  }
  const rigid::RigidBody& body() const { return model->bodies()[0]; }
  double mass() const { return rho * a * b * c; }
  // omega0^2 = M g d / I, d = b / 2 (centre of mass below the hinge).
  double w0() const {
    return std::sqrt(mass() * kG * 0.5 * b / (mass() * (a * a / 12 + b * b / 3)));
  }
};

// Complete elliptic integral of the first kind by the arithmetic-geometric mean.
double elliptic_k(double k) {
  double x = 1.0, y = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 40; ++i) {
    const double m = 0.5 * (x + y);
    y = std::sqrt(x * y), x = m;
  }
  return kPi / (2.0 * x);
}

// Time the pendulum released at rest at theta0 takes to swing down to theta (|theta| <=
// theta0): with sin(theta/2) = k sin(phi), k = sin(theta0/2), t = (1/w0) int_phi^{pi/2} dphi /
// sqrt(1 - k^2 sin^2 phi) (Simpson's rule, 400 intervals: the integrand is smooth).
double time_to(double theta, double theta0, double w0) {
  const double k = std::sin(0.5 * theta0);
  const double p0 = std::asin(std::sin(0.5 * theta) / k), p1 = 0.5 * kPi;
  const int n = 400;
  const double hstep = (p1 - p0) / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double ph = p0 + i * hstep, s = std::sin(ph);
    sum += (i == 0 || i == n ? 1 : i % 2 ? 4 : 2) / std::sqrt(1 - k * k * s * s);
  }
  return sum * hstep / 3.0 / w0;
}

// The exact angle at time t of the first quarter swing, by bisection of time_to.
double angle_at(double t, double theta0, double w0) {
  double lo = 0.0, hi = theta0;  // time_to decreases with theta
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (time_to(mid, theta0, w0) > t ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double energy(const Pendulum& p) {
  const rigid::RigidBody& rb = p.body();
  // Kinetic about the hinge plus potential (centre of mass height y).
  return 0.5 * rb.inertia_axis * rb.now.rate * rb.now.rate + rb.mass * kG * rb.now.x.y();
}

}  // namespace

TEST(RigidBodyValidation, HingedPlatePendulumMatchesTheExactLargeAmplitudeSolution) {
  const double theta0 = 60 * kDeg, dt = 1e-4;
  Pendulum p(theta0, -179 * kDeg, 179 * kDeg, 0.0, dt);
  const rigid::RigidBody& rb = p.body();
  // Block of 1 mm cubes: the lattice sum with each cube's own inertia is exact (round-off).
  const double m = p.mass(), inertia = m * (p.a * p.a / 12 + p.b * p.b / 3);
  EXPECT_NEAR(rb.mass, m, 1e-12 * m);
  EXPECT_NEAR(rb.inertia_axis, inertia, 1e-12 * inertia);
  const double w0 = p.w0();
  const double period = 4 * elliptic_k(std::sin(0.5 * theta0)) / w0;
  const double e0 = energy(p);
  double worst_angle = 0, worst_energy = 0, prev = rb.now.angle;
  std::vector<double> down;  // times the angle passes 0 going down
  while (p.s.time < 1.4 * period) {
    p.integ.step(p.s);
    const double th = rb.now.angle;
    if (p.s.time < 0.25 * period)
      worst_angle = std::max(worst_angle, std::fabs(th - angle_at(p.s.time, theta0, w0)));
    worst_energy = std::max(worst_energy, std::fabs(energy(p) - e0));
    if (prev > 0 && th <= 0) down.push_back(p.s.time - dt * th / (th - prev));
    prev = th;
  }
  ASSERT_EQ(down.size(), 2u);
  const double measured = down[1] - down[0];
  const double swing = m * kG * 0.5 * p.b * (1 - std::cos(theta0));  // the energy exchanged
  std::printf(
      "pendulum: period %.6f s vs exact %.6f s (small-angle %.6f), error %.2e; angle "
      "error over the first quarter %.2e rad; energy drift %.2e of the swing\n",
      measured, period, 2 * kPi / w0, measured / period - 1, worst_angle, worst_energy / swing);
  // Position Verlet's phase error is O((w0 dt)^2) = 7e-6 here; bounds 1e-4 (period) and 1e-4
  // rad (angle) leave room for the crossing's linear interpolation. The small-angle period is
  // 7 % off, so an answer that ignored the amplitude fails.
  EXPECT_NEAR(measured / period, 1.0, 1e-4);
  EXPECT_LT(worst_angle, 1e-4);
  // The symplectic scheme keeps energy within O((w0 dt)^2) of its start: 1e-4 of the swing.
  EXPECT_LT(worst_energy / swing, 1e-4);
}

TEST(RigidBodyValidation, HingedPlateHitsItsStopAndReboundsWithTheRestitution) {
  const double theta0 = 60 * kDeg, stop = -30 * kDeg, e = 0.5, dt = 1e-4;
  Pendulum p(theta0, stop, 85 * kDeg, e, dt);
  const rigid::RigidBody& rb = p.body();
  const double w0 = p.w0();
  // Impact: down from 60 deg past 0 to -30 deg; by symmetry t(0 -> -30) = t(30 -> 0).
  const double t_hit = 2 * time_to(0, theta0, w0) - time_to(-stop, theta0, w0);
  const double rate_hit = -w0 * std::sqrt(2 * (std::cos(stop) - std::cos(theta0)));
  // Back up from the stop with e^2 of the kinetic energy.
  const double c_r = std::cos(stop) - e * e * (std::cos(stop) - std::cos(theta0));
  const double theta_r = std::acos(c_r);
  double peak = -1;
  while (p.s.time < t_hit + 1.2 * kPi / w0) {  // past the peak, before the next impact
    p.integ.step(p.s);
    if (rb.impacts) peak = std::max(peak, rb.now.angle);
  }
  ASSERT_GE(rb.impacts, 1);
  std::printf(
      "stop: impact at %.5f s (exact %.5f), rate %.4f rad/s (exact %.4f), rebound %.4f "
      "(-e x impact %.4f); swings back to %.3f deg (exact %.3f)\n",
      rb.last_impact_time, t_hit, rb.last_impact_rate, rate_hit, rb.last_rebound_rate,
      -e * rb.last_impact_rate, peak / kDeg, theta_r / kDeg);
  EXPECT_EQ(rb.impacts, 1);
  // The impact is seen at the end of the step that crosses the stop: within one step of the
  // exact time, its rate within dt x the angular acceleration there (w0^2 sin 30 deg dt, 0.15 %
  // of the rate): bound 0.2 %.
  EXPECT_NEAR(rb.last_impact_time, t_hit, 1.5 * dt);
  EXPECT_NEAR(rb.last_impact_rate / rate_hit, 1.0, 2e-3);
  EXPECT_DOUBLE_EQ(rb.last_rebound_rate, -e * rb.last_impact_rate);
  // The swing back follows from the rebound rate: 0.2 % of the rate is 0.034 deg here.
  EXPECT_NEAR(peak / kDeg, theta_r / kDeg, 0.05);
}

namespace {

constexpr double kRho0 = 1000.0;

fluid::FluidParams still_water(double H) {
  fluid::FluidParams p;
  p.eos.rho0 = kRho0;
  p.eos.c0 = 10 * std::sqrt(2 * kG * H);
  p.viscosity = 0.0;
  p.terms.laminar = false;
  p.terms.alpha = 0.05;  // artificial viscosity: damps the start-up waves, pair-symmetric
  p.terms.density_diffusion = "fourtakas2019";
  return p;
}

// A 2-D tank H x H of water, the lattice particles where `in_body` holds turned into the rigid
// body rp.body (kind rigid_body), gravity, the fluid and the rigid-body model, the water at its
// hydrostatic density.
struct BodyInTank {
  System s;
  Symplectic integ{StepControl{Scheme::Symplectic, 40, 0.0, 1.0}};
  rigid::RigidBodyModel* model = nullptr;
  BodyInTank(double H, double dp, double wall_top,
             const std::function<bool(const double*)>& in_body, const rigid::RigidBodyParams& rp) {
    testcase::add_tank_xy(s, H, H, wall_top, dp, kRho0, false);
    const int b = s.store.add_body(rp.body, "rigid_body");
    int32_t* body = s.store.ints(ParticleStore::kBodyField);
    const double* x = s.store.real("position");
    for (size_t i = 0; i < s.store.size(); ++i)
      if (body[i] == 0 && in_body(x + 3 * i)) body[i] = b;
    s.grid.sort(s.store);
    s.gravity = {0, -kG, 0};
    const fluid::FluidParams fp = still_water(H);
    s.add(std::make_unique<fluid::FluidModel>(fp));
    model = static_cast<rigid::RigidBodyModel*>(
        &s.add(std::make_unique<rigid::RigidBodyModel>(std::vector<rigid::RigidBodyParams>{rp})));
    integ.setup(s);
    double* rho = s.store.real("density");
    x = s.store.real("position");
    const BodyRange& f = s.store.body("fluid");
    for (size_t i = f.begin; i < f.end; ++i)
      rho[i] = fp.eos.density(kRho0 * kG * (H - x[3 * i + 1]));
  }
  const rigid::RigidBody& body() const { return model->bodies()[0]; }
};

}  // namespace

TEST(RigidBodyValidation, FixedBlockInHydrostaticTankFeelsArchimedesBuoyancy) {
  // 2-D tank 16 x 16 dp of water (H = 0.1 m), a 6 x 6 dp block fixed at its centre; from the
  // hydrostatic density; the force averaged over the last half of 0.5 s.
  const double H = 0.1, dp = H / 16, t_end = 0.5;
  const double lo = 5 * dp, hi = 11 * dp;
  rigid::RigidBodyParams rp;
  rp.body = "block";
  rp.constraint = rigid::Constraint::Fixed;
  rp.density = 3000;
  BodyInTank t(
      H, dp, 1.3 * H,
      [&](const double* x) { return x[0] > lo && x[0] < hi && x[1] > lo && x[1] < hi; }, rp);
  System& s = t.s;
  const rigid::RigidBody& rb = t.body();
  ASSERT_EQ(s.store.body("block").size(), 36u);
  double fx = 0, fy = 0;
  long n = 0;
  while (s.time < t_end) {
    t.integ.step(s);
    if (s.time < 0.5 * t_end) continue;
    fx += rb.fluid_force.x(), fy += rb.fluid_force.y(), ++n;
  }
  fx /= n, fy /= n;
  const double archimedes = kRho0 * kG * 36 * dp * dp;  // per unit depth, N/m
  std::printf(
      "buoyancy: fluid force on the block (%.4f, %.4f) N/m vs rho g V = %.4f N/m, error "
      "%+.4f; %ld steps\n",
      fx, fy, archimedes, fy / archimedes - 1, s.step);
  // The DBC tank's bottom pressure settles 1.4-2 % above rho g depth (Hydrostatic validation);
  // the block's top and bottom see the same offset, so 2 % on the net force is our bound.
  EXPECT_NEAR(fy / archimedes, 1.0, 0.02);
  EXPECT_LT(std::fabs(fx), 0.01 * archimedes);  // symmetric tank: no sideways force
  EXPECT_TRUE(rb.now.x.isApprox(rb.x0));        // fixed: not moved
}

TEST(RigidBodyValidation, CylinderReleasedInStillWaterAcceleratesWithItsAddedMass) {
  // 2-D tank 80 x 80 dp of water (0.2 m), a free circular cylinder of 4 dp radius (52 lattice
  // particles) and density 3000 kg/m^3 at its centre, from the hydrostatic density. Reference
  // (potential flow): a = (rho_s - rho_f) g / (rho_s + C_m rho_f), C_m = 1 for a circle in 2-D
  // (+2 % for the tank's confinement, W/D = 10). Measured: the mean acceleration v / t over the
  // first 10 ms, one sound crossing of the tank (W / c0), at 0.05 m/s.
  const double H = 0.2, dp = H / 80, R = 4 * dp, rho_s = 3000, t_end = 0.01;
  rigid::RigidBodyParams rp;
  rp.body = "cylinder";
  rp.density = rho_s;
  BodyInTank t(
      H, dp, 1.2 * H,
      [&](const double* x) { return std::hypot(x[0] - 0.5 * H, x[1] - 0.5 * H) < R; }, rp);
  const System& s = t.s;
  while (s.time < t_end) t.integ.step(t.s);
  const rigid::RigidBody& rb = t.body();
  const double a = rb.now.v.y() / s.time;
  const double want = -(rho_s - kRho0) * kG / (rho_s + kRho0);
  const double bare = -(rho_s - kRho0) * kG / rho_s;  // without added mass
  std::printf(
      "cylinder: mean acceleration over %.4f s %.4f m/s^2 vs (rho_s - rho_f) g / (rho_s "
      "+ C_m rho_f) = %.4f (C_m = 1), %+.4f; without added mass %.4f; %ld steps\n",
      s.time, a, want, a / want - 1, bare, s.step);
  // Bound 5 %: the DBC body's surface lies about dp/2 outside its particles, R / dp = 4, so its
  // effective radius (and C_m's reference) is uncertain by some 10 %; without added mass the
  // answer would be 33 % off.
  EXPECT_NEAR(a / want, 1.0, 0.05);
}
