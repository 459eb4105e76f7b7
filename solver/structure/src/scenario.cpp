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

std::shared_ptr<Schema> schema() {
  auto s = Schema::make("leaflet mechanics (total-Lagrangian SPH, contact, chordae)");
  s->number("youngs_modulus", "MPa", 1.5, 1e-3, 1e3, "leaflet Young's modulus (neo-Hookean)")
      .number("poisson_ratio", "1", 0.49, 0.0, 0.4999, "leaflet Poisson ratio")
      .number("density", "kg/m^3", 1100.0, 100.0, 1e5, "leaflet density")
      .number("h_over_dp", "1", 1.3, 1.0, 2.5,
              "smoothing length / spacing when particles.h5 declares none")
      .number("cfl", "1", 0.3, 0.01, 1.0,
              "dt = cfl min(h, 2 closest spacing) / (solid sound speed + max speed)")
      .number("viscosity_alpha", "1", 1.0, 0.0, 10.0, "artificial viscosity alpha (eq. 2)")
      .number("hourglass", "1", 0.0, 0.0, 100.0, "hourglass control alpha (0: off)")
      .number("damping", "Hz", 0.0, 0.0, 1e5, "mass-proportional damping rate")
      .number("mass_scaling", "1", 1.0, 1.0, 1e4,
              "density factor for the time step only (>1 speeds up, adds inertia)")
      .number("contact_distance", "1", 1.0, 0.1, 3.0, "contact distance / particle spacing")
      .number("friction", "1", 0.05, 0.0, 2.0, "Coulomb friction coefficient of contact")
      .number("contact_floor", "1", 0.67, 0.0, 1.0,
              "pairs closer than this x the contact distance are moved apart to it "
              "(positions only; 0.67: where the faces of two 1 mm, 3-layer sheets meet at "
              "0.5 mm spacing; 0: the paper's plastic collision alone)")
      .boolean("leaflet_contact", true, "contact between the two leaflets")
      .boolean("self_contact", true, "contact within one leaflet")
      .boolean("chordae_contact", true, "contact between leaflets and chordae (Rim et al. 2014)")
      .number("chord_stiffness", "N/m", 0.0, 0.0, 1e6, "chord K; 0 takes particles.h5's")
      .number("chord_slack", "1", 0.0, 0.0, 2.0,
              "chord onset factor p: pulls once L >= p L0; p < 1 pre-tensions the chords "
              "at the segmented phase, loaded over the pressure ramp; 0 takes particles.h5's")
      .number("chord_insertion_radius", "mm", 0.0, 0.0, 5.0,
              "0: each chord pulls on its anchor particle (mitral SPH paper); > 0: on the leaflet "
              "particles within this radius of it, by volume (a chord fans out at its insertion)")
      .string("pathology", "healthy", "valve condition",
              {"healthy", "primary_mr", "traumatic_mr", "secondary_mr"})
      .numbers("affected_regions", "1", {4, 5}, 1, 6,
               "region tags (A1..A3 = 1..3, P1..P3 = 4..6) of the diseased chords")
      .number("stiffness_reduction", "1", 0.2, 0.0, 1.0, "primary MR: relative loss of K")
      .number("annulus_dilation", "1", 1.3, 1.0, 2.0, "secondary MR: annulus radius factor")
      .number("papillary_apical", "mm", 5.0, 0.0, 30.0, "secondary MR: tips moved apically")
      .number("papillary_lateral", "mm", 3.0, 0.0, 30.0, "secondary MR: tips moved laterally")
      .number("pathology_ramp", "s", 0.15, 0.0, 1.0,
              "secondary MR: time to reach the diseased geometry, before the cycle starts")
      .number("pathology_settle", "s", 0.05, 0.0, 1.0,
              "secondary MR: time the diseased geometry settles, unloaded, before the cycle")
      .number("preload_damping", "Hz", 200.0, 0.0, 1e5,
              "secondary MR: mass-proportional damping during the preload (dynamic relaxation)")
      .number("remodel_interval", "s", 0.0, 0.0, 1.0,
              "secondary MR: > 0 makes the valve's current shape its stress-free one (leaflets and "
              "chord rest lengths) this often during the preload and at the cycle start (chronic "
              "remodelling); 0: the leaflets are stretched elastically")
      .boolean("remodel_chords", true,
               "secondary MR remodelling: the chords' rest lengths follow the valve too; false: "
               "they keep their segmented length, so the displaced tips tether the remodelling "
               "leaflets towards the ventricle (tenting)")
      .boolean("remodel_thickness", true,
               "secondary MR remodelling: the leaflets keep their segmented thickness and grow "
               "in volume and mass as they dilate; false: they thin as the stretched sheet does "
               "(volume and mass kept)")
      .number("cycle_period", "s", 0.8, 0.2, 3.0, "cardiac cycle length")
      .number("cycles", "1", 1.0, 0.001, 10.0, "cycles to simulate")
      .number("duration", "s", 0.0, 0.0, 30.0, "simulated time; > 0 overrides cycles")
      .number("start_fraction", "1", -1.0, -1.0, 1.0,
              "cycle fraction of the segmented phase; -1: 0 if open, 0.3 if closed")
      .number("peak_pressure", "mmHg", 110.0, 0.0, 300.0, "peak LV - LA pressure (default curve)")
      .number("pressure_ramp", "s", 0.02, 0.0, 1.0, "pressure ramped from zero over this time")
      .string("pressure_csv", "", "CSV time_s, LV-LA pressure (replaces the default curve)")
      .string("pressure_csv_unit", "mmHg", "unit of the pressure CSV values", {"mmHg", "Pa", "kPa"})
      .number("papillary_amplitude", "mm", 3.0, 0.0, 20.0,
              "systolic tip motion towards the annulus (default curve)")
      .string("papillary_csv", "", "CSV time_s, tip displacement towards the annulus (mm)")
      .number("output_interval", "s", 0.01, 1e-6, 1.0, "time between results.h5 steps");
  return s;
}

MitralOptions options_from_config(const Config& c, const std::string& phase, const Case* kase) {
  MitralOptions o;
  o.material = {c.si("youngs_modulus"), c.number("poisson_ratio"), c.si("density")};
  o.h_over_dp = c.number("h_over_dp");
  o.cfl = c.number("cfl");
  o.viscosity_alpha = c.number("viscosity_alpha");
  o.hourglass = c.number("hourglass");
  o.damping = c.si("damping");
  o.mass_scaling = c.number("mass_scaling");
  o.contact_distance_dp = c.number("contact_distance");
  o.friction = c.number("friction");
  o.contact_floor = c.number("contact_floor");
  o.leaflet_contact = c.boolean("leaflet_contact");
  o.self_contact = c.boolean("self_contact");
  o.chordae_contact = c.boolean("chordae_contact");
  o.chord_stiffness = c.si("chord_stiffness");
  o.chord_slack = c.number("chord_slack");
  o.chord_insertion_radius = c.si("chord_insertion_radius");
  o.pathology = c.string("pathology");
  o.affected_regions.clear();
  for (double r : c.numbers("affected_regions")) o.affected_regions.push_back(int(r));
  o.stiffness_reduction = c.number("stiffness_reduction");
  o.annulus_dilation = c.number("annulus_dilation");
  o.papillary_apical = c.si("papillary_apical");
  o.papillary_lateral = c.si("papillary_lateral");
  o.pathology_ramp = c.si("pathology_ramp");
  o.pathology_settle = c.si("pathology_settle");
  o.preload_damping = c.si("preload_damping");
  o.remodel_interval = c.si("remodel_interval");
  o.remodel_chords = c.boolean("remodel_chords");
  o.remodel_thickness = c.boolean("remodel_thickness");
  o.pressure_ramp = c.si("pressure_ramp");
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
