// Time integration: the symplectic position-Verlet scheme (Leimkuhler et al. 1996, as used by
// DualSPHysics) with a variable step from the CFL, force and viscous criteria.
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

struct StepControl {
  double dt_fixed = 0.0;  // > 0: constant step
  double dt_max = 1e-3;
  double dt_min = 1e-12;  // a smaller step is a blow-up
};

/// Thrown when the state is not physical any more (NaN, density band, leaving the box).
class BlowUp : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Symplectic {
 public:
  explicit Symplectic(StepControl c = {}) : control_(c) {}
  /// Registers the fields the scheme needs and calls every model's setup().
  void setup(System& s);
  /// One step: begin_step, evaluate at t^n (sets dt), half step, evaluate at t^{n+1/2},
  /// full step, end_step. Throws BlowUp.
  void step(System& s);
  /// Sorts the store and evaluates every model's rates (zeroing them first).
  void evaluate(System& s);
  const StepControl& control() const { return control_; }

 private:
  void sort(System& s);
  StepControl control_;
};

}  // namespace vsph::solver
