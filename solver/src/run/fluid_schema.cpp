#include "valvesph/solver/fluid/terms.hpp"
#include "valvesph/solver/rigid/mechanical_valve.hpp"
#include "valvesph/solver/run/fluid_section.hpp"
#include "valvesph/solver/run/scenario.hpp"

namespace vsph::solver {

namespace {

using F = FluidSection;

}  // namespace

const Binding<FluidSection>& fluid_section_binding() {
  static const Binding<FluidSection> bound = [] {
    Binding<F> b("blood (aortic FSI paper: 1060 kg/m^3, 3 mPa s, Newtonian)");
    b.number("density", "kg/m^3", 1060.0, 500.0, 2000.0, "reference density rho0",
             [](F& f) -> double& { return f.fluid.eos.rho0; })
        .number("viscosity", "mPa s", 3.0, 0.0, 1000.0, "dynamic viscosity (Newtonian)",
                [](F& f) -> double& { return f.fluid.viscosity; })
        .number("max_speed", "m/s", 2.0, 1e-6, 100.0, "largest expected flow speed (sets c0)",
                [](F& f) -> double& { return f.fluid.max_speed; })
        .number("sound_speed_factor", "1", 10.0, 10.0, 100.0,
                "c0 = factor x max_speed (>= 10: Mach <= 0.1)", &F::sound_speed_factor)
        .number("gamma", "1", 7.0, 1.0, 10.0, "Tait exponent",
                [](F& f) -> double& { return f.fluid.eos.gamma; })
        .number("background_pressure", "mmHg", 0.0, -100.0, 500.0,
                "added to every particle's pressure",
                [](F& f) -> double& { return f.fluid.eos.p0; })
        .string("viscosity_model", "lo_shao2002", "laminar viscosity term",
                fluid::term_names("viscosity"), &F::viscosity_model)
        .string("turbulence", "dalrymple_rogers2006", "turbulence term (SPS Smagorinsky)",
                fluid::term_names("turbulence"), &F::turbulence)
        .number("smagorinsky", "1", 0.12, 0.0, 1.0, "SPS Smagorinsky constant C_s",
                [](F& f) -> double& { return f.fluid.sps.cs; })
        .number("isotropic_constant", "1", 0.0066, 0.0, 1.0, "SPS constant C_I",
                [](F& f) -> double& { return f.fluid.sps.ci; });
    fluid::bind_terms(b, [](F& f) -> fluid::FluidTerms& { return f.fluid.terms; });
    b.string("wall_no_slip", "adami2012", "wall velocity in the viscous terms",
             {"adami2012", "dbc"}, [](F& f) -> std::string& { return f.fluid.wall_no_slip; })
        .string("wall_boundary", "dbc",
                "wall density: dbc (continuity, Crespo et al. 2007) or mdbc (extrapolated from a "
                "ghost node in the fluid, English et al. 2022; walls need normal and layer)",
                {"dbc", "mdbc"}, [](F& f) -> std::string& { return f.fluid.wall_boundary; });
    b.schema()
        .numbers("gravity", "m/s^2", {0.0, 0.0, 0.0}, -100.0, 100.0,
                 "body force per unit mass (x, y, z)")
        .numbers("density_band", "1", {0.7, 1.3}, 0.0, 10.0, "allowed rho/rho0 (outside: blow-up)");
    b.number("wall_density_max", "1", 0.0, 0.0, 100.0,
             "largest rho/rho0 of a dynamic-boundary (dbc) wall particle (above: blow-up; 0: not "
             "checked)",
             [](F& f) -> double& { return f.fluid.wall_density_max; })
        .string("wall_leak", "stop",
                "fluid particles through the wall (walls with normal and layer only): stop the "
                "run (blow-up), warn and count, or off",
                {"stop", "warn", "off"}, &F::wall_leak)
        .string("wall_collision", "plastic",
                "a fluid particle past the lumen surface (walls with normal and layer only) is "
                "put back on it without its velocity into the wall (plastic), or left (off)",
                {"plastic", "off"}, &F::wall_collision)
        .number("wall_collision_limit", "1", 0.0, -0.5, 1.0,
                "collide once more than this x dp past the lumen surface (the first wall layer "
                "lies 0.5 dp out)",
                [](F& f) -> double& { return f.collision.limit; })
        .string("shifting", "off",
                "particle shifting of the fluid body after each step, Fickian (Lind et al. "
                "2012, Skillen et al. 2013), for confined flows; or off",
                {"off", "fickian"}, &F::shifting)
        .number("shifting_coefficient", "1", 2.0, 0.0, 10.0,
                "A in dr = -A h |u| dt grad C (Skillen et al. 2013: 2)",
                [](F& f) -> double& { return f.shift.coefficient; })
        .integer("wall_leak_check_interval", 10, 1, 1e6,
                 "steps between wall-leak checks (also checked at every output and checkpoint)",
                 [](F& f) -> long& { return f.leak.interval; })
        .number("wall_leak_tolerance", "1", 1.0, 0.5, 10.0,
                "leaked: more than this x dp past the lumen surface (1: through the first wall "
                "layer, whose particles lie 0.5 dp out), or no wall and no fluid neighbour "
                "within the kernel support",
                [](F& f) -> double& { return f.leak.leak.tolerance; });
    return b;
  }();
  return bound;
}

FluidSection read_fluid_section(const Config& f, const Config& engine) {
  FluidSection s;
  fluid_section_binding().read(f, s);
  fluid::FluidParams& p = s.fluid;
  p.eos.c0 = s.sound_speed_factor * p.max_speed;
  p.terms = fluid::select_terms(s.viscosity_model, s.turbulence, p.terms.density_diffusion,
                                p.terms.delta, p.terms.alpha);
  const std::vector<double> g = f.numbers_si("gravity");
  VSPH_CHECK(g.size() == 3, f.path() << ".gravity: needs 3 values");
  s.gravity = {g[0], g[1], g[2]};
  const std::vector<double> band = f.numbers("density_band");
  VSPH_CHECK(band.size() == 2 && band[0] < 1.0 && band[1] > 1.0,
             f.path() << ".density_band: needs [low < 1, high > 1]");
  p.density_band = {band[0], band[1]};
  VSPH_CHECK(p.wall_density_max == 0.0 || p.wall_density_max > 1.0,
             f.path() << ".wall_density_max: " << p.wall_density_max << " (0: off, or above 1)");
  s.leak.stop = s.wall_leak == "stop";
  p.single_precision = engine.string("precision") == "float";
  p.cfl = engine.number("cfl");
  return s;
}

void declare_fluid(Schema& s) {
  const std::shared_ptr<Schema> f = fluid_section_binding().shared();
  s.section("fluid", f, "blood properties and fluid terms");

  auto in = Schema::make("inflow: velocity imposed in the inlet buffer (Tafuni et al. 2018)");
  in->string("waveform", "aortic",
             "velocity waveform: built-in physiological aortic flow, "
             "a CSV file (time_s, velocity_m_s), or constant",
             {"aortic", "csv", "constant"});
  in->string("csv", "", "CSV waveform file (waveform csv), repeated every cycle");
  in->number("peak_velocity", "m/s", 1.0, 0.0, 10.0,
             "peak mean inlet velocity (aortic), the velocity (constant)");
  in->moved("cycle", "solver.time.cycle_period");
  in->number("peak_time", "s", 0.1, 0.0, 5.0, "time of peak systole in the cycle");
  in->number("systole", "s", 0.3, 0.05, 5.0, "length of ejection (aortic waveform)");
  in->string("profile", "plug",
             "velocity profile over the inlet disc (mean = the waveform): plug, parabolic "
             "(Poiseuille) or womersley (Womersley 1955, per Fourier harmonic of the waveform)",
             {"plug", "parabolic", "womersley"});
  in->integer("womersley_harmonics", 10, 0, 50,
              "profile womersley: Fourier harmonics of the waveform kept (0: Poiseuille of the "
              "mean); the imposed mean is this truncated series");
  s.section("inlet", in,
            "inlet boundaries (every opening of kind inlet; buffer particles of "
            "body inlet_buffer)");

  auto wk = Schema::make("one outlet's own values (override the area split)");
  wk->string("name", "", "opening name (particles' openings)").required();
  wk->string("model", "", "pressure or windkessel (empty: outlets.model)",
             {"", "pressure", "windkessel"});
  wk->number("pressure", "mmHg", 0.0, -100.0, 300.0, "fixed pressure (model pressure)").optional();
  wk->number("proximal_resistance", "Pa s/m^3", 0.0, 0.0, 1e13, "Windkessel R_p (0: split)");
  wk->number("distal_resistance", "Pa s/m^3", 0.0, 0.0, 1e13, "Windkessel R_d (0: split)");
  wk->number("compliance", "m^3/Pa", 0.0, 0.0, 1e-4, "Windkessel C (0: split)");

  auto out = Schema::make("outlets: pressure imposed in the outlet buffers, velocity extrapolated");
  out->string("model", "pressure", "outlet condition: fixed pressure or RCR Windkessel",
              {"pressure", "windkessel"});
  out->number("pressure", "mmHg", 0.0, -100.0, 300.0, "fixed outlet pressure (model pressure)");
  out->number("total_resistance", "Pa s/m^3", 1.2e8, 0.0, 1e12,
              "Windkessel: total peripheral resistance (1.2e8: about 0.9 mmHg s/mL), split "
              "over outlets in inverse proportion to their area");
  out->number("proximal_fraction", "1", 0.09, 0.0, 1.0,
              "Windkessel: proximal share Rp / (Rp + Rd) (Stergiopulos et al. 1999)");
  out->number("total_compliance", "m^3/Pa", 1.0e-8, 0.0, 1e-4,
              "Windkessel: total compliance (1e-8: about 1.3 mL/mmHg), split in proportion to "
              "outlet area");
  out->number("initial_pressure", "mmHg", 80.0, 0.0, 200.0, "Windkessel: initial distal pressure");
  out->number("venous_pressure", "mmHg", 0.0, 0.0, 100.0, "Windkessel: pressure behind R_d");
  out->section_list("per_outlet", wk, "per-outlet values (optional)");
  s.section("outlets", out,
            "outlet boundaries (every opening of kind outlet; buffer particles "
            "of body outlet_buffer). The fluid starts at rest at the mean initial outlet pressure");
  rigid::declare_mechanical_valve(s);
}

}  // namespace vsph::solver
