// aortic_fsi: blood flow through the particle geometry of the particles stage.
#include <chrono>
#include <cmath>
#include <cstdio>

#include "valvesph/core/check.hpp"
#include "valvesph/core/log.hpp"
#include "valvesph/core/results.hpp"
#include "valvesph/core/units.hpp"
#include "valvesph/solver/boundary/case_conditions.hpp"
#include "valvesph/solver/boundary/open_boundary_model.hpp"
#include "valvesph/solver/fluid/fluid_model.hpp"
#include "valvesph/solver/fluid/particle_shifting.hpp"
#include "valvesph/solver/fluid/terms.hpp"
#include "valvesph/solver/fluid/wall_collision.hpp"
#include "valvesph/solver/fluid/wall_leak.hpp"
#include "valvesph/solver/fluid/wall_shear_stress.hpp"
#include "valvesph/solver/integrator.hpp"
#include "valvesph/solver/run/checkpoint.hpp"
#include "valvesph/solver/run/scenario.hpp"

namespace vsph::solver {

namespace {

const std::vector<std::string> kOutputFields{"position", "velocity", "density",   "pressure",
                                             "wss",      "volume",   "mass",      "normal",
                                             "layer",    "region",   "opening_id"};

fluid::FluidParams fluid_params(const Config& f, const Config& engine) {
  fluid::FluidParams p;
  p.eos.rho0 = f.si("density");
  p.eos.c0 = f.number("sound_speed_factor") * f.si("max_speed");
  p.eos.gamma = f.number("gamma");
  p.eos.p0 = f.si("background_pressure");
  p.viscosity = f.si("viscosity");
  p.terms = fluid::select_terms(f.string("viscosity_model"), f.string("turbulence"),
                                f.string("density_diffusion"), f.number("delta"),
                                f.number("artificial_viscosity"));
  p.sps.cs = f.number("smagorinsky");
  p.sps.ci = f.number("isotropic_constant");
  p.wall_no_slip = f.string("wall_no_slip");
  p.wall_boundary = f.string("wall_boundary");
  auto band = f.numbers("density_band");
  VSPH_CHECK(band.size() == 2 && band[0] < 1.0 && band[1] > 1.0,
             f.path() << ".density_band: needs [low < 1, high > 1]");
  p.density_band = {band[0], band[1]};
  p.wall_density_max = f.number("wall_density_max");
  VSPH_CHECK(p.wall_density_max == 0.0 || p.wall_density_max > 1.0,
             f.path() << ".wall_density_max: " << p.wall_density_max << " (0: off, or above 1)");
  p.single_precision = engine.string("precision") == "float";
  p.cfl = engine.number("cfl");
  return p;
}

Domain bounding_domain(const ParticleStore& st, double margin) {
  Domain d;
  d.lo = {1e300, 1e300, 1e300};
  d.hi = {-1e300, -1e300, -1e300};
  const double* x = st.real("position");
  for (size_t i = 0; i < st.size(); ++i)
    for (int a = 0; a < 3; ++a) {
      d.lo[a] = std::min(d.lo[a], x[3 * i + a]);
      d.hi[a] = std::max(d.hi[a], x[3 * i + a]);
    }
  for (int a = 0; a < 3; ++a) d.lo[a] -= margin, d.hi[a] += margin;
  return d;
}

json wall_leak_summary(const fluid::WallLeakCheck& leak, const System& s, double wall_s) {
  const fluid::WallLeakCheckParams& p = leak.params();
  json j{{"mode", p.stop ? "stop" : "warn"}, {"active", leak.active()}};
  if (!leak.active()) return j;
  const fluid::WallLeakCheck::Totals& t = leak.totals();
  auto or_null = [](bool ok, double v) { return ok ? json(v) : json(nullptr); };
  j["interval_steps"] = p.interval;
  j["tolerance_dp"] = p.leak.tolerance;
  j["checks"] = t.checks;
  j["leaked_at_end"] = leak.last().leaked;
  j["max_leaked"] = t.max_leaked;
  j["first_leak_step"] = t.first_leak_step >= 0 ? json(t.first_leak_step) : json(nullptr);
  j["first_leak_time_s"] = or_null(t.first_leak_step >= 0, t.first_leak_time);
  // The margin: the furthest any fluid particle lay past the lumen surface (inside: < 0).
  j["max_distance_past_surface_dp"] =
      or_null(std::isfinite(t.max_distance), t.max_distance / s.spacing);
  j["seconds_per_check"] = or_null(t.timed_checks > 0, t.seconds / std::max(1L, t.timed_checks));
  j["share_of_run_time"] = or_null(wall_s > 0, t.seconds / std::max(wall_s, 1e-12));
  return j;
}

}  // namespace

void run_fluid(StageContext& ctx) {
  const Config& cfg = ctx.section("solver");
  const Config engine = cfg.section("engine"), tcfg = cfg.section("time"),
               fcfg = cfg.section("fluid");
  const fs::path in = ctx.in_dirs.at(0) / "particles.h5";
  VSPH_CHECK(fs::is_regular_file(in), in.string() << ": particles file not found");
  System s;
  s.store = ParticleStore::from_set(read_particles_file(in));
  VSPH_CHECK(s.store.has("position"), in.string() << ": particles have no position field");
  VSPH_CHECK(s.store.attributes.contains("spacing") && s.store.attributes["spacing"].is_number(),
             in.string() << ": root attribute 'spacing' missing");
  s.spacing = s.store.attributes["spacing"].get<double>();
  VSPH_CHECK(s.spacing > 0.0, in.string() << ": spacing " << s.spacing << " must be positive");
  VSPH_CHECK(s.store.body_index("fluid") >= 0, in.string() << ": no body 'fluid'");
  for (const BodyRange& b : s.store.bodies())
    VSPH_CHECK(b.kind != "elastic_solid" && b.kind != "rigid_body",
               in.string() << ": body " << b.name << " (" << b.kind
                           << "): moving valves are not supported by the aortic_fsi solver yet");
  const bool open =
      s.store.body_index("inlet_buffer") >= 0 || s.store.body_index("outlet_buffer") >= 0;
  const double h = engine.number("h_factor") * s.spacing;
  s.configure(bounding_domain(s.store, engine.si("domain_margin") + 2.0 * h), h);
  auto fg = fcfg.numbers_si("gravity");
  VSPH_CHECK(fg.size() == 3, fcfg.path() << ".gravity: needs 3 values");
  s.gravity = {fg[0], fg[1], fg[2]};
  fluid::FluidParams fp = fluid_params(fcfg, engine);
  std::vector<std::string> walls;
  for (const BodyRange& b : s.store.bodies())
    if (b.kind == "boundary") walls.push_back(b.name);
  s.store.add_real("wss", 3, "Pa", walls);
  // Open boundaries first: they set the buffers' state the fluid reads in the same evaluation.
  boundary::OpenBoundaryModel* ob = nullptr;
  double p_ref = 0.0;  // physical pressure of the fluid at rest; the SPH pressure is the gauge
  if (open) {
    const Config icfg = cfg.section("inlet"), ocfg = cfg.section("outlets");
    const auto openings = boundary::read_openings(s.store.attributes, in.string());
    VSPH_CHECK(!openings.empty(), in.string() << ": buffer bodies but no root attribute openings");
    boundary::OpenBoundaryParams bp;
    bp.eos = fp.eos;
    const fs::path csv =
        icfg.string("csv").empty() ? fs::path() : ctx.kase.resolve(icfg.string("csv"));
    bp.conditions = boundary::case_conditions(icfg, ocfg, openings, csv, fp.eos.rho0, fp.viscosity);
    p_ref = boundary::initial_outlet_pressure(bp.conditions, openings);
    bp.reference_pressure = p_ref;
    ob = static_cast<boundary::OpenBoundaryModel*>(
        &s.add(std::make_unique<boundary::OpenBoundaryModel>(bp)));
  }
  auto* fm = static_cast<fluid::FluidModel*>(&s.add(std::make_unique<fluid::FluidModel>(fp)));
  // After the fluid model and before the wall collision, which puts back a shift into the wall.
  fluid::ParticleShifting* shifting = nullptr;
  if (fcfg.string("shifting") == "fickian") {
    fluid::ShiftingParams sp;
    sp.coefficient = fcfg.number("shifting_coefficient");
    shifting = static_cast<fluid::ParticleShifting*>(
        &s.add(std::make_unique<fluid::ParticleShifting>(sp)));
  }
  // After the fluid model and before the leak check: puts back particles past the wall.
  fluid::WallCollision* collision = nullptr;
  if (fcfg.string("wall_collision") == "plastic") {
    fluid::WallCollisionParams cp;
    cp.limit = fcfg.number("wall_collision_limit");
    // Buffers too: their columns move along the opening normal, into an oblique branch wall.
    collision =
        static_cast<fluid::WallCollision*>(&s.add(std::make_unique<fluid::WallCollision>(cp)));
  }
  // After the fluid model: checks the state its end_step left (every N steps, and below before
  // every output and checkpoint, so no leaked state is written).
  const std::string leak_mode = fcfg.string("wall_leak");
  fluid::WallLeakCheck* leak = nullptr;
  if (leak_mode != "off") {
    fluid::WallLeakCheckParams lp;
    lp.leak.tolerance = fcfg.number("wall_leak_tolerance");
    lp.interval = static_cast<long>(fcfg.integer("wall_leak_check_interval"));
    lp.stop = leak_mode == "stop";
    leak = static_cast<fluid::WallLeakCheck*>(&s.add(std::make_unique<fluid::WallLeakCheck>(lp)));
  }
  StepControl sc;
  sc.dt_max = engine.si("dt_max");
  sc.scheme = scheme_from_string(engine.string("time_integration"));
  if (sc.scheme == Scheme::Verlet && fp.viscosity > 0.0) {
    // Leapfrog's parasitic mode grows by ~(1 + lambda dt) a step under a dissipative term; the
    // SPH Laplacian's largest eigenvalue is lambda ~ 30 nu / h^2, i.e. lambda dt ~ 3.75 dt /
    // dt_visc (dt_visc = 0.125 h^2 / nu), so 40 steps between Euler steps stay below 2x growth
    // only for dt_visc > ~200 dt (aortic flow at Re ~ 1e4: ~1e4).
    const double dt_acoustic = fp.cfl * h / fp.eos.c0;
    const double dt_visc = viscous_dt(h, fp.viscosity / fp.eos.rho0);
    VSPH_CHECK(dt_visc > 200.0 * dt_acoustic,
               "solver.engine.time_integration: verlet is unstable here: the viscous step limit "
                   << dt_visc << " s is only " << dt_visc / dt_acoustic
                   << " x the acoustic step (needs > 200; low Reynolds number): use symplectic");
  }
  Symplectic integ(sc);
  integ.setup(s);
  if (leak && !leak->active())
    log::info() << "wall-leak check off: no boundary body carries normal and layer";
  for (auto& f : s.store.fields()) {
    bool keep =
        std::find(kOutputFields.begin(), kOutputFields.end(), f.name) != kOutputFields.end();
    s.store.info(f.name).output = keep;
  }

  fs::create_directories(ctx.scratch);
  ctx.mark_checkpoint_dir(ctx.scratch);
  const fs::path ckpt = ctx.scratch / "checkpoint.h5", results = ctx.scratch / "results.h5";
  const double end = tcfg.si("end_time"), dt_out = tcfg.si("output_interval"),
               dt_ck = tcfg.si("checkpoint_interval");
  size_t n_out = 0;
  if (ctx.resume && !fs::exists(ckpt) && fs::exists(ctx.final_out / "checkpoint.h5") &&
      fs::exists(ctx.final_out / "results.h5")) {
    // A finished run continued to a later end time: start from its final checkpoint, if that
    // run was made with the same configuration (but its end time) and inputs.
    const std::string why = ctx.resume_mismatch(ctx.final_out / "manifest.json");
    if (why.empty()) {
      fs::copy_file(ctx.final_out / "checkpoint.h5", ckpt, fs::copy_options::overwrite_existing);
      fs::copy_file(ctx.final_out / "results.h5", results, fs::copy_options::overwrite_existing);
    } else {
      log::info() << "--resume: the finished run in " << ctx.final_out.string()
                  << " is not continued (" << why << ")";
    }
  }
  // A run that failed before its first checkpoint left nothing to resume from: start again.
  const bool resume = ctx.resume && fs::exists(ckpt);
  if (ctx.resume && !resume)
    log::info() << "--resume: no checkpoint in " << ctx.scratch.string() << ", starting at t = 0";
  if (resume) {
    load_checkpoint_or_discard(ckpt, [&] {
      read_checkpoint(ckpt, s);
      VSPH_CHECK(fs::is_regular_file(results), results.string() << ": no results to resume");
      ResultsWriter w = ResultsWriter::open(results);
      w.truncate_after(s.time + 1e-12);
      n_out = w.times().size();
    });
    log::info() << "resuming from the checkpoint at t = " << s.time << " s (step " << s.step << ")";
  } else {
    ResultsWriter::create(results);
  }
  fluid::WallShearParams wp;
  wp.viscosity = fp.viscosity;
  wp.density = fp.eos.rho0;
  BodyMask wall_mask = 0;
  for (const std::string& w : walls) wall_mask |= body_bit(s.store.body_index(w));
  auto output = [&]() {
    if (wall_mask) wall_shear_stress(s, wall_mask, fm->fluid_mask(), wp, s.store.real("wss"));
    ResultsWriter w = ResultsWriter::open(results);
    ParticleSet set = s.store.to_set(kOutputFields);
    // Physical pressure in the results: the SPH pressure is p - reference + background.
    const double to_physical = p_ref - fp.eos.p0;
    if (to_physical != 0.0)
      for (Body& b : set.bodies)
        if (b.has("pressure"))
          for (double& p : b.at("pressure").real) p += to_physical;
    json scalars{{"step", s.step}, {"dt", s.dt}, {"max_speed", fm->stats().vmax}};
    if (ob) scalars.update(ob->scalars(s));
    if (leak && leak->active()) scalars["leaked_particles"] = leak->last().leaked;
    if (collision && collision->active())
      scalars["wall_collisions"] = collision->totals().last_step_count;
    w.set_scalars(w.append(s.time, set), scalars);
    w.flush();
    ++n_out;
  };
  if (n_out == 0) {
    try {
      if (leak) leak->check(s);
    } catch (const BlowUp& e) {
      VSPH_FAIL(in.string() << ": wall leak in the initial particles: " << e.what());
    }
    output();
  }
  double next_out = n_out * dt_out, next_ck = (std::floor(s.time / dt_ck + 1e-9) + 1) * dt_ck;
  Progress progress("solver", end, "s");
  progress.resume_at(s.time);
  const auto t0 = std::chrono::steady_clock::now();
  const long step0 = s.step;
  double vmax_run = 0.0;  // largest fluid speed of the steps this invocation ran
  const StopRequest stop;
  try {
    while (s.time < end - 1e-12) {
      integ.step(s);
      vmax_run = std::max(vmax_run, fm->stats().vmax);
      const bool out_due = s.time >= next_out - 1e-12,
                 ck_due = s.time >= next_ck - 1e-12 || s.time >= end - 1e-12;
      if (leak && (out_due || ck_due)) leak->check(s);
      if (out_due) {
        output();
        next_out = n_out * dt_out;
      }
      if (ck_due || stop.signal()) {
        write_checkpoint(ckpt, s);
        next_ck = (std::floor(s.time / dt_ck + 1e-9) + 1) * dt_ck;
      }
      if (stop.signal()) throw_interrupted(stop.signal(), s.time, s.step, ckpt);
      double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      char extra[128];
      std::snprintf(extra, sizeof extra, "step %ld, dt %.3g s, %.1f steps/s", s.step, s.dt,
                    (s.step - step0) / std::max(wall, 1e-9));
      progress.update(s.time, extra);
    }
  } catch (const BlowUp& e) {
    if (fs::exists(ckpt))
      VSPH_FAIL("blow-up: " << e.what() << " (the last checkpoint is kept in " << ckpt.string()
                            << "; a run with a changed case starts from the beginning)");
    VSPH_FAIL("blow-up: " << e.what() << " (before the first checkpoint: none kept)");
  }
  progress.finish();
  const double declared_speed = fcfg.si("max_speed");
  if (vmax_run > declared_speed)
    log::warn() << "fluid speed reached " << vmax_run << " m/s, above solver.fluid.max_speed "
                << declared_speed << " m/s: c0 = " << fp.eos.c0 << " m/s is less than "
                << fp.eos.c0 / vmax_run << " x the flow speed (density errors grow as Mach^2); "
                << "raise max_speed";
  if (leak && leak->totals().max_leaked > 0)
    log::warn() << "wall leak: up to " << leak->totals().max_leaked
                << " fluid particles past the wall (first at step "
                << leak->totals().first_leak_step << ", t = " << leak->totals().first_leak_time
                << " s); " << leak->last().leaked << " at the last check";
  // Outputs: results (moved from scratch), XDMF, final checkpoint.
  compact_results(results);
  fs::rename(results, ctx.out / "results.h5");
  fs::copy_file(ckpt, ctx.out / "checkpoint.h5", fs::copy_options::overwrite_existing);
  {
    ResultsReader r(ctx.out / "results.h5");
    std::vector<ParticleSet> sets;
    for (size_t k = 0; k < r.steps(); ++k) {
      ParticleSet p = r.step(k, {"position"});
      ParticleSet full = s.store.to_set(kOutputFields);
      for (size_t b = 0; b < full.bodies.size(); ++b) {
        full.bodies[b].count = p.body(full.bodies[b].name).count;
        for (Field& f : full.bodies[b].fields) f.real.clear(), f.ints.clear();
      }
      sets.push_back(std::move(full));
    }
    std::vector<XdmfFrame> frames;
    for (size_t k = 0; k < sets.size(); ++k)
      frames.push_back({r.times()[k], step_group(k), &sets[k]});
    write_xdmf(ctx.out / "results.xdmf", "results.h5", frames, true);
  }
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ctx.summary["steps"] = s.step;
  ctx.summary["simulated_time_s"] = s.time;
  ctx.summary["outputs"] = n_out;
  ctx.summary["particles"] = s.store.size();
  ctx.summary["sound_speed_m_s"] = fp.eos.c0;
  ctx.summary["max_speed_reached_m_s"] = vmax_run;
  ctx.summary["steps_per_s"] = (s.step - step0) / std::max(wall, 1e-9);
  if (leak) ctx.summary["wall_leak"] = wall_leak_summary(*leak, s, wall);
  if (collision && collision->active()) {
    const fluid::WallCollisionTotals& t = collision->totals();
    ctx.summary["wall_collision"] = {{"limit_dp", collision->params().limit},
                                     {"corrections", t.corrections},
                                     {"steps_with_corrections", t.steps_with},
                                     {"max_depth_dp", t.max_depth / s.spacing}};
  }
  if (shifting)
    ctx.summary["particle_shifting"] = {{"coefficient", shifting->params().coefficient},
                                        {"max_shift_dp", shifting->totals().max_shift / s.spacing}};
  if (fm->mdbc_mask()) {
    // mDBC walls at the last evaluation: first-order fits, Shepard fallbacks, no fluid near.
    const fluid::MdbcStats& m = fm->mdbc_stats();
    ctx.summary["mdbc_walls"] = {{"linear", m.linear}, {"shepard", m.shepard}, {"dry", m.dry}};
  }
  if (ob) {
    // Net volume through each opening since t = 0 (into the lumen at inlets, out at outlets)
    // from the particles moved, and each outlet's share of the total outflow.
    json list = json::array();
    double total_out = 0.0;
    std::vector<double> vol;
    for (size_t o = 0; o < ob->openings().size(); ++o) {
      const boundary::TransferTally& t = ob->states()[o].tally;
      const bool inlet = ob->openings()[o].kind == "inlet";
      const double v = (inlet ? t.to_fluid - t.to_buffer : t.to_buffer - t.to_fluid) / fp.eos.rho0;
      vol.push_back(v);
      if (!inlet) total_out += v;
    }
    for (size_t o = 0; o < ob->openings().size(); ++o) {
      const boundary::Opening& op = ob->openings()[o];
      const boundary::OpeningState& st = ob->states()[o];
      json e{{"name", op.name},
             {"kind", op.kind},
             {"volume_ml", vol[o] * 1e6},
             {"particles_created", st.tally.n_created},
             {"particles_deleted", st.tally.n_deleted},
             {"particles_dropped", st.tally.n_dropped},
             {"final_flow_ml_s", (op.kind == "inlet" ? -st.flow : st.flow) * 1e6},
             {"final_pressure_mmhg", st.pressure / units::kMmHg}};
      if (op.kind == "outlet" && total_out > 0) e["outflow_share"] = vol[o] / total_out;
      list.push_back(e);
    }
    ctx.summary["openings"] = list;
  }
}

}  // namespace vsph::solver
