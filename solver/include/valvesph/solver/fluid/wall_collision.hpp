// Wall collision: a fluid particle that has crossed the lumen surface is put back on it and
// loses the velocity with which it moves into the wall (an ideal plastic collision with the
// rigid wall, as the leaflet contact of the mitral SPH paper, eq. 5, with the wall's mass
// infinite). Dynamic boundary particles repel the fluid only through the density they gain,
// which at 1.5-2 mm in a patient arch (branches 4-5 particles across, jets of 3 m/s) lets
// particles through the wall; this is the safety net, and its count is reported.
// The distance past the surface is the wall-leak check's (`past_lumen_surface`).
#pragma once
#include <cstddef>

#include "valvesph/solver/system.hpp"

namespace vsph::solver::fluid {

struct WallCollisionParams {
  /// Collides once more than limit x dp past the lumen surface (0: the surface itself; the
  /// first wall layer lies 0.5 dp out).
  double limit = 0.0;
};

struct WallCollisionTotals {
  long corrections = 0;       // particle-steps put back
  long steps_with = 0;        // steps with at least one
  double max_depth = 0.0;     // deepest correction, m past the limit
  long last_step_count = 0;   // corrections in the last step
};

/// Acts after the other models' end_step on the bodies in `bodies` (the fluid and the buffers,
/// whose columns move along the opening normal and so can run into an oblique branch wall),
/// against the walls whose particles carry normal and layer. Each particle uses only the
/// walls: independent of the thread count.
class WallCollision : public Model {
 public:
  /// bodies 0: the fluid model's fluid bodies (it must come before this model).
  explicit WallCollision(WallCollisionParams p, BodyMask bodies = 0) : p_(p), bodies_(bodies) {}
  std::string name() const override { return "wall_collision"; }
  void setup(System& s) override;
  void compute(System&) override {}
  void end_step(System& s) override;
  /// "wall_collisions": the last step's count.
  void step_scalars(const System&, json& j) const override;
  /// "wall_collision": limit, corrections, steps with any, the deepest.
  void summarize(const System& s, json& summary, double wall_s) const override;
  json state() const override;
  void restore(const json& j) override;
  /// False when no wall body carries normal and layer (nothing to collide with).
  bool active() const { return walls_ != 0; }
  const WallCollisionTotals& totals() const { return totals_; }
  const WallCollisionParams& params() const { return p_; }
  /// Puts back every particle past the limit now; returns how many.
  long collide(System& s);

 private:
  WallCollisionParams p_;
  BodyMask bodies_, walls_ = 0;
  WallCollisionTotals totals_;
};

}  // namespace vsph::solver::fluid
