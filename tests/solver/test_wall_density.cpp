// Dynamic boundary (DBC) walls with wall_density_max 2: a wall particle above 2 rho0 is a blow-up
// (a wall compressed without bound shoots the fluid off it), reported like a fluid particle's;
// one at 1.3 rho0 (the fluid band's edge) is not.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "valvesph/solver/fluid/fluid_model.hpp"
#include "valvesph/solver/integrator.hpp"

using namespace vsph::solver;

namespace {

constexpr double kDp = 1e-3;

// Bodies: 0 wall (one 12 x 9 layer at z = 0.5 dp, periodic in y), 1 fluid, 2 a second fluid
// body; two layers of each above the wall, over x < 6 dp and x > 6 dp, at rest.
System wall_under_two_fluids() {
  System s;
  s.store.add_body("wall", "boundary");
  s.store.add_body("fluid", "fluid");
  s.store.add_body("fluid_2", "fluid");
  s.store.add_real("position", 3, "m");
  s.store.add_real("velocity", 3, "m/s");
  s.store.add_real("density", 1, "kg/m^3");
  for (int b = 0; b < 3; ++b) {
    std::vector<double> p;
    for (int k = 0; k < (b == 0 ? 1 : 2); ++k)
      for (int j = 0; j < 9; ++j)
        for (int i = 0; i < 12; ++i) {
          if (b == 1 && i >= 6) continue;
          if (b == 2 && i < 6) continue;
          p.insert(p.end(), {(i + 0.5) * kDp, (j + 0.5) * kDp, (b == 0 ? 0.5 : k + 1.5) * kDp});
        }
    const size_t first = s.store.append(b, p.size() / 3);
    std::copy(p.begin(), p.end(), s.store.real("position") + 3 * first);
    for (size_t i = first; i < first + p.size() / 3; ++i) {
      s.store.real("density")[i] = 1000.0;
    }
  }
  Domain d;
  d.lo = {-3 * kDp, 0, -3 * kDp};
  d.hi = {15 * kDp, 9 * kDp, 6 * kDp};
  d.periodic = {false, true, false};
  s.spacing = kDp;
  s.configure(d, 1.4 * kDp);
  return s;
}

fluid::FluidParams water() {
  fluid::FluidParams p;
  p.terms.sps = false;  // laminar only (the case default adds SPS)
  p.eos.rho0 = 1000, p.eos.c0 = 20;
  p.wall_density_max = 2.0;
  return p;
}

}  // namespace

TEST(DynamicWall, DensityAboveTheBandIsABlowUpNamingTheWallParticle) {
  System s = wall_under_two_fluids();
  s.add(std::make_unique<fluid::FluidModel>(water()));
  TimeIntegrator integ;
  integ.setup(s);
  s.store.real("density")[s.store.body("wall").begin + 8] = 1300.0;  // the fluid band's edge
  EXPECT_NO_THROW(integ.step(s));
  s.store.real("density")[s.store.body("wall").begin + 7] = 2100.0;  // wall_density_max 2 rho0
  try {
    integ.step(s);
    FAIL() << "no blow-up";
  } catch (const BlowUp& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("boundary particle"), std::string::npos) << m;
    EXPECT_NE(m.find("of body wall"), std::string::npos) << m;
    EXPECT_NE(m.find("outside [1000.000000, 2000.000000]"), std::string::npos) << m;
    EXPECT_NE(m.find("wall_boundary mdbc"), std::string::npos) << m;
  }
}
