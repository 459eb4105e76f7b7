// solver.fluid of the aortic_fsi scenario: every key declared once (declare_fluid) and bound to
// the field of the model parameters that holds it.
#pragma once
#include <array>
#include <string>

#include "valvesph/core/schema_binding.hpp"
#include "valvesph/solver/fluid/fluid_model.hpp"
#include "valvesph/solver/fluid/particle_shifting.hpp"
#include "valvesph/solver/fluid/wall_collision.hpp"
#include "valvesph/solver/fluid/wall_leak.hpp"

namespace vsph::solver {

/// What solver.fluid sets: the fluid model's parameters and those of the models beside it.
struct FluidSection {
  fluid::FluidParams fluid;  // c0 = sound_speed_factor x max_speed; terms from their names
  double sound_speed_factor = 10.0;
  std::string viscosity_model = "lo_shao2002";
  std::string turbulence = "dalrymple_rogers2006";
  std::array<double, 3> gravity{0.0, 0.0, 0.0};
  std::string shifting = "off";  // or "fickian"
  fluid::ShiftingParams shift;
  std::string wall_collision = "plastic";  // or "off"
  fluid::WallCollisionParams collision;
  std::string wall_leak = "stop";  // "warn", "off"
  fluid::WallLeakCheckParams leak;
};

/// The bound keys of solver.fluid (its schema is binding().shared()).
const Binding<FluidSection>& fluid_section_binding();

/// Reads and checks a resolved solver.fluid section; `engine` (solver.engine) gives the pair
/// precision and the CFL number.
FluidSection read_fluid_section(const Config& fluid, const Config& engine);

}  // namespace vsph::solver
