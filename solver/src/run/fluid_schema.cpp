#include "valvesph/solver/fluid/terms.hpp"
#include "valvesph/solver/rigid/mechanical_valve.hpp"
#include "valvesph/solver/run/scenario.hpp"

namespace vsph::solver {

void declare_fluid(Schema& s) {
  auto f = Schema::make("blood (aortic FSI paper: 1060 kg/m^3, 3 mPa s, Newtonian)");
  f->number("density", "kg/m^3", 1060.0, 500.0, 2000.0, "reference density rho0");
  f->number("viscosity", "mPa s", 3.0, 0.0, 1000.0, "dynamic viscosity (Newtonian)");
  f->number("max_speed", "m/s", 2.0, 1e-6, 100.0, "largest expected flow speed (sets c0)");
  f->number("sound_speed_factor", "1", 10.0, 10.0, 100.0,
            "c0 = factor x max_speed (>= 10: Mach <= 0.1)");
  f->number("gamma", "1", 7.0, 1.0, 10.0, "Tait exponent");
  f->number("background_pressure", "mmHg", 0.0, -100.0, 500.0,
            "added to every particle's pressure");
  f->string("viscosity_model", "lo_shao2002", "laminar viscosity term",
            fluid::term_names("viscosity"));
  f->string("turbulence", "dalrymple_rogers2006", "turbulence term (SPS Smagorinsky)",
            fluid::term_names("turbulence"));
  f->number("smagorinsky", "1", 0.12, 0.0, 1.0, "SPS Smagorinsky constant C_s");
  f->number("isotropic_constant", "1", 0.0066, 0.0, 1.0, "SPS constant C_I");
  f->string("density_diffusion", "fourtakas2019", "density diffusion term",
            fluid::term_names("density_diffusion"));
  f->number("delta", "1", 0.1, 0.0, 1.0, "density diffusion coefficient");
  f->number("artificial_viscosity", "1", 0.0, 0.0, 1.0, "Monaghan alpha (0: off)");
  f->string("wall_no_slip", "adami2012", "wall velocity in the viscous terms",
            {"adami2012", "dbc"});
  f->string("wall_boundary", "dbc",
            "wall density: dbc (continuity, Crespo et al. 2007) or mdbc (extrapolated from a "
            "ghost node in the fluid, English et al. 2022; walls need normal and layer)",
            {"dbc", "mdbc"});
  f->numbers("gravity", "m/s^2", {0.0, 0.0, 0.0}, -100.0, 100.0,
             "body force per unit mass (x, y, z)");
  f->numbers("density_band", "1", {0.7, 1.3}, 0.0, 10.0, "allowed rho/rho0 (outside: blow-up)");
  f->number("wall_density_max", "1", 0.0, 0.0, 100.0,
            "largest rho/rho0 of a dynamic-boundary (dbc) wall particle (above: blow-up; 0: not "
            "checked)");
  f->string("wall_leak", "stop",
            "fluid particles through the wall (walls with normal and layer only): stop the run "
            "(blow-up), warn and count, or off",
            {"stop", "warn", "off"});
  f->string("wall_collision", "plastic",
            "a fluid particle past the lumen surface (walls with normal and layer only) is put "
            "back on it without its velocity into the wall (plastic), or left (off)",
            {"plastic", "off"});
  f->number("wall_collision_limit", "1", 0.0, -0.5, 1.0,
            "collide once more than this x dp past the lumen surface (the first wall layer "
            "lies 0.5 dp out)");
  f->string("shifting", "off",
            "particle shifting of the fluid body after each step, Fickian (Lind et al. 2012, "
            "Skillen et al. 2013), for confined flows; or off",
            {"off", "fickian"});
  f->number("shifting_coefficient", "1", 2.0, 0.0, 10.0,
            "A in dr = -A h |u| dt grad C (Skillen et al. 2013: 2)");
  f->integer("wall_leak_check_interval", 10, 1, 1e6,
             "steps between wall-leak checks (also checked at every output and checkpoint)");
  f->number("wall_leak_tolerance", "1", 1.0, 0.5, 10.0,
            "leaked: more than this x dp past the lumen surface (1: through the first wall "
            "layer, whose particles lie 0.5 dp out), or no wall and no fluid neighbour within "
            "the kernel support");
  s.section("fluid", f, "blood properties and fluid terms");

  auto in = Schema::make("inflow: velocity imposed in the inlet buffer (Tafuni et al. 2018)");
  in->string("waveform", "aortic",
             "velocity waveform: built-in physiological aortic flow, "
             "a CSV file (time_s, velocity_m_s), or constant",
             {"aortic", "csv", "constant"});
  in->string("csv", "", "CSV waveform file (waveform csv), repeated every cycle");
  in->number("peak_velocity", "m/s", 1.0, 0.0, 10.0,
             "peak mean inlet velocity (aortic), the velocity (constant)");
  in->number("cycle", "s", 0.8, 0.1, 5.0, "cardiac cycle length");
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
  wk->number("proximal_resistance", "1", 0.0, 0.0, 1e13, "Windkessel R_p, Pa s/m^3 (0: split)");
  wk->number("distal_resistance", "1", 0.0, 0.0, 1e13, "Windkessel R_d, Pa s/m^3 (0: split)");
  wk->number("compliance", "1", 0.0, 0.0, 1e-4, "Windkessel C, m^3/Pa (0: split)");

  auto out = Schema::make("outlets: pressure imposed in the outlet buffers, velocity extrapolated");
  out->string("model", "pressure", "outlet condition: fixed pressure or RCR Windkessel",
              {"pressure", "windkessel"});
  out->number("pressure", "mmHg", 0.0, -100.0, 300.0, "fixed outlet pressure (model pressure)");
  out->number("total_resistance", "1", 1.2e8, 0.0, 1e12,
              "Windkessel: total peripheral resistance, Pa s/m^3 (about 0.9 mmHg s/mL), split "
              "over outlets in inverse proportion to their area");
  out->number("proximal_fraction", "1", 0.09, 0.0, 1.0,
              "Windkessel: proximal share Rp / (Rp + Rd) (Stergiopulos et al. 1999)");
  out->number("total_compliance", "1", 1.0e-8, 0.0, 1e-4,
              "Windkessel: total compliance, m^3/Pa (about 1.3 mL/mmHg), split in proportion to "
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
