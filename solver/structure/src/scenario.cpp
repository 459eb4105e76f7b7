#include "valvesph/structure/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/log.hpp"
#include "valvesph/core/results.hpp"
#include "valvesph/core/stress.hpp"
#include "valvesph/solver/parallel.hpp"
#include "valvesph/solver/run/run_loop.hpp"
#include "valvesph/structure/tlsph_deformation.hpp"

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
    b.number("chord_insertion_radius", "mm", 0.0, 0.0, 5.0,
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
    b.number("papillary_apical", "mm", 5.0, 0.0, 30.0, "secondary MR: tips moved apically",
             &MitralOptions::papillary_apical);
    b.number("papillary_lateral", "mm", 3.0, 0.0, 30.0, "secondary MR: tips moved laterally",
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
    b.schema().number("cycle_period", "s", 0.8, 0.2, 3.0, "cardiac cycle length");
    b.schema().number("cycles", "1", 1.0, 0.001, 10.0, "cycles to simulate");
    b.schema().number("duration", "s", 0.0, 0.0, 30.0, "simulated time; > 0 overrides cycles");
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
    b.schema().number("papillary_amplitude", "mm", 3.0, 0.0, 20.0,
                      "systolic tip motion towards the annulus (default curve)");
    b.schema().string("papillary_csv", "", "CSV time_s, tip displacement towards the annulus (mm)");
    b.schema().number("output_interval", "s", 0.01, 1e-6, 1.0, "time between results.h5 steps");
    return b;
  }();
  return bound;
}

std::shared_ptr<Schema> schema() { return options_binding().shared(); }

MitralOptions options_from_config(const Config& c, const std::string& phase, const Case* kase) {
  MitralOptions o;
  options_binding().read(c, o);
  o.affected_regions.clear();
  for (double r : c.numbers("affected_regions")) o.affected_regions.push_back(int(r));
  const double T = c.si("cycle_period");
  auto path = [&](const std::string& p) { return kase ? kase->resolve(p) : fs::path(p); };
  o.pressure =
      c.string("pressure_csv").empty()
          ? default_transvalvular_pressure(T, c.number("peak_pressure"))
          : read_waveform_csv(path(c.string("pressure_csv")), c.string("pressure_csv_unit"), T);
  o.papillary = c.string("papillary_csv").empty()
                    ? default_papillary_motion(T, c.si("papillary_amplitude"))
                    : read_waveform_csv(path(c.string("papillary_csv")), "mm", T);
  double f = c.number("start_fraction");
  if (f < 0.0) f = phase == "closed" ? 0.3 : 0.0;
  o.start_time = f * T;
  return o;
}

namespace {

// The mitral valve as the run loop drives it: the leaflets' snapshot and scalars, their
// checkpoint, and the structure's figures for the summary.
class MitralSimulation : public solver::Simulation {
 public:
  explicit MitralSimulation(MitralModel& m) : m_(m) {}
  double time() const override { return m_.time(); }

  double advance(double t_stop) override {
    const int remodels = m_.remodels();
    double dt = 0.0;
    try {
      dt = m_.advance(t_stop - m_.time());
    } catch (const Error& e) {
      throw solver::BlowUp("step " + std::to_string(steps_ + 1) +
                           ", t = " + std::to_string(m_.time()) + " s: " + e.what());
    }
    ++steps_;
    if (m_.remodels() != remodels) {
      const auto& r = m_.remodel_thickness_ratio();
      log::info() << "remodelled at t = " << m_.time() << " s: thickness / segmented min " << r[0]
                  << ", mean " << r[1] << ", max " << r[2];
    }
    return dt;
  }

  ParticleSet snapshot() override { return m_.snapshot(); }
  json scalars() override { return m_.scalars(); }

  void save(const fs::path& file, const json& run) const override {
    ParticleSet cp = m_.checkpoint();
    cp.attributes["run"] = run;
    AtomicPath out(file);
    write_particles_file(out.tmp(), cp);
    out.commit();
  }

  json load(const fs::path& file) override {
    const ParticleSet cp = read_particles_file(file);
    m_.restore(cp, file.string());
    VSPH_CHECK(cp.attributes.contains("run"), file.string() << ": checkpoint lacks its run state");
    steps_ = cp.attributes["run"].value("steps", 0L);
    return cp.attributes["run"];
  }

  void summarize(json& summary, const solver::RunFigures& run) override {
    double max_stress = 0.0;
    const SolidBody& b = m_.leaflets();
    for (size_t i = 0; i < b.size(); ++i) {
      const Mat3 sig = cauchy_stress(b.F[i], first_piola(m_.solid().material, b.F[i]));
      max_stress = std::max(max_stress, max_principal_stress(sig));
    }
    const double work = double(run.steps_this_run) * double(b.size());
    // where this run's wall time went: the step's phases, and the rest (outputs, checkpoints)
    const PhaseTimes& tm = m_.step_state().times;
    const json phases = {{"deformation", tm.deformation},
                         {"stress_and_viscosity", tm.internal},
                         {"hourglass", tm.hourglass},
                         {"pressure_and_chords", tm.external},
                         {"integrate", tm.integrate},
                         {"contact_search", tm.contact_search},
                         {"contact_impulses", tm.contact_impulses},
                         {"chord_obstacles", tm.obstacles},
                         {"outside_steps", std::max(0.0, run.wall_s - tm.total())}};
    const auto& r = m_.remodel_thickness_ratio();
    summary["structure"] = {
        {"leaflet_particles", b.size()},
        {"chords", m_.chords().size()},
        {"pathology", m_.options().pathology},
        {"preload_s", m_.preload()},
        {"remodels", m_.remodels()},
        // thickness / segmented thickness at the last reset
        {"remodel_thickness_ratio", {{"min", r[0]}, {"mean", r[1]}, {"max", r[2]}}},
        {"steps", run.steps},
        {"dt_min_s", run.dt_min},
        {"dt_max_s", run.dt_max},
        {"outputs", run.outputs},
        {"wall_s", run.wall_s},
        {"particle_steps_per_s", run.wall_s > 0 ? work / run.wall_s : 0.0},
        {"threads", solver::thread_count()},
        {"phase_seconds", phases},
        // contact candidate searches (Verlet list rebuilds) in this run
        {"contact_searches", m_.step_state().contact_cache.searches},
        {"final_max_principal_stress_pa", max_stress}};
    log::info() << "structure: " << run.steps << " steps, " << run.steps_this_run
                << " in this run (" << run.wall_s << " s)";
  }

 private:
  MitralModel& m_;
  long steps_ = 0;
};

}  // namespace

void run(StageContext& ctx, const Config& c, double checkpoint_interval) {
  VSPH_CHECK(!ctx.in_dirs.empty(), "valvesph-solve: mitral_structural needs --in PARTICLES_DIR");
  const fs::path in = ctx.in_dirs[0] / "particles.h5";
  VSPH_CHECK(fs::exists(in), in.string() << ": not found (run valvesph-particles first)");
  const ParticleSet particles = read_particles_file(in);
  const std::string phase = particles.attributes.value("phase", std::string("open"));
  const MitralOptions opt = options_from_config(c, phase, &ctx.kase);
  MitralModel model(particles, opt);

  const double T = c.si("cycle_period");
  const double duration = c.si("duration") > 0.0 ? c.si("duration") : c.number("cycles") * T;
  log::info() << "structure: " << model.leaflets().size() << " leaflet particles, "
              << model.chords().size() << " chords, pathology " << opt.pathology << ", start "
              << model.cycle_start() << " s, dt " << model.dt_limit() << " s, "
              << solver::thread_count() << " threads";
  if (model.preload() > 0.0)
    log::info() << "structure: the diseased geometry is reached and settles in a "
                << model.preload() << " s preload before the cycle (no pressure, tips held)";
  // results start at the cycle start; a preload (secondary MR) runs before it, unrecorded
  solver::RunSchedule when;
  when.start = model.cycle_start();
  when.end = when.start + duration;
  when.output_interval = c.si("output_interval");
  when.checkpoint_interval = checkpoint_interval;
  when.label = "solver.structure";
  MitralSimulation sim(model);
  solver::run_simulation(ctx, sim, when);
}

void declare(Schema& solver) {
  solver.section("structure", schema(), "leaflet mechanics of the mitral_structural scenario");
}

void run_scenario(StageContext& ctx) {
  const Config& solver = ctx.section("solver");
  run(ctx, solver.section("structure"), solver.section("time").si("checkpoint_interval"));
}

}  // namespace vsph::structure
