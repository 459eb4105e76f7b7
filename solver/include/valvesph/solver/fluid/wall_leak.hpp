// Wall-leak check: fluid particles that got through the wall of a confined lumen.
// Wall particles carry `normal` (out of the lumen) and `layer` (layer k lies (k + 1/2) dp
// outside the lumen surface, docs/contracts.md), so from the nearest wall particle w within the
// kernel support a fluid particle i lies d = (x_i - x_w) . n_w + (layer_w + 1/2) dp past the
// lumen surface (negative inside). It has leaked when d > tolerance x dp, or when it has neither
// a wall nor a fluid neighbour within the support (an escapee: a confined lumen has no free
// surface, so only a particle outside it is alone).
#pragma once
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "valvesph/solver/neighbour_list.hpp"
#include "valvesph/solver/system.hpp"

namespace vsph::solver::fluid {

struct WallLeakParams {
  /// Leaked when d > tolerance x dp. 1 dp: through the first wall layer's shell [0, dp].
  double tolerance = 1.0;
  /// A particle with no wall and no fluid neighbour within the support counts as leaked
  /// (confined lumens only; a free surface has such splash particles).
  bool isolated_is_leak = true;
};

inline constexpr size_t kNoWall = static_cast<size_t>(-1);

/// One leaked particle (store indices are valid until the next sort).
struct WallLeak {
  size_t index = kNoWall;  // the fluid particle
  size_t wall = kNoWall;   // its nearest wall particle (kNoWall: isolated)
  double distance = std::numeric_limits<double>::infinity();  // d, m (infinite: isolated)
};

struct WallLeakReport {
  size_t checked = 0;  // fluid particles tested
  size_t leaked = 0;
  size_t isolated = 0;  // of which without any neighbour
  WallLeak worst;       // the one furthest past the wall (isolated first); valid if leaked > 0
  /// Largest d of the particles that have a wall neighbour (the margin to the tolerance), m;
  /// -infinity when none has.
  double max_distance = -std::numeric_limits<double>::infinity();
};

/// The bodies of kind `boundary` whose particles carry `normal` and `layer` (0 when none:
/// the check does not apply, e.g. a tank without wall normals).
BodyMask leak_check_walls(const ParticleStore& st);

/// How far the point x (particle `self`, excluded) lies past the lumen surface, from its
/// nearest wall particle of `walls` within the kernel support (ties: the lower index).
struct WallDistance {
  size_t wall = kNoWall;  // kNoWall: no wall particle within the support
  double distance = 0.0;  // d, m (negative inside the lumen)
};
/// `xs`: the store's positions as x, y, z arrays (those of `walls` as they are now).
WallDistance past_lumen_surface(const System& s, const SoaPositions& xs, const double* x,
                                size_t self, BodyMask walls);

/// Tests every particle of the bodies in `fluid` against the wall particles of `walls` (one
/// neighbour query each, in parallel; deterministic for any thread count). Uses the grid as
/// last sorted: the wall particles are fixed, the fluid moved less than a step since.
WallLeakReport find_wall_leaks(const System& s, BodyMask fluid, BodyMask walls,
                               const WallLeakParams& p);

/// One line: step, time, particle id, body, position, how far past the lumen surface (mm and
/// dp), the nearest wall particle (id, body, layer, region when present), the count.
std::string describe_leak(const System& s, const WallLeakReport& r, const WallLeakParams& p);

struct WallLeakCheckParams {
  WallLeakParams leak;
  long interval = 10;  // steps between checks (also run on demand by check())
  bool stop = true;    // a leak throws BlowUp; false: count and warn
};

/// Runs the check every `interval` steps after the other models' end_step (add it after the
/// fluid model, whose fluid bodies it tests) and on demand; counts for the stage summary.
class WallLeakCheck : public Model {
 public:
  explicit WallLeakCheck(WallLeakCheckParams p) : p_(p) {}
  std::string name() const override { return "wall_leak"; }
  /// Finds the fluid model's fluid bodies and the wall bodies with normal and layer.
  void setup(System& s) override;
  void compute(System&) override {}
  void end_step(System& s) override;
  /// Checks before every output and checkpoint: no leaked state is written.
  void before_write(System& s) override { check(s); }
  void step_scalars(const System&, json& j) const override;
  /// "wall_leak": mode, checks, leaks and their first step, the margin, the cost; warns if any.
  void summarize(const System& s, json& summary, double wall_s) const override;
  json state() const override;
  void restore(const json& j) override;

  /// False when no wall body carries normal and layer: check() then does nothing.
  bool active() const { return walls_ != 0; }
  /// Checks now (once per step: a second call in the same step returns the same report).
  /// Throws BlowUp on a leak when `stop`; otherwise warns when the count reaches a new high.
  const WallLeakReport& check(System& s);
  const WallLeakReport& last() const { return last_; }
  const WallLeakCheckParams& params() const { return p_; }

  /// Totals over the run (restored from checkpoints).
  struct Totals {
    long checks = 0;
    size_t max_leaked = 0;
    long first_leak_step = -1;  // -1: none
    double first_leak_time = 0.0;
    double max_distance = -std::numeric_limits<double>::infinity();  // m, over all checks
    double seconds = 0.0;   // wall-clock time spent checking, this process only
    long timed_checks = 0;  // checks in this process (seconds / timed_checks: cost per check)
  };
  const Totals& totals() const { return totals_; }

 private:
  WallLeakCheckParams p_;
  BodyMask fluid_ = 0, walls_ = 0;
  WallLeakReport last_;
  long last_step_ = -1;
  Totals totals_;
};

}  // namespace vsph::solver::fluid
