#include "valvesph/solver/fluid/terms.hpp"

#include <algorithm>
#include <type_traits>
#include <utility>

#include "valvesph/core/check.hpp"

namespace vsph::solver::fluid {

namespace {

// A row of the table; `setup` is a generic lambda without captures, (const TermSetup&, auto& c)
// with c a PairTerms<float> or PairTerms<double>.
template <class Setup>
TermInfo term(std::string name, std::string category, std::string method,
              bool (*on)(const FluidTerms&), Setup setup) {
  return {std::move(name), std::move(category), std::move(method), on, setup, setup};
}
TermInfo term(std::string name, std::string category, std::string method) {
  return {std::move(name), std::move(category), std::move(method)};
}

template <class C>
using Real = std::remove_reference_t<decltype(std::declval<C&>().inv_h)>;

// Density diffusion, both forms: the coefficient 2 delta h c0 and which (1 Molteni, 2 Fourtakas).
template <class C>
void set_diffusion(const TermSetup& s, C& c, int kind) {
  c.k2dhc0 = static_cast<Real<C>>(2.0 * s.terms.delta * s.h * s.eos.c0);
  c.diff = kind;
}

}  // namespace

const std::vector<TermInfo>& registered_terms() {
  static const std::vector<TermInfo> t{
      term("wcsph", "continuity", "WCSPH continuity (aortic FSI paper eq. 5)"),
      term("symmetric_pressure", "momentum", "pressure gradient (aortic FSI paper eq. 7)"),
      term("tait", "equation_of_state", "Tait equation of state (Monaghan 1994)"),
      term("none", "density_diffusion", "no density diffusion"),
      term(
          "molteni2009", "density_diffusion", "delta-SPH (Molteni & Colagrossi 2009)",
          [](const FluidTerms& f) { return f.density_diffusion == "molteni2009"; },
          [](const TermSetup& s, auto& c) { set_diffusion(s, c, 1); }),
      term(
          "fourtakas2019", "density_diffusion", "hydrostatic-corrected diffusion (Fourtakas 2019)",
          [](const FluidTerms& f) { return f.density_diffusion == "fourtakas2019"; },
          [](const TermSetup& s, auto& c) {
            using T = Real<decltype(c)>;
            set_diffusion(s, c, 2);
            // The hydrostatic part to second order in eps = rho0 g.x_ji / B (|eps| ~ 1e-3):
            // rho0 [(1 + eps)^(1/gamma) - 1] = rho0 [eps/gamma - (gamma - 1) eps^2 / (2 gamma^2)].
            const double gam = s.eos.gamma;
            for (int a = 0; a < 3; ++a)
              c.ge[a] = static_cast<T>(s.eos.rho0 * s.gravity[a] / s.eos.B());
            c.h1 = static_cast<T>(s.eos.rho0 / gam);
            c.h2 = static_cast<T>(-s.eos.rho0 * (gam - 1.0) / (2.0 * gam * gam));
          }),
      term("none", "viscosity", "inviscid"),
      term(
          "lo_shao2002", "viscosity", "laminar viscosity (Lo & Shao 2002, Morris 1997)",
          [](const FluidTerms& f) { return f.laminar; },
          [](const TermSetup& s, auto& c) {
            using T = Real<decltype(c)>;
            c.nu4 = static_cast<T>(4.0 * s.viscosity / s.eos.rho0);
            c.laminar = c.nu4 > T(0);
          }),
      term("none", "turbulence", "no turbulence model"),
      term(
          "dalrymple_rogers2006", "turbulence", "SPS Smagorinsky (Dalrymple & Rogers 2006)",
          [](const FluidTerms& f) { return f.sps; },
          [](const TermSetup&, auto& c) { c.sps = true; }),
      term(
          "monaghan1992", "artificial_viscosity", "artificial viscosity (Monaghan 1992)",
          [](const FluidTerms& f) { return f.alpha > 0.0; },
          [](const TermSetup& s, auto& c) {
            using T = Real<decltype(c)>;
            c.alpha_h = static_cast<T>(s.terms.alpha * s.h);
            c.artificial = c.alpha_h > T(0);
          }),
      term("dynamic_crespo2007", "boundary", "dynamic boundary particles (Crespo et al. 2007)"),
  };
  return t;
}

// Keys of solver.fluid that set FluidTerms (viscosity_model and turbulence, which name the
// term of their category, are the section's own: run/fluid_schema.cpp).
const std::vector<TermKey>& term_keys() {
  static const std::vector<TermKey> k{
      {.key = "density_diffusion",
       .doc = "density diffusion term",
       .category = "density_diffusion",
       .choice = "fourtakas2019",
       .name = [](FluidTerms& t) -> std::string& { return t.density_diffusion; }},
      {.key = "delta",
       .unit = "1",
       .doc = "density diffusion coefficient",
       .def = 0.1,
       .min = 0.0,
       .max = 1.0,
       .number = [](FluidTerms& t) -> double& { return t.delta; }},
      {.key = "artificial_viscosity",
       .unit = "1",
       .doc = "Monaghan alpha (0: off)",
       .def = 0.0,
       .min = 0.0,
       .max = 1.0,
       .number = [](FluidTerms& t) -> double& { return t.alpha; }},
  };
  return k;
}

std::vector<std::string> term_names(const std::string& category) {
  std::vector<std::string> out;
  for (const TermInfo& t : registered_terms())
    if (t.category == category) out.push_back(t.name);
  return out;
}

namespace {
void check_name(const std::string& category, const std::string& name) {
  auto names = term_names(category);
  VSPH_CHECK(std::find(names.begin(), names.end(), name) != names.end(),
             category << ": unknown term '" << name << "'");
}
}  // namespace

FluidTerms select_terms(const std::string& viscosity, const std::string& turbulence,
                        const std::string& density_diffusion, double delta, double alpha) {
  check_name("viscosity", viscosity);
  check_name("turbulence", turbulence);
  check_name("density_diffusion", density_diffusion);
  VSPH_CHECK(alpha >= 0.0, "artificial viscosity alpha must be >= 0, got " << alpha);
  FluidTerms t;
  t.laminar = viscosity == "lo_shao2002";
  t.sps = turbulence == "dalrymple_rogers2006";
  t.density_diffusion = density_diffusion;
  t.delta = delta;
  t.alpha = alpha;
  return t;
}

void setup_pair_terms(const TermSetup& s, PairTerms<float>& c) {
  for (const TermInfo& t : registered_terms())
    if (t.on && t.on(s.terms)) t.setup_float(s, c);
}
void setup_pair_terms(const TermSetup& s, PairTerms<double>& c) {
  for (const TermInfo& t : registered_terms())
    if (t.on && t.on(s.terms)) t.setup_double(s, c);
}

}  // namespace vsph::solver::fluid
