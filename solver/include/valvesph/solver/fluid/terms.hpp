// The fluid terms: which are on and their case values (FluidTerms), their constants in the pair
// loop (PairTerms), and the one table (terms.cpp) of each term's name, case keys and set-up.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "valvesph/core/schema_binding.hpp"
#include "valvesph/solver/fluid/tait_eos.hpp"

namespace vsph::solver::fluid {

/// Which terms are on, with their coefficients (select_terms() fills it from names; the
/// defaults are the case's: test FluidSection.DefaultsAreTheCases).
struct FluidTerms {
  std::string density_diffusion = "fourtakas2019";  // "none", "molteni2009", "fourtakas2019"
  double delta = 0.1;                               // diffusion coefficient
  bool laminar = true;                              // Lo & Shao 2002
  bool sps = true;                                  // Dalrymple & Rogers 2006
  double alpha = 0.0;                               // artificial viscosity (0: off)
};

/// Constants and switches of the pair terms for one evaluation: the loop's own (kernel, sound
/// speed, packed neighbour data) set by the fluid model, each term's by its set-up in terms.cpp.
template <class T>
struct PairTerms {
  T inv_h = 0, cF = 0, eta2 = 0;  // Wendland C2 gradient factor, eta^2 = 0.01 h^2
  T nu4 = 0;                      // laminar: 4 nu
  T alpha_h = 0, c0 = 0;          // artificial viscosity: alpha h; the sound speed
  T k2dhc0 = 0, ge[3] = {0, 0, 0}, h1 = 0, h2 = 0;  // density diffusion (Fourtakas: ge, h1, h2)
  int diff = 0;                                     // 0 none, 1 Molteni 2009, 2 Fourtakas 2019
  bool laminar = false, artificial = false, sps = false;
  const T* pack = nullptr;      // kPack values per particle (fluid_pairs.hpp)
  const double* tau = nullptr;  // SPS stress, 6 per particle (sps only)
};

/// What a term's set-up reads: the chosen terms, the fluid and the evaluation's h and gravity.
struct TermSetup {
  const FluidTerms& terms;
  const TaitEos& eos;
  double viscosity;  // dynamic, Pa s
  double h;
  std::array<double, 3> gravity;
};

struct TermInfo {
  std::string name;      // as written in case files
  std::string category;  // "density_diffusion", "viscosity", "turbulence", "boundary", ...
  std::string method;    // method and paper
  /// Whether the term is on; its set-up fills its PairTerms constants (null: none).
  bool (*on)(const FluidTerms&) = nullptr;
  void (*setup_float)(const TermSetup&, PairTerms<float>&) = nullptr;
  void (*setup_double)(const TermSetup&, PairTerms<double>&) = nullptr;
};

/// A case key of solver.fluid that sets a field of FluidTerms: a number (unit, default and
/// range in that unit) or, with `category`, the name of the category's term.
struct TermKey {
  std::string key, unit, doc;
  double def = 0.0, min = 0.0, max = 0.0;
  double& (*number)(FluidTerms&) = nullptr;
  std::string category, choice;  // a term name: its category and default
  std::string& (*name)(FluidTerms&) = nullptr;
};

/// Every registered term.
const std::vector<TermInfo>& registered_terms();
/// The case keys of the terms, in the order they are declared.
const std::vector<TermKey>& term_keys();
/// Names registered for one category (for the schema's choices).
std::vector<std::string> term_names(const std::string& category);
/// Sets the terms from names: viscosity ("lo_shao2002" | "none"), turbulence
/// ("dalrymple_rogers2006" | "none"), density_diffusion ("fourtakas2019" | "molteni2009" |
/// "none"); alpha > 0 adds artificial viscosity (Monaghan 1992). Throws on an unknown name.
FluidTerms select_terms(const std::string& viscosity, const std::string& turbulence,
                        const std::string& density_diffusion, double delta, double alpha);
/// Runs the set-up of every term that is on.
void setup_pair_terms(const TermSetup& s, PairTerms<float>& c);
void setup_pair_terms(const TermSetup& s, PairTerms<double>& c);

/// Declares term_keys() in `b`'s schema, each bound to its field in terms_of(S&).
template <class S, class Get>
void bind_terms(Binding<S>& b, Get terms_of) {
  for (const TermKey& k : term_keys()) {
    if (k.name)
      b.string(k.key, k.choice, k.doc, term_names(k.category),
               [terms_of, f = k.name](S& s) -> std::string& { return f(terms_of(s)); });
    else
      b.number(k.key, k.unit, k.def, k.min, k.max, k.doc,
               [terms_of, f = k.number](S& s) -> double& { return f(terms_of(s)); });
  }
}

}  // namespace vsph::solver::fluid
