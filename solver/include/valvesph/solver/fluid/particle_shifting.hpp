// Particle shifting: after each step every fluid particle moves a little down the gradient of
// the particle concentration, which keeps the particle distribution regular where the flow
// stretches it (the tensile instability behind branch lips and in suction regions).
// Fickian form of Lind et al. 2012 (J. Comput. Phys. 231:1499, eq. 13) with the diffusion
// coefficient of Skillen et al. 2013 (Comput. Methods Appl. Mech. Eng. 265:163, eq. 19):
// dr_i = -A h |u_i| dt grad C_i, grad C_i = sum_j (m_j / rho_j) grad W_ij, the sum over every
// particle within the support (fluid, buffers and walls, so a wall completes the support).
// For confined flows only: a free surface would need the near-surface correction, not built.
#pragma once
#include <vector>

#include "valvesph/solver/system.hpp"

namespace vsph::solver::fluid {

struct ShiftingParams {
  double coefficient = 2.0;  // A (Skillen et al. 2013 use 2; DualSPHysics's default too)
};

struct ShiftingTotals {
  double max_shift = 0.0;  // m, largest single shift over the run
  double last_max = 0.0;   // m, largest in the last step
};

/// Acts in end_step on the fluid model's body named "fluid" (buffers stay kinematic); the
/// fluid model must come before it. Shifts are computed from the positions at the end of the
/// step and applied together: independent of the thread count.
class ParticleShifting : public Model {
 public:
  explicit ParticleShifting(ShiftingParams p) : p_(p) {}
  std::string name() const override { return "particle_shifting"; }
  void setup(System& s) override;
  void compute(System&) override {}
  void end_step(System& s) override;
  /// "particle_shifting": the coefficient and the largest shift.
  void summarize(const System& s, json& summary, double wall_s) const override;
  json state() const override;
  void restore(const json& j) override;
  const ShiftingTotals& totals() const { return totals_; }
  const ShiftingParams& params() const { return p_; }
  /// grad C_i for each particle of the shifted body (3 per particle, body order).
  std::vector<double> concentration_gradient(const System& s) const;
  /// Shifts the body now with step dt; returns the largest shift (m).
  double shift(System& s, double dt);

 private:
  ShiftingParams p_;
  int body_ = -1;
  BodyMask support_ = 0;
  ShiftingTotals totals_;
};

}  // namespace vsph::solver::fluid
