#include "valvesph/structure/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "valvesph/core/check.hpp"
#include "valvesph/core/log.hpp"
#include "valvesph/solver/parallel.hpp"
#include "valvesph/solver/run/scenario.hpp"

namespace vsph::structure {

// solver.structure: each parameter declared once, bound to its MitralOptions field where it
// has one (the others are read by options_from_config or by run()).
const Binding<MitralOptions>& options_binding() {
  static const Binding<MitralOptions> bound = [] {
    Binding<MitralOptions> b("leaflet mechanics (total-Lagrangian SPH, contact, chordae)");
    b.number("youngs_modulus", "MPa", 1.5, 1e-3, 1e3, "leaflet Young's modulus (neo-Hookean)",
             [](MitralOptions& o) -> double& { return o.material.youngs_modulus; });
    b.number("poisson_ratio", "1", 0.49, 0.0, 0.4999, "leaflet Poisson ratio",
             [](MitralOptions& o) -> double& { return o.material.poisson_ratio; });
    b.number("density", "kg/m^3", 1100.0, 100.0, 1e5, "leaflet density",
             [](MitralOptions& o) -> double& { return o.material.density; });
    b.schema().moved("h_over_dp",
                     "particles.smoothing_factor (the solver takes particles.h5's "
                     "smoothing_length)");
    // keys in mm carry _mm (issue 25)
    b.schema().moved("chord_insertion_radius", "solver.structure.chord_insertion_radius_mm");
    b.schema().moved("papillary_apical", "solver.structure.papillary_apical_mm");
    b.schema().moved("papillary_lateral", "solver.structure.papillary_lateral_mm");
    b.schema().moved("papillary_amplitude", "solver.structure.papillary_amplitude_mm");
    b.number("cfl", "1", 0.3, 0.01, 1.0,
             "dt = cfl min(h, 2 closest spacing) / (solid sound speed + max speed)",
             &MitralOptions::cfl);
    b.number("viscosity_alpha", "1", 1.0, 0.0, 10.0, "artificial viscosity alpha (eq. 2)",
             &MitralOptions::viscosity_alpha);
    b.number("hourglass", "1", 0.0, 0.0, 100.0, "hourglass control alpha (0: off)",
             &MitralOptions::hourglass);
    b.number("damping", "Hz", 0.0, 0.0, 1e5, "mass-proportional damping rate",
             &MitralOptions::damping);
    b.number("mass_scaling", "1", 1.0, 1.0, 1e4,
             "density factor for the time step only (>1 speeds up, adds inertia)",
             &MitralOptions::mass_scaling);
    b.number("contact_distance", "1", 1.0, 0.1, 3.0, "contact distance / particle spacing",
             &MitralOptions::contact_distance_dp);
    b.number("friction", "1", 0.05, 0.0, 2.0, "Coulomb friction coefficient of contact",
             &MitralOptions::friction);
    b.number("contact_floor", "1", 0.67, 0.0, 1.0,
             "pairs closer than this x the contact distance are moved apart to it "
             "(positions only; 0.67: where the faces of two 1 mm, 3-layer sheets meet at "
             "0.5 mm spacing; 0: the paper's plastic collision alone)",
             &MitralOptions::contact_floor);
    b.boolean("leaflet_contact", true, "contact between the two leaflets",
              &MitralOptions::leaflet_contact);
    b.boolean("self_contact", true, "contact within one leaflet", &MitralOptions::self_contact);
    b.boolean("chordae_contact", true, "contact between leaflets and chordae (Rim et al. 2014)",
              &MitralOptions::chordae_contact);
    b.number("chord_stiffness", "N/m", 0.0, 0.0, 1e6, "chord K; 0 takes particles.h5's",
             &MitralOptions::chord_stiffness);
    b.number("chord_slack", "1", 0.0, 0.0, 2.0,
             "chord onset factor p: pulls once L >= p L0; p < 1 pre-tensions the chords "
             "at the segmented phase, loaded over the pressure ramp; 0 takes particles.h5's",
             &MitralOptions::chord_slack);
    b.number("chord_insertion_radius_mm", "mm", 0.0, 0.0, 5.0,
             "0: each chord pulls on its anchor particle (mitral SPH paper); > 0: on the leaflet "
             "particles within this radius of it, by volume (a chord fans out at its insertion)",
             &MitralOptions::chord_insertion_radius);
    b.string("pathology", "healthy", "valve condition",
             {"healthy", "primary_mr", "traumatic_mr", "secondary_mr"}, &MitralOptions::pathology);
    b.schema().numbers("affected_regions", "1", {4, 5}, 1, 6,
                       "region tags (A1..A3 = 1..3, P1..P3 = 4..6) of the diseased chords");
    b.number("stiffness_reduction", "1", 0.2, 0.0, 1.0, "primary MR: relative loss of K",
             &MitralOptions::stiffness_reduction);
    b.number("annulus_dilation", "1", 1.3, 1.0, 2.0, "secondary MR: annulus radius factor",
             &MitralOptions::annulus_dilation);
    b.number("papillary_apical_mm", "mm", 5.0, 0.0, 30.0, "secondary MR: tips moved apically",
             &MitralOptions::papillary_apical);
    b.number("papillary_lateral_mm", "mm", 3.0, 0.0, 30.0, "secondary MR: tips moved laterally",
             &MitralOptions::papillary_lateral);
    b.number("pathology_ramp", "s", 0.15, 0.0, 1.0,
             "secondary MR: time to reach the diseased geometry, before the cycle starts",
             &MitralOptions::pathology_ramp);
    b.number("pathology_settle", "s", 0.05, 0.0, 1.0,
             "secondary MR: time the diseased geometry settles, unloaded, before the cycle",
             &MitralOptions::pathology_settle);
    b.number("preload_damping", "Hz", 200.0, 0.0, 1e5,
             "secondary MR: mass-proportional damping during the preload (dynamic relaxation)",
             &MitralOptions::preload_damping);
    b.number("remodel_interval", "s", 0.0, 0.0, 1.0,
             "secondary MR: > 0 makes the valve's current shape its stress-free one (leaflets and "
             "chord rest lengths) this often during the preload and at the cycle start (chronic "
             "remodelling); 0: the leaflets are stretched elastically",
             &MitralOptions::remodel_interval);
    b.boolean("remodel_chords", true,
              "secondary MR remodelling: the chords' rest lengths follow the valve too; false: "
              "they keep their segmented length, so the displaced tips tether the remodelling "
              "leaflets towards the ventricle (tenting)",
              &MitralOptions::remodel_chords);
    b.boolean("remodel_thickness", true,
              "secondary MR remodelling: the leaflets keep their segmented thickness and grow "
              "in volume and mass as they dilate; false: they thin as the stretched sheet does "
              "(volume and mass kept)",
              &MitralOptions::remodel_thickness);
    b.schema().moved("cycle_period", "solver.time.cycle_period");
    b.schema().moved("cycles", "solver.time.duration (s; 0: one cycle)");
    b.schema().moved("duration", "solver.time.duration");
    b.schema().number("start_fraction", "1", -1.0, -1.0, 1.0,
                      "cycle fraction of the segmented phase; -1: 0 if open, 0.3 if closed");
    b.schema().number("peak_pressure", "mmHg", 110.0, 0.0, 300.0,
                      "peak LV - LA pressure (default curve)");
    b.number("pressure_ramp", "s", 0.02, 0.0, 1.0, "pressure ramped from zero over this time",
             &MitralOptions::pressure_ramp);
    b.schema().string("pressure_csv", "",
                      "CSV time_s, LV-LA pressure (replaces the default curve)");
    b.schema().string("pressure_csv_unit", "mmHg", "unit of the pressure CSV values",
                      {"mmHg", "Pa", "kPa"});
    b.schema().number("papillary_amplitude_mm", "mm", 3.0, 0.0, 20.0,
                      "systolic tip motion towards the annulus (default curve)");
    b.schema().string("papillary_csv", "", "CSV time_s, tip displacement towards the annulus (mm)");
    b.schema().moved("output_interval", "solver.time.output_interval (ms)");
    return b;
  }();
  return bound;
}

std::shared_ptr<Schema> schema() { return options_binding().shared(); }

MitralOptions options_from_config(const Config& c, double T, const std::string& phase,
                                  const Case* kase) {
  MitralOptions o;
  options_binding().read(c, o);
  o.affected_regions.clear();
  for (double r : c.numbers("affected_regions")) o.affected_regions.push_back(int(r));
  auto path = [&](const std::string& p) { return kase ? kase->resolve(p) : fs::path(p); };
  o.pressure =
      c.string("pressure_csv").empty()
          ? default_transvalvular_pressure(T, c.number("peak_pressure"))
          : read_waveform_csv(path(c.string("pressure_csv")), c.string("pressure_csv_unit"), T);
  o.papillary = c.string("papillary_csv").empty()
                    ? default_papillary_motion(T, c.si("papillary_amplitude_mm"))
                    : read_waveform_csv(path(c.string("papillary_csv")), "mm", T);
  double f = c.number("start_fraction");
  if (f < 0.0) f = phase == "closed" ? 0.3 : 0.0;
  o.start_time = f * T;
  return o;
}

void run(StageContext& ctx, const Config& solver) {
  VSPH_CHECK(!ctx.in_dirs.empty(), "valvesph-solve: mitral_structural needs --in PARTICLES_DIR");
  const fs::path in = ctx.in_dirs[0] / "particles.h5";
  VSPH_CHECK(fs::exists(in), in.string() << ": not found (run valvesph-particles first)");
  const ParticleSet particles = read_particles_file(in);
  const std::string phase = particles.attributes.value("phase", std::string("open"));
  const Config time = solver.section("time");
  const MitralOptions opt =
      options_from_config(solver.section("structure"), time.si("cycle_period"), phase, &ctx.kase);
  // the valve is one model on the engine's System: its store holds the leaflets and chordae
  solver::System system;
  MitralModel& model = MitralModel::add_to(system, particles, opt);
  solver::TimeIntegrator integrator(solver::read_step_control(solver.section("engine")));
  integrator.setup(system);

  log::info() << "structure: " << model.leaflets().size() << " leaflet particles, "
              << model.chords().size() << " chords, pathology " << opt.pathology << ", start "
              << model.cycle_start() << " s, dt " << model.dt_limit() << " s, "
              << solver::thread_count() << " threads";
  if (model.preload() > 0.0)
    log::info() << "structure: the diseased geometry is reached and settles in a "
                << model.preload() << " s preload before the cycle (no pressure, tips held)";
  // results start at the cycle start; a preload (secondary MR) runs before it, unrecorded
  solver::RunSchedule when = solver::read_time_section(time, model.cycle_start());
  when.label = "solver.structure";
  solver::SystemSimulation sim(system, integrator, MitralModel::output_fields());
  solver::run_simulation(ctx, sim, when);
}

void declare(Schema& solver) {
  solver.section("structure", schema(), "leaflet mechanics of the mitral_structural scenario");
}

void run_scenario(StageContext& ctx) { run(ctx, ctx.section("solver")); }

}  // namespace vsph::structure
