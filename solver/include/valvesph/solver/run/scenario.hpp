// valvesph-solve: the stage (section "solver", one --in: the particles folder) and its table
// of scenarios. Each scenario declares its subsections of "solver" and runs the simulation.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "valvesph/core/config.hpp"
#include "valvesph/core/stage.hpp"
#include "valvesph/solver/run/run_loop.hpp"

namespace vsph::solver {

struct Scenario {
  std::string name;                       // the case's "scenario"
  std::function<void(Schema&)> declare;   // adds its subsections to the "solver" schema
  std::function<void(StageContext&)> run;  // runs it (outputs, checkpoints, summary)
};

/// The scenario table (solver/app/scenarios.cpp).
const std::vector<Scenario>& scenarios();

/// The common subsections (engine, time, output) plus every scenario's.
std::shared_ptr<Schema> solver_schema(const std::vector<Scenario>& table);

/// The stage description for run_stage; dispatches on the case's scenario.
StageSpec solver_stage(const std::vector<Scenario>& table);

/// The case's solver.time section (every scenario's) as a schedule whose results begin at
/// `start`: to start + duration (0: one cycle_period), outputs and checkpoints.
RunSchedule read_time_section(const Config& time, double start = 0.0);
/// solver.engine's step limit and scheme (every scenario's).
StepControl read_step_control(const Config& engine);

/// aortic_fsi: declares fluid, inlet, outlets; runs the blood-flow simulation.
void declare_fluid(Schema& s);
void run_fluid(StageContext& ctx);

}  // namespace vsph::solver
