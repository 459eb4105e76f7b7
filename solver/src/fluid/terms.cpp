#include "valvesph/solver/fluid/terms.hpp"

#include <algorithm>

#include "valvesph/core/check.hpp"

namespace vsph::solver::fluid {

const std::vector<TermInfo>& registered_terms() {
  static const std::vector<TermInfo> t{
      {"wcsph", "continuity", "WCSPH continuity (aortic FSI paper eq. 5)"},
      {"symmetric_pressure", "momentum", "pressure gradient (aortic FSI paper eq. 7)"},
      {"tait", "equation_of_state", "Tait equation of state (Monaghan 1994)"},
      {"none", "density_diffusion", "no density diffusion"},
      {"molteni2009", "density_diffusion", "delta-SPH (Molteni & Colagrossi 2009)"},
      {"fourtakas2019", "density_diffusion", "hydrostatic-corrected diffusion (Fourtakas 2019)"},
      {"none", "viscosity", "inviscid"},
      {"lo_shao2002", "viscosity", "laminar viscosity (Lo & Shao 2002, Morris 1997)"},
      {"none", "turbulence", "no turbulence model"},
      {"dalrymple_rogers2006", "turbulence", "SPS Smagorinsky (Dalrymple & Rogers 2006)"},
      {"monaghan1992", "artificial_viscosity", "artificial viscosity (Monaghan 1992)"},
      {"dynamic_crespo2007", "boundary", "dynamic boundary particles (Crespo et al. 2007)"},
  };
  return t;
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

}  // namespace vsph::solver::fluid
