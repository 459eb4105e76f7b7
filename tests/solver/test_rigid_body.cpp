// Rigid bodies (solver/rigid): a free body in vacuum falls as x0 + g t^2 / 2 and moves as one;
// a torque-free spinning block keeps its angular momentum and energy; a dense block sinking in a
// 2-D tank whose walls are a fixed rigid body: the total momentum of fluid and block changes by
// gravity and the walls' force only; a checkpointed run resumes bit-identically; bad bodies and
// hinges are refused with one line naming them. About 3 s of CPU on one core.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "../validation/sph_case.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/solver/rigid/rigid_body.hpp"
#include "valvesph/solver/run/checkpoint.hpp"

using namespace vsph::solver;

namespace {

constexpr double kDp = 1e-3, kG = 9.81;

// A block of lattice particles (body "block", kind rigid_body) in an empty 3-D box.
struct VacuumBlock {
  System s;
  TimeIntegrator integ{StepControl{Scheme::Symplectic, 40, 1e-4}};
  rigid::RigidBodyModel* model = nullptr;
  VacuumBlock() {
    s.store.add_body("block", "rigid_body");
    s.store.add_real("position", 3, "m");
    testcase::add_lattice(s, 0, {-3 * kDp, -2 * kDp, -1 * kDp}, {3 * kDp, 2 * kDp, 1 * kDp}, kDp);
    Domain d;
    d.lo = {-0.05, -0.05, -0.05};
    d.hi = {0.05, 0.05, 0.05};
    s.spacing = kDp;
    s.configure(d, 1.4 * kDp);
  }
  void add(rigid::RigidBodyParams p) {
    p.body = "block";
    if (p.density == 0) p.density = 1000;
    model = static_cast<rigid::RigidBodyModel*>(
        &s.add(std::make_unique<rigid::RigidBodyModel>(std::vector<rigid::RigidBodyParams>{p})));
    integ.setup(s);
  }
  const rigid::RigidBody& body() const { return model->bodies()[0]; }
};

std::string setup_error(rigid::RigidBodyParams p) {
  VacuumBlock v;
  try {
    v.add(p);
  } catch (const vsph::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RigidBody, FreeBodyFallsUnderGravityAsOne) {
  VacuumBlock v;
  v.s.gravity = {0, 0, -kG};
  v.add({});
  const Eigen::Vector3d x0 = v.body().now.x;
  for (int k = 0; k < 200; ++k) v.integ.step(v.s);
  const double t = v.s.time;
  EXPECT_NEAR(v.body().now.x.z(), x0.z() - 0.5 * kG * t * t, 1e-12);
  EXPECT_NEAR(v.body().now.v.z(), -kG * t, 1e-12);
  // Every particle moved by the same displacement and carries the body's velocity.
  const double* x = v.s.store.real("position");
  const double* off = v.s.store.real("rigid_offset");
  const double* u = v.s.store.real("velocity");
  for (size_t i = 0; i < v.s.store.size(); ++i) {
    EXPECT_NEAR(x[3 * i + 2] - off[3 * i + 2], v.body().now.x.z(), 1e-12);
    EXPECT_NEAR(u[3 * i + 2], -kG * t, 1e-12);
  }
}

TEST(RigidBody, TorqueFreeSpinKeepsAngularMomentumAndEnergy) {
  VacuumBlock v;
  // Spin about a tilted axis (not principal: the block tumbles).
  const Eigen::Vector3d w(30, 50, 80);
  double* x = v.s.store.real("position");
  v.s.store.add_real("velocity", 3, "m/s");
  double* u = v.s.store.real("velocity");
  for (size_t i = 0; i < v.s.store.size(); ++i) {
    const Eigen::Vector3d r(x[3 * i], x[3 * i + 1], x[3 * i + 2]), vi = w.cross(r);
    for (int a = 0; a < 3; ++a) u[3 * i + a] = vi[a];
  }
  v.add({});
  const rigid::RigidBody& rb = v.body();
  const Eigen::Vector3d l0 = rb.now.l;
  const double e0 = 0.5 * rb.omega().dot(rb.now.l);
  EXPECT_NEAR((rb.omega() - w).norm(), 0.0, 1e-9 * w.norm());  // read from the particles
  double drift = 0;
  for (int k = 0; k < 2000; ++k) {  // 0.2 s, ~2.6 turns
    v.integ.step(v.s);
    drift = std::max(drift, std::fabs(0.5 * rb.omega().dot(rb.now.l) / e0 - 1));
  }
  std::printf("spin: energy drift %.2e, |R^T R - I| %.2e\n", drift,
              (rb.now.r.transpose() * rb.now.r - Eigen::Matrix3d::Identity()).norm());
  EXPECT_NEAR((rb.now.l - l0).norm(), 0.0, 1e-14 * l0.norm());  // no torque: L constant
  // Second-order rotation update: energy drift 7e-7 (bound 1e-5); the first-order update (the
  // second half turn at the rate of R^{n+1/2}) drifted 6.6e-3.
  EXPECT_LT(drift, 1e-5);
  EXPECT_LT((rb.now.r.transpose() * rb.now.r - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  // Particle distances are kept (rigid): the first to the last.
  const size_t n = v.s.store.size() - 1;
  x = v.s.store.real("position");
  const double* off = v.s.store.real("rigid_offset");
  const double d_now = std::hypot(x[0] - x[3 * n], x[1] - x[3 * n + 1], x[2] - x[3 * n + 2]);
  const double d_ref =
      std::hypot(off[0] - off[3 * n], off[1] - off[3 * n + 1], off[2] - off[3 * n + 2]);
  EXPECT_NEAR(d_now, d_ref, 1e-12);
  // Eq. 10: each particle moves with V + Omega x (r - X).
  const double* u1 = v.s.store.real("velocity");
  const Eigen::Vector3d r(x[3 * n] - rb.now.x.x(), x[3 * n + 1] - rb.now.x.y(),
                          x[3 * n + 2] - rb.now.x.z());
  const Eigen::Vector3d want = rb.now.v + rb.omega().cross(r);
  EXPECT_NEAR((Eigen::Vector3d(u1[3 * n], u1[3 * n + 1], u1[3 * n + 2]) - want).norm(), 0.0,
              1e-12 * want.norm());
  EXPECT_GT(want.norm(), 0.1);
}

namespace {

// 2-D tank (16 x 16 dp of water, H = 0.1 m) whose walls are a fixed rigid body "wall", with a
// 4 x 4 dp free block of density 3000 kg/m^3 at mid-depth (body "block").
struct SinkingBlock {
  static constexpr double H = 0.1, dp = H / 16, rho0 = 1000;
  System s;
  TimeIntegrator integ{StepControl{}};
  rigid::RigidBodyModel* model = nullptr;
  fluid::FluidParams fp;
  SinkingBlock() {
    testcase::add_tank_xy(s, H, H, 1.3 * H, dp, rho0, false);
    s.store.body(1).kind = "rigid_body";
    const int block = s.store.add_body("block", "rigid_body");
    int32_t* body = s.store.ints(ParticleStore::kBodyField);
    const double* x = s.store.real("position");
    for (size_t i = 0; i < s.store.size(); ++i) {
      const double* p = x + 3 * i;
      if (body[i] == 0 && std::fabs(p[0] - 8 * dp) < 2 * dp && std::fabs(p[1] - 9 * dp) < 2 * dp)
        body[i] = block;
    }
    s.grid.sort(s.store);
    s.gravity = {0, -kG, 0};
    fp.eos.rho0 = rho0;
    fp.eos.c0 = 10 * std::sqrt(2 * kG * H);
    fp.viscosity = 0.0;
    fp.terms.laminar = false;  // the Adami wall velocity is not pair-symmetric (see below)
    fp.terms.alpha = 0.05;
    s.add(std::make_unique<fluid::FluidModel>(fp));
    rigid::RigidBodyParams wall, blk;
    wall.body = "wall", wall.constraint = rigid::Constraint::Fixed, wall.density = 1;
    blk.body = "block", blk.density = 3000;
    model = static_cast<rigid::RigidBodyModel*>(&s.add(
        std::make_unique<rigid::RigidBodyModel>(std::vector<rigid::RigidBodyParams>{wall, blk})));
    integ.setup(s);
    start_hydrostatic();
  }
  void start_hydrostatic() {
    double* rho = s.store.real("density");
    const double* x = s.store.real("position");
    const BodyRange& f = s.store.body("fluid");
    for (size_t i = f.begin; i < f.end; ++i)
      rho[i] = fp.eos.density(rho0 * kG * (H - x[3 * i + 1]));
  }
  const rigid::RigidBody& wall() const { return model->bodies()[0]; }
  const rigid::RigidBody& block() const { return model->bodies()[1]; }
  // Total momentum: fluid particles (their mass) and the block (its rigid mass).
  Eigen::Vector3d momentum() const {
    const double* m = s.store.real("mass");
    const double* v = s.store.real("velocity");
    const BodyRange& f = s.store.body("fluid");
    Eigen::Vector3d p = block().mass * block().now.v;
    for (size_t i = f.begin; i < f.end; ++i) p += m[i] * Eigen::Vector3d(v[3 * i], v[3 * i + 1], 0);
    return p;
  }
  double fluid_mass() const {
    const double* m = s.store.real("mass");
    const BodyRange& f = s.store.body("fluid");
    double sum = 0;
    for (size_t i = f.begin; i < f.end; ++i) sum += m[i];
    return sum;
  }
};

}  // namespace

TEST(RigidBody, MomentumOfFluidAndSinkingBlockChangesByGravityAndWallForceOnly) {
  SinkingBlock t;
  const Eigen::Vector3d g(0, -kG, 0);
  const double mtot = t.fluid_mass() + t.block().mass;
  const Eigen::Vector3d p0 = t.momentum();
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero();  // sum of dt (M g - F_walls on the fluid)
  double v_early = 0, t_early = 0;
  while (t.s.time < 0.1) {
    t.integ.step(t.s);
    // Symplectic: each velocity update uses the rates of the mid-step evaluation, the last one.
    impulse += t.s.dt * (mtot * g - t.wall().fluid_force);
    if (t_early == 0 && t.s.time >= 0.02) v_early = t.block().now.v.y(), t_early = t.s.time;
  }
  const Eigen::Vector3d dp = t.momentum() - p0;
  const double scale = mtot * kG * t.s.time;
  std::printf(
      "momentum: change (%.6e, %.6e) vs impulse (%.6e, %.6e) N s/m, residual %.2e of "
      "M g t; block velocity %.4f m/s, mean acceleration over the first %.3f s %.3f m/s^2 "
      "((rho_s - rho_f) g / rho_s = %.3f without added mass); %ld steps\n",
      dp.x(), dp.y(), impulse.x(), impulse.y(), (dp - impulse).norm() / scale, t.block().now.v.y(),
      t_early, v_early / t_early, 2.0 / 3.0 * kG, t.s.step);
  EXPECT_LT(t.block().now.v.y(), -0.05);  // it sinks
  // Pair forces are equal and opposite: the balance holds to round-off over the steps (bound
  // 1e-9 of M g t; measured 1e-16). Dropping the particle mass from the summed force fails it.
  EXPECT_LT((dp - impulse).norm(), 1e-9 * scale);
}

TEST(RigidBody, ResumedRunIsBitIdentical) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("rigid_resume_" + std::to_string(::getpid()) + ".h5");
  SinkingBlock a;
  for (int k = 0; k < 30; ++k) a.integ.step(a.s);
  write_checkpoint(file, a.s);
  for (int k = 0; k < 30; ++k) a.integ.step(a.s);
  SinkingBlock b;
  read_checkpoint(file, b.s);
  std::filesystem::remove(file);
  for (int k = 0; k < 30; ++k) b.integ.step(b.s);
  ASSERT_EQ(a.s.store.size(), b.s.store.size());
  EXPECT_EQ(a.s.time, b.s.time);
  const double *xa = a.s.store.real("position"), *xb = b.s.store.real("position");
  const double *va = a.s.store.real("velocity"), *vb = b.s.store.real("velocity");
  size_t differ = 0;
  for (size_t i = 0; i < 3 * a.s.store.size(); ++i) differ += xa[i] != xb[i] || va[i] != vb[i];
  EXPECT_EQ(differ, 0u);
  EXPECT_EQ(a.block().now.x, b.block().now.x);
  EXPECT_EQ(a.block().now.l, b.block().now.l);
  EXPECT_NE(a.block().now.x, a.block().x0);  // it moved
}

// Gravity presses a hinged block onto its upper stop from the start: it rests there, with no
// impact counted, in both schemes (without the resting rule it bounced on in ever smaller
// impacts, one counted every few steps).
TEST(RigidBody, BodyRestingOnItsStopStaysWithoutImpacts) {
  for (Scheme scheme : {Scheme::Symplectic, Scheme::Verlet}) {
    VacuumBlock v;
    v.integ = TimeIntegrator(StepControl{scheme, 40, 1e-4});
    v.s.gravity = {0, -kG, 0};
    rigid::RigidBodyParams p;
    p.constraint = rigid::Constraint::Hinge;
    p.hinge.point = {0.01, 0, 0};  // the block beside its hinge: gravity turns it up (+z)
    p.hinge.angle0 = 0.1, p.hinge.angle_min = -1, p.hinge.angle_max = 0.1;
    p.hinge.restitution = 0.5;
    v.add(p);
    for (int k = 0; k < 200; ++k) v.integ.step(v.s);
    EXPECT_GT(v.body().torque.z(), 0.0);  // into the stop
    EXPECT_EQ(v.body().now.angle, 0.1);
    EXPECT_EQ(v.body().impacts, 0) << (scheme == Scheme::Verlet ? "verlet" : "symplectic");
  }
}

TEST(RigidBody, BadBodiesAndHingesAreRefusedNamingThem) {
  rigid::RigidBodyParams p;
  p.name = "leaflet_1";
  p.constraint = rigid::Constraint::Hinge;
  p.hinge.point = {0, 0.01, 0};
  p.hinge.axis = {0, 0, 0};
  EXPECT_NE(setup_error(p).find("rigid body 'leaflet_1': hinge axis missing"), std::string::npos);
  p.hinge.axis = {1, 0, 0};
  p.hinge.angle_min = 30 * M_PI / 180, p.hinge.angle_max = 85 * M_PI / 180;
  p.hinge.angle0 = 20 * M_PI / 180;
  EXPECT_NE(setup_error(p).find("'leaflet_1': starts at 20 deg, outside its stops [30, 85] deg"),
            std::string::npos)
      << setup_error(p);
  p.hinge.angle0 = 30 * M_PI / 180;
  EXPECT_EQ(setup_error(p), "");  // at the closed stop: accepted
  p.hinge.restitution = 1.5;
  EXPECT_NE(setup_error(p).find("restitution 1.5 outside [0, 1]"), std::string::npos);
  p.hinge.restitution = 0;
  p.part = 2;
  EXPECT_NE(setup_error(p).find("has no field part"), std::string::npos);
  p.part = -1;
  p.density = -1;
  EXPECT_NE(setup_error(p).find("density -1 kg/m^3 must be positive"), std::string::npos);
  EXPECT_THROW(rigid::constraint_from_string("slider"), vsph::Error);
  EXPECT_EQ(rigid::constraint_from_string("hinge"), rigid::Constraint::Hinge);
}
