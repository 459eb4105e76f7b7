#include "valvesph/core/check.hpp"
#include "valvesph/core/log.hpp"
#include "valvesph/solver/run/checkpoint.hpp"
#include "valvesph/solver/run/scenario.hpp"

namespace vsph::solver {

namespace {

std::shared_ptr<Schema> engine_schema() {
  auto s = Schema::make("SPH engine");
  s->moved("h_factor",
           "particles.smoothing_factor (the solver takes particles.h5's smoothing_length)");
  s->string("precision", "double",
            "pair arithmetic: double, or float (faster; positions stay double)",
            {"double", "float"});
  s->string(
      "time_integration", "symplectic",
      "aortic_fsi scheme: symplectic (two force evaluations a step), or verlet (DualSPHysics's "
      "default, one evaluation; unstable where viscosity or density diffusion limits the "
      "step, e.g. slow low-Reynolds channels)",
      {"symplectic", "verlet"});
  s->number("cfl", "1", 0.2, 0.01, 0.5, "safety factor on the acoustic and force step limits");
  s->number("dt_max", "ms", 0.1, 1e-6, 10.0, "largest time step");
  s->number("domain_margin_mm", "mm", 5.0, 0.0, 1000.0, "box margin around the particles");
  s->moved("domain_margin", "solver.engine.domain_margin_mm");
  return s;
}

std::shared_ptr<Schema> time_schema() {
  auto s = Schema::make("simulated time, output and checkpoints");
  s->number("cycle_period", "s", 0.8, 0.1, 5.0,
            "cardiac cycle length: the inflow waveform and the mitral loading repeat with it");
  s->number("duration", "s", 0.0, 0.0, 100.0,
            "simulated time from the start of the results (a secondary-MR preload runs "
            "before it); 0: one cycle_period");
  s->moved("end_time", "solver.time.duration (simulated time from the start of the results)");
  s->number("output_interval", "ms", 10.0, 0.01, 1e5,
            "results.h5 snapshot every ... (WSS included)");
  s->number("checkpoint_interval", "s", 0.05, 1e-5, 100.0, "simulated time between checkpoints");
  return s;
}

}  // namespace

RunSchedule read_time_section(const Config& time, double start) {
  RunSchedule when;
  when.start = start;
  const double duration = time.si("duration");
  when.end = start + (duration > 0.0 ? duration : time.si("cycle_period"));
  when.output_interval = time.si("output_interval");
  when.checkpoint_interval = time.si("checkpoint_interval");
  return when;
}

StepControl read_step_control(const Config& engine) {
  StepControl sc;
  sc.dt_max = engine.si("dt_max");
  sc.scheme = scheme_from_string(engine.string("time_integration"));
  return sc;
}

std::shared_ptr<Schema> solver_schema(const std::vector<Scenario>& table) {
  auto s = Schema::make("valvesph-solve: SPH simulation");
  s->section("engine", engine_schema(), "SPH engine");
  s->section("time", time_schema(), "simulated time, output and checkpoints");
  for (const Scenario& sc : table)
    if (sc.declare) sc.declare(*s);
  return s;
}

StageSpec solver_stage(const std::vector<Scenario>& table) {
  StageSpec spec;
  spec.stage = "solver";
  spec.tool = "valvesph-solve";
  spec.purpose =
      "Simulates the case (aortic_fsi: blood flow; mitral_structural: leaflet mechanics) from "
      "the particles stage's folder; writes results.h5 + results.xdmf and checkpoint.h5.";
  for (const Scenario& sc : table) spec.scenarios.push_back(sc.name);
  spec.sections = {{"solver", solver_schema(table)}};
  spec.min_in = spec.max_in = 1;
  spec.supports_resume = true;
  // A longer run continues a shorter one's checkpoint: the end of the run is not part of it.
  spec.resume_ignores = {"/solver/time/duration"};
  // Waveform CSVs the case names are inputs too: editing one must rerun the solver.
  spec.case_inputs = [](const Case& c, const std::map<std::string, Config>& sec) {
    std::vector<fs::path> files;
    const Config& solver = sec.at("solver");
    const Config inlet = solver.section("inlet");
    if (inlet.string("waveform") == "csv" && !inlet.string("csv").empty())
      files.push_back(c.resolve(inlet.string("csv")));
    const Config st = solver.section("structure");
    for (const char* key : {"pressure_csv", "papillary_csv"})
      if (!st.string(key).empty()) files.push_back(c.resolve(st.string(key)));
    return files;
  };
  spec.run = [table](StageContext& ctx) {
    for (const Scenario& sc : table)
      if (sc.name == ctx.kase.scenario) {
        try {
          sc.run(ctx);
        } catch (const UnusableCheckpoint& e) {
          log::warn() << "checkpoint discarded (" << e.what()
                      << "); the run starts from the beginning";
          fs::remove_all(ctx.scratch);
          ctx.resume = false;
          sc.run(ctx);
        }
        return;
      }
    VSPH_FAIL(ctx.kase.file.string()
              << ": scenario " << ctx.kase.scenario << " has no solver in valvesph-solve");
  };
  return spec;
}

}  // namespace vsph::solver
