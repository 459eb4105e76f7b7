// Time integration with a variable step from the CFL, force and viscous criteria: the symplectic
// position-Verlet scheme (Leimkuhler et al. 1996; two force evaluations a step) or the Verlet
// scheme of DualSPHysics (Crespo et al. 2015, Comput. Phys. Commun. 187, eqs. 22-24; one
// evaluation a step, an Euler step every `verlet_euler_every` steps to decouple the leapfrog).
#pragma once
#include <cmath>
#include <stdexcept>
#include <string>

#include "valvesph/solver/system.hpp"

namespace vsph::solver {

/// CFL (acoustic) limit: dt <= C h / (c + v_max) (Monaghan 1992).
inline double cfl_dt(double h, double c, double vmax) { return h / (c + vmax); }
/// Force limit: dt <= sqrt(h / |a|_max) (Monaghan & Kos 1999).
inline double force_dt(double h, double amax) {
  return amax > 0.0 ? std::sqrt(h / amax) : INFINITY;
}
/// Viscous limit: dt <= 0.125 h^2 / nu (Morris, Fox & Zhu 1997).
inline double viscous_dt(double h, double nu) { return nu > 0.0 ? 0.125 * h * h / nu : INFINITY; }

enum class Scheme { Symplectic, Verlet };

/// "symplectic" or "verlet" (throws vsph::Error naming the value otherwise).
Scheme scheme_from_string(const std::string& name);

struct StepControl {
  Scheme scheme = Scheme::Symplectic;
  int verlet_euler_every = 40;  // DualSPHysics's VerletSteps default
  double dt_fixed = 0.0;        // > 0: constant step
  double dt_max = 1e-3;
  double dt_min = 1e-12;  // a smaller step is a blow-up
};

/// Thrown when the state is not physical any more (NaN, density band, leaving the box).
class BlowUp : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TimeIntegrator {
 public:
  explicit TimeIntegrator(StepControl c = {}) : control_(c) {}
  /// Registers the fields the scheme needs and calls every model's setup().
  void setup(System& s);
  /// One step: begin_step, evaluate at t^n (sets dt), then symplectic: half step, evaluate at
  /// t^{n+1/2}, full step; Verlet: the full step from the rates at t^n; then end_step.
  /// The step is at most dt_cap (a preload's end). Throws BlowUp.
  void step(System& s, double dt_cap = INFINITY);
  /// Sorts the store and evaluates every model's rates (zeroing them first).
  void evaluate(System& s);
  const StepControl& control() const { return control_; }

 private:
  void sort(System& s);
  double choose_dt(System& s, double dt_cap) const;
  void symplectic_step(System& s, double dt);
  void verlet_step(System& s, double dt);
  void finish_step(System& s, double dt);
  StepControl control_;
  bool sorted_ = true;  // some model visits neighbours (setup)
};

/// The default scheme's integrator (symplectic unless StepControl says otherwise).
using Symplectic = TimeIntegrator;

}  // namespace vsph::solver
