// The registry of fluid terms: every term is chosen by its string name here, in one place.
#pragma once
#include <string>
#include <vector>

#include "valvesph/solver/fluid/fluid_model.hpp"

namespace vsph::solver::fluid {

struct TermInfo {
  std::string name;      // as written in case files
  std::string category;  // "density_diffusion", "viscosity", "turbulence", "boundary", ...
  std::string method;    // method and paper
};

/// Every registered term.
const std::vector<TermInfo>& registered_terms();
/// Names registered for one category (for the schema's choices).
std::vector<std::string> term_names(const std::string& category);
/// Sets the terms from names: viscosity ("lo_shao2002" | "none"), turbulence
/// ("dalrymple_rogers2006" | "none"), density_diffusion ("fourtakas2019" | "molteni2009" |
/// "none"); alpha > 0 adds artificial viscosity (Monaghan 1992). Throws on an unknown name.
FluidTerms select_terms(const std::string& viscosity, const std::string& turbulence,
                        const std::string& density_diffusion, double delta, double alpha);

}  // namespace vsph::solver::fluid
