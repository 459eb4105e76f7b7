// Two elastic blocks colliding through the Wang et al. contact (mitral SPH paper eq. 5-6):
// no interpenetration beyond the contact distance (10 % of delta_c allowed: a pair may close
// by one step's relative motion before the impulse acts), total momentum within 1 % (issue 6;
// the pairwise impulses conserve it to round-off).
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include "structure_fixtures.hpp"
#include "valvesph/structure/solid_stepper.hpp"
#include "valvesph/structure/surface_normals.hpp"
#include "valvesph/structure/tlsph_reference.hpp"

using namespace vsph::structure;
using vsph::structure::testing::add_box;

TEST(BlockCollision, NoInterpenetrationAndMomentumConserved) {
  const double dp = 1e-3, rho = 1000.0, speed = 1.0;
  SolidBody b;
  add_box(b, Vec3(0, 0, 0), 5, 5, 5, dp, rho, 0, 0);
  const size_t n0 = b.size();
  add_box(b, Vec3(7.5 * dp, 1.5 * dp, 0.5 * dp), 5, 5, 5, dp, rho, 1, 1);  // offset: oblique
  SolidModel model;
  model.material = {1.0e6, 0.3, rho};
  model.kernel = WendlandC2(1.3 * dp);
  model.viscosity.alpha = 0.5;
  model.contact_on = true;
  model.contact.distance = dp;
  model.contact.friction = 0.05;
  model.contact.exclusion = model.kernel.support();
  model.configure();
  build_reference(b, model.kernel);
  estimate_reference_normals(b);
  for (size_t i = 0; i < b.size(); ++i) b.v[i] = Vec3(i < n0 ? speed : -speed, 0, 0);
  const Vec3 p0 = b.momentum();
  const double pscale = b.mass[0] * b.size() * speed;

  auto min_gap = [&] {
    double d = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < n0; ++i)
      for (size_t k = n0; k < b.size(); ++k) d = std::min(d, (b.x[i] - b.x[k]).norm());
    return d;
  };
  StepHooks hooks;
  StepState state;
  const double dt = model.stable_dt(2 * speed);
  double t = 0.0, closest = min_gap();
  size_t contact_steps = 0;
  while (t < 2.5e-3) {
    step(b, model, hooks, t, dt, state);
    t += dt;
    closest = std::min(closest, min_gap());
    if (state.stats.pairs > 0) ++contact_steps;
  }
  Vec3 v0 = Vec3::Zero(), v1 = Vec3::Zero();
  for (size_t i = 0; i < b.size(); ++i) (i < n0 ? v0 : v1) += b.v[i] / double(n0);
  const double drift = (b.momentum() - p0).norm() / pscale;
  std::printf(
      "block collision: dt=%.3e s, %zu contact steps, closest %.3f delta_c, momentum "
      "drift %.2e, block speeds after %.3f / %.3f m/s\n",
      dt, contact_steps, closest / dp, drift, v0.x(), v1.x());
  EXPECT_GT(contact_steps, 5u) << "the blocks never touched";
  EXPECT_GT(closest, 0.9 * dp);
  EXPECT_LT(drift, 0.01);
  EXPECT_LT(v0.x(), 0.5 * speed) << "block 0 was not stopped by the contact";
  EXPECT_GT(v1.x(), -0.5 * speed);
}
