// Weakly compressible SPH fluid (aortic FSI paper eqs. 4-7) with dynamic boundary particles
// (Crespo et al. 2007) for walls and moving solids. One fused neighbour loop evaluates the
// terms chosen by name (terms.hpp) for every fluid particle; each term lives in its own header.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "valvesph/solver/fluid/tait_eos.hpp"
#include "valvesph/solver/fluid/terms.hpp"
#include "valvesph/solver/fluid/turbulence_sps_dalrymple_rogers2006.hpp"
#include "valvesph/solver/fluid/wall_mdbc.hpp"
#include "valvesph/solver/neighbour_list.hpp"
#include "valvesph/solver/system.hpp"

namespace vsph::solver::fluid {

/// Defaults are solver.fluid's (blood, c0 = 10 x 2 m/s; test: FluidSection.DefaultsAreTheCases).
struct FluidParams {
  TaitEos eos{1060.0, 20.0, 7.0, 0.0};
  double viscosity = 3e-3;  // dynamic, Pa s
  FluidTerms terms;
  TurbulenceSpsDalrympleRogers2006 sps;
  /// Wall velocity seen by the viscous terms: "adami2012" (no-slip ghost velocity 2 u_w - the
  /// Shepard-interpolated fluid velocity, Adami, Hu & Adams 2012) or "dbc" (the wall's own).
  std::string wall_no_slip = "adami2012";
  /// Wall density: "dbc" (continuity, clamped >= rho0) or "mdbc" (walls of kind boundary, with
  /// normal and layer, take the fluid density extrapolated from a ghost node: wall_mdbc.hpp).
  std::string wall_boundary = "dbc";
  /// Scale the laminar viscosity of each fluid particle by d / tr(-sum_j V_j F_ij x_ij x_ij^T),
  /// the discrete second moment of the kernel (1.8 % at h = 1.4 dp on a lattice), where the
  /// support is full (the trace within 20 % of d).
  bool laplacian_normalisation = true;
  double max_speed = 2.0;  // m/s, the declared largest flow speed (c0 = 10 x this by default)
  double cfl = 0.2;        // safety factor on the acoustic and force limits
  bool single_precision = false;                 // pair arithmetic in float (positions stay double)
  std::array<double, 2> density_band{0.7, 1.3};  // x rho0; outside is a blow-up
  /// x rho0: a DBC wall particle above it is a blow-up (0: not checked, the default). The
  /// arch's walls pressed by outlet buffers passed 3 rho0 by 0.04 s and 50 rho0 by 0.12 s; but
  /// the 2-D channel validations' corner wall under a buffer also grows (2 rho0 by 0.13-0.21 s)
  /// without harming their flow, so the check is the user's choice.
  double wall_density_max = 0.0;
  /// Body kinds that move with the fluid / act as dynamic boundary particles.
  std::vector<std::string> fluid_kinds{"fluid", "inlet_buffer", "outlet_buffer"};
  std::vector<std::string> boundary_kinds{"boundary", "elastic_solid", "rigid_body"};
};

/// Per-evaluation statistics (interactions, extremes) for logs and benchmarks.
struct FluidStats {
  double vmax = 0.0, amax = 0.0;
  long long pairs = 0;  // fluid-particle interactions of the last evaluation
};

class FluidModel : public Model {
 public:
  explicit FluidModel(FluidParams p) : p_(std::move(p)) {}
  std::string name() const override { return "fluid"; }
  void setup(System& s) override;
  void compute(System& s) override;
  double max_dt(const System& s) const override;
  void end_step(System& s) override;
  /// "max_speed": the fluid's largest speed at the last evaluation.
  void step_scalars(const System&, json& j) const override { j["max_speed"] = stats_.vmax; }
  /// Sound speed, the largest speed this process's steps reached (a warning if above the
  /// declared max_speed), and the mDBC walls' fits at the last evaluation.
  void summarize(const System& s, json& summary, double wall_s) const override;

  const FluidParams& params() const { return p_; }
  const FluidStats& stats() const { return stats_; }
  BodyMask fluid_mask() const { return fluid_mask_; }
  BodyMask boundary_mask() const { return boundary_mask_; }
  /// The walls whose density mDBC sets (0 with wall_boundary dbc) and the last update's counts.
  BodyMask mdbc_mask() const { return mdbc_mask_; }
  const MdbcStats& mdbc_stats() const { return mdbc_stats_; }
  /// Counts pairs in the next evaluation (costs a little; for benchmarks).
  void count_pairs(bool on) { count_pairs_ = on; }

 private:
  template <class T>
  void interact(System& s);
  void update_pressure(System& s);
  void update_sps(System& s);
  void update_wall_velocity(System& s);
  FluidParams p_;
  FluidStats stats_;
  BodyMask fluid_mask_ = 0, boundary_mask_ = 0, mdbc_mask_ = 0;
  MdbcStats mdbc_stats_;
  bool count_pairs_ = false;
  double vmax_run_ = 0.0;  // largest fluid speed of the steps this process ran
  SoaPositions soa_;       // positions as x, y, z arrays for the neighbour search (each evaluation)
};

}  // namespace vsph::solver::fluid
