// The aortic_fsi scenario's System as valvesph-solve builds it from the particles stage's
// particles.h5 and the case's solver section: what run_fluid steps, and what a benchmark times.
#pragma once
#include <memory>
#include <string>

#include "valvesph/core/stage.hpp"
#include "valvesph/solver/fluid/fluid_model.hpp"
#include "valvesph/solver/integrator.hpp"

namespace vsph::solver {

struct FluidSetup {
  System s;  // models added and set up, store sorted
  std::unique_ptr<TimeIntegrator> integ;
  fluid::FluidModel* fluid = nullptr;  // owned by s.models
  double to_physical = 0.0;            // results' pressure = SPH pressure + this (Pa)
  std::string input;                   // the particles file read
};

/// Reads ctx.in_dirs[0]/particles.h5 and the resolved "solver" section; adds the open
/// boundaries, fluid, mechanical valve, shifting, wall collision and leak check in the order
/// they act, and sets up the integrator. Throws naming the file or key on bad input.
std::unique_ptr<FluidSetup> setup_fluid(const StageContext& ctx);

}  // namespace vsph::solver
