// aortic_fsi: blood flow through the particle geometry of the particles stage.
#include "valvesph/solver/run/fluid_run.hpp"

#include <algorithm>

#include "valvesph/core/check.hpp"
#include "valvesph/solver/boundary/case_conditions.hpp"
#include "valvesph/solver/boundary/open_boundary_model.hpp"
#include "valvesph/solver/fluid/fluid_model.hpp"
#include "valvesph/solver/fluid/particle_shifting.hpp"
#include "valvesph/solver/fluid/wall_collision.hpp"
#include "valvesph/solver/fluid/wall_leak.hpp"
#include "valvesph/solver/fluid/wall_shear_stress.hpp"
#include "valvesph/solver/integrator.hpp"
#include "valvesph/solver/rigid/mechanical_valve.hpp"
#include "valvesph/solver/run/fluid_section.hpp"
#include "valvesph/solver/run/run_loop.hpp"
#include "valvesph/solver/run/scenario.hpp"

namespace vsph::solver {

namespace {

const std::vector<std::string> kOutputFields{"position", "velocity", "density",   "pressure",
                                             "wss",      "volume",   "mass",      "normal",
                                             "layer",    "region",   "opening_id"};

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

// The blood flow: a System with the fluid's models; results in physical pressure, with the
// wall shear stress of every wall particle.
class FluidSimulation : public SystemSimulation {
 public:
  FluidSimulation(System& s, TimeIntegrator& integ, const fluid::FluidModel& fluid,
                  double to_physical, std::string input)
      : SystemSimulation(s, integ, kOutputFields),
        fluid_(fluid),
        to_physical_(to_physical),
        input_(std::move(input)) {
    for (const BodyRange& b : s.store.bodies())
      if (b.kind == "boundary") walls_ |= body_bit(s.store.body_index(b.name));
    wss_.viscosity = fluid.params().viscosity;
    wss_.density = fluid.params().eos.rho0;
  }

  void before_write(bool initial) override {
    try {
      SystemSimulation::before_write(initial);
    } catch (const BlowUp& e) {
      if (!initial) throw;
      VSPH_FAIL(input_ << ": wall leak in the initial particles: " << e.what());
    }
  }

  ParticleSet snapshot() override {
    if (walls_) wall_shear_stress(s_, walls_, fluid_.fluid_mask(), wss_, s_.store.real("wss"));
    ParticleSet set = SystemSimulation::snapshot();
    // Physical pressure in the results: the SPH pressure is p - reference + background.
    if (to_physical_ != 0.0)
      for (Body& b : set.bodies)
        if (b.has("pressure"))
          for (double& p : b.at("pressure").real) p += to_physical_;
    return set;
  }

 private:
  const fluid::FluidModel& fluid_;
  double to_physical_;
  std::string input_;
  BodyMask walls_ = 0;
  fluid::WallShearParams wss_;
};

}  // namespace

std::unique_ptr<FluidSetup> setup_fluid(const StageContext& ctx) {
  const Config& cfg = ctx.section("solver");
  const Config engine = cfg.section("engine"), fcfg = cfg.section("fluid"),
               tcfg = cfg.section("time");
  const fs::path in = ctx.in_dirs.at(0) / "particles.h5";
  VSPH_CHECK(fs::is_regular_file(in), in.string() << ": particles file not found");
  auto setup = std::make_unique<FluidSetup>();
  System& s = setup->s;
  s.store = ParticleStore::from_set(read_particles_file(in));
  VSPH_CHECK(s.store.has("position"), in.string() << ": particles have no position field");
  VSPH_CHECK(s.store.attributes.contains("spacing") && s.store.attributes["spacing"].is_number(),
             in.string() << ": root attribute 'spacing' missing");
  s.spacing = s.store.attributes["spacing"].get<double>();
  VSPH_CHECK(s.spacing > 0.0, in.string() << ": spacing " << s.spacing << " must be positive");
  VSPH_CHECK(s.store.body_index("fluid") >= 0, in.string() << ": no body 'fluid'");
  for (const BodyRange& b : s.store.bodies())
    VSPH_CHECK(b.kind != "elastic_solid",
               in.string() << ": body " << b.name << " (" << b.kind
                           << "): flexible valves are not supported by the aortic_fsi solver yet");
  const bool open =
      s.store.body_index("inlet_buffer") >= 0 || s.store.body_index("outlet_buffer") >= 0;
  const json& hj = s.store.attributes.value("smoothing_length", json());
  VSPH_CHECK(hj.is_number(), in.string() << ": root attribute 'smoothing_length' missing");
  const double h = hj.get<double>();
  VSPH_CHECK(h >= s.spacing && h <= 3.0 * s.spacing,
             in.string() << ": smoothing_length " << h << " m is not 1 to 3 x the spacing "
                         << s.spacing << " m");
  s.configure(bounding_domain(s.store, engine.si("domain_margin_mm") + 2.0 * h), h);
  const FluidSection fsec = read_fluid_section(fcfg, engine);
  const fluid::FluidParams& fp = fsec.fluid;
  s.gravity = fsec.gravity;
  std::vector<std::string> walls;
  for (const BodyRange& b : s.store.bodies())
    if (b.kind == "boundary") walls.push_back(b.name);
  s.store.add_real("wss", 3, "Pa", walls);
  // Open boundaries first: they set the buffers' state the fluid reads in the same evaluation.
  double p_ref = 0.0;  // physical pressure of the fluid at rest; the SPH pressure is the gauge
  if (open) {
    const Config icfg = cfg.section("inlet"), ocfg = cfg.section("outlets");
    const auto openings = boundary::read_openings(s.store.attributes, in.string());
    VSPH_CHECK(!openings.empty(), in.string() << ": buffer bodies but no root attribute openings");
    boundary::OpenBoundaryParams bp;
    bp.eos = fp.eos;
    const fs::path csv =
        icfg.string("csv").empty() ? fs::path() : ctx.kase.resolve(icfg.string("csv"));
    bp.conditions = boundary::case_conditions(icfg, ocfg, openings, csv, tcfg.si("cycle_period"),
                                              fp.eos.rho0, fp.viscosity);
    p_ref = boundary::initial_outlet_pressure(bp.conditions, openings);
    bp.reference_pressure = p_ref;
    s.add(std::make_unique<boundary::OpenBoundaryModel>(bp));
  }
  auto* fm = static_cast<fluid::FluidModel*>(&s.add(std::make_unique<fluid::FluidModel>(fp)));
  // After the fluid model: the mechanical valve's leaflets sum the force it adds to them.
  if (auto valve = rigid::mechanical_valve_model(s.store, cfg.section("mechanical_valve"),
                                                 fp.eos.rho0, s.spacing, in.string()))
    s.add(std::move(valve));
  // After the fluid model and before the wall collision, which puts back a shift into the wall.
  if (fsec.shifting == "fickian") s.add(std::make_unique<fluid::ParticleShifting>(fsec.shift));
  // After the fluid model and before the leak check: puts back particles past the wall.
  // Buffers too: their columns move along the opening normal, into an oblique branch wall.
  if (fsec.wall_collision == "plastic")
    s.add(std::make_unique<fluid::WallCollision>(fsec.collision));
  // After the fluid model: checks the state its end_step left (every N steps, and before
  // every output and checkpoint, so no leaked state is written).
  if (fsec.wall_leak != "off") s.add(std::make_unique<fluid::WallLeakCheck>(fsec.leak));
  const StepControl sc = read_step_control(engine);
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
  setup->integ = std::make_unique<Symplectic>(sc);
  setup->integ->setup(s);
  for (auto& f : s.store.fields()) {
    bool keep =
        std::find(kOutputFields.begin(), kOutputFields.end(), f.name) != kOutputFields.end();
    s.store.info(f.name).output = keep;
  }
  setup->fluid = fm;
  setup->to_physical = p_ref - fp.eos.p0;
  setup->input = in.string();
  return setup;
}

void run_fluid(StageContext& ctx) {
  const Config tcfg = ctx.section("solver").section("time");
  const std::unique_ptr<FluidSetup> f = setup_fluid(ctx);
  FluidSimulation sim(f->s, *f->integ, *f->fluid, f->to_physical, f->input);
  run_simulation(ctx, sim, read_time_section(tcfg));
}

}  // namespace vsph::solver
