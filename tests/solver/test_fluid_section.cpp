// solver.fluid declared once: each key bound to its field, the structs' defaults are the case's,
// and removed keys name where the value lives now.
#include <gtest/gtest.h>

#include "valvesph/solver/run/fluid_section.hpp"
#include "valvesph/solver/run/scenario.hpp"

namespace vsph::solver {
namespace {

std::shared_ptr<Schema> aortic_solver_schema() {
  return solver_schema({{"aortic_fsi", declare_fluid, nullptr}});
}

Config engine_defaults() {
  return aortic_solver_schema()->load(json::object(), "solver").section("engine");
}

TEST(FluidSection, DefaultsAreTheCases) {
  const std::vector<std::string> drift = fluid_section_binding().differing_defaults({});
  EXPECT_TRUE(drift.empty()) << "solver.fluid and FluidSection{} disagree on " << drift.front();
  // The derived fields too: c0 from the factor, the terms from their names.
  const FluidSection read = read_fluid_section(
      fluid_section_binding().shared()->load(json::object(), "solver.fluid"), engine_defaults());
  const FluidSection plain;
  EXPECT_DOUBLE_EQ(read.fluid.eos.c0, plain.fluid.eos.c0);
  EXPECT_EQ(read.fluid.terms.sps, plain.fluid.terms.sps);
  EXPECT_EQ(read.fluid.terms.laminar, plain.fluid.terms.laminar);
  EXPECT_EQ(read.leak.stop, plain.leak.stop);
  EXPECT_EQ(read.fluid.density_band, plain.fluid.density_band);
}

TEST(FluidSection, EachKeyReachesItsModel) {
  const json j{{"viscosity", 3.5},
               {"max_speed", 1.5},
               {"turbulence", "none"},
               {"wall_leak", "warn"},
               {"wall_leak_tolerance", 2},
               {"shifting_coefficient", 3},
               {"wall_collision_limit", 0.25}};
  const FluidSection s = read_fluid_section(
      fluid_section_binding().shared()->load(j, "solver.fluid"), engine_defaults());
  EXPECT_DOUBLE_EQ(s.fluid.viscosity, 3.5e-3);
  EXPECT_DOUBLE_EQ(s.fluid.eos.c0, 15.0);
  EXPECT_FALSE(s.fluid.terms.sps);
  EXPECT_FALSE(s.leak.stop);
  EXPECT_DOUBLE_EQ(s.leak.leak.tolerance, 2.0);
  EXPECT_DOUBLE_EQ(s.shift.coefficient, 3.0);
  EXPECT_DOUBLE_EQ(s.collision.limit, 0.25);
}

TEST(FluidSection, TheOldSmoothingFactorKeyNamesTheParticlesStage) {
  try {
    aortic_solver_schema()->load(json{{"engine", {{"h_factor", 1.4}}}}, "solver");
    FAIL() << "accepted solver.engine.h_factor";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("solver.engine.h_factor: this key is gone; set "
                                         "particles.smoothing_factor"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace vsph::solver
