// The structural mitral valve of the mitral SPH paper (sect. 2.3-2.4): TL-SPH leaflets with a
// fixed (or dilating) annulus, chordae springs to moving papillary tips, the transvalvular
// pressure on the ventricular face, contact between leaflets, within a leaflet and (optionally,
// Rim et al. 2014) between leaflets and chordae; pathologies as case options.
#pragma once
#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "valvesph/core/particles.hpp"
#include "valvesph/solver/system.hpp"
#include "valvesph/structure/chordae_springs.hpp"
#include "valvesph/structure/leaflet_columns.hpp"
#include "valvesph/structure/solid_stepper.hpp"
#include "valvesph/structure/waveforms.hpp"

namespace vsph::structure {

struct MitralOptions {
  NeoHookean material;
  double cfl = 0.3;
  double viscosity_alpha = 1.0;      // Monaghan alpha of eq. 2's Pi
  double hourglass = 0.0;            // Ganzenmueller alpha
  double damping = 0.0;              // 1/s, mass-proportional (tissue/blood damping stand-in)
  double mass_scaling = 1.0;         // density x this (>= 1): larger dt, slower inertia
  double contact_distance_dp = 1.0;  // delta_c / spacing
  double friction = 0.05;
  double contact_floor = 0.67;  // fraction of delta_c below which pairs are moved apart
  bool leaflet_contact = true, self_contact = true, chordae_contact = true;
  double chord_stiffness = 0.0;         // N/m; > 0 overrides particles.h5
  double chord_slack = 0.0;             // p; > 0 overrides particles.h5
  double chord_insertion_radius = 0.0;  // m; > 0 spreads each chord over the leaflet within it
  std::string pathology = "healthy";    // healthy, primary_mr, traumatic_mr, secondary_mr
  std::vector<int> affected_regions{kRegionP1, kRegionP2};
  double stiffness_reduction = 0.2;  // primary MR: K x (1 - this) on the affected chords
  double annulus_dilation = 1.3;     // secondary MR: annulus radius factor
  double papillary_apical = 5e-3;    // secondary MR: tips moved towards the apex (m)
  double papillary_lateral = 3e-3;   // secondary MR: tips moved away from the axis (m)
  double pathology_ramp = 0.15;      // s over which annulus/tips move to the diseased state
  double pathology_settle = 0.05;    // s the diseased geometry settles before the cycle starts
  double preload_damping = 200.0;    // 1/s, mass-proportional, during the preload only
  double remodel_interval = 0.0;     // s; > 0: the preload makes the current shape (leaflets,
                                     // chord lengths) stress-free this often (0: elastic)
  bool remodel_chords = true;        // false: chords keep their length and tether the leaflets
  bool remodel_thickness = true;     // true: the remodelled leaflets keep their segmented
                                     // thickness (they grow); false: they thin as stretched
  double pressure_ramp = 0.02;       // s over which the pressure is ramped from zero
  double start_time = 0.0;           // time in the cycle of the segmented phase (s)
  Waveform pressure = default_transvalvular_pressure(0.8);
  Waveform papillary = default_papillary_motion(0.8);
};

/// The mitral valve as a model on the engine's System (solver/ENGINE.md): its bodies
/// `leaflets` (Motion::Driven) and `chordae` live in the store (populate()), which holds their
/// positions and velocities and the results' fields; the model keeps the total-Lagrangian
/// reference (neighbourhoods, chords) and advances the leaflets in integrate() by its own
/// symplectic-Euler step (contact impulses between kick and drift), limited by max_dt().
class MitralModel : public solver::Model {
 public:
  /// Builds the model from particles.h5's bodies `leaflets` and `chordae`; throws naming the
  /// body, field or value on bad input.
  MitralModel(const ParticleSet& particles, const MitralOptions& options);

  /// Advances one stable step, at most max_dt; returns its size.
  double advance(double max_dt = std::numeric_limits<double>::infinity());
  double time() const { return t_; }
  /// Time in the cycle of the segmented phase: the cycle starts here. Secondary MR first
  /// reaches its diseased geometry in a preload of preload() seconds before it, unloaded.
  double cycle_start() const { return t0_; }
  double preload() const { return preload_; }
  /// Times the valve's stress-free shape was reset to its current one (remodel_interval).
  int remodels() const { return remodels_; }
  /// Min, mean and max over the free leaflet columns of thickness / segmented thickness at the
  /// latest remodelling reset, before any thickness was restored (all 1 before the first).
  const std::array<double, 3>& remodel_thickness_ratio() const { return thickness_ratio_; }
  double dt_limit() const;
  const SolidBody& leaflets() const { return body_; }
  const std::vector<Chord>& chords() const { return chords_; }
  const std::vector<double>& chord_tension() const { return tension_; }
  /// Per chord: the leaflet particles its force is spread over, with their shares.
  const std::vector<ChordInsertion>& chord_insertions() const { return insertions_; }
  const StepState& step_state() const { return state_; }
  std::vector<Vec3> papillary_tips(double t) const;
  double transvalvular_pressure(double t) const;
  double spacing() const { return dp_; }
  const SolidModel& solid() const { return model_; }
  const MitralOptions& options() const { return opt_; }

  // ---- the model on a System (mitral_store.cpp) ----
  std::string name() const override { return "mitral_valve"; }
  /// Builds the valve on an empty System: its bodies in the store, the model in its list, the
  /// clock at the model's start (a preload's, if any); the integrator's setup() follows.
  static MitralModel& add_to(solver::System& s, const ParticleSet& particles,
                             const MitralOptions& options);
  /// The fields of a results.h5 snapshot.
  static std::vector<std::string> output_fields();
  void setup(solver::System& s) override;
  void compute(solver::System&) override {}
  /// On the scheme's last update: one step of the leaflets over dt (<= max_dt).
  void integrate(solver::System& s, solver::Update u, double dt) override;
  double max_dt(const solver::System&) const override { return limit_ = dt_limit(); }
  bool needs_neighbours() const override { return false; }
  void end_step(solver::System& s) override;
  /// Writes the snapshot fields (F, P, Cauchy stress, contact, chord forces and tips) and the
  /// remodelled reference into the store.
  void before_write(solver::System& s) override;
  void step_scalars(const solver::System&, json& j) const override;
  void summarize(const solver::System& s, json& summary, double wall_s) const override;
  /// Clock, counts and remodelling; positions, velocities and a remodelled reference are in
  /// the store. restore() continues bit-identically (same threads).
  json state() const override;
  void restore(solver::System& s, const json& j) override;
  using solver::Model::restore;

 private:
  void prescribe_annulus(SolidBody& b, double t) const;
  void build_obstacles();
  void build_insertions();
  void weigh_insertions();
  void remodel();
  void keep_thickness();
  void maybe_remodel(double t_before);
  void advance_by(double dt);
  /// Adds the bodies `leaflets` and `chordae` with the results' fields (docs/contracts.md)
  /// and the checkpoint's (reference shape, chord rest lengths) to an empty store.
  void populate(solver::ParticleStore& st) const;
  void copy_from_store(const solver::System& s);
  void copy_to_store(solver::System& s) const;
  double ramp(double t, double origin, double duration) const;

  MitralOptions opt_;
  SolidModel model_;
  SolidBody body_;
  std::vector<Chord> chords_;
  std::vector<double> tension_;
  std::vector<ChordInsertion> insertions_;  // per chord: particles and force shares
  std::vector<double> chord_mass_;          // per chord: the mass its spring moves (step limit)
  std::vector<Vec3> tips0_;                 // papillary tips at the segmented phase
  std::vector<Vec3> tip_shift_;             // secondary MR displacement of each tip (fully ramped)
  Vec3 axis_ = Vec3::UnitZ(), centre_ = Vec3::Zero();  // valve axis (atrium -> ventricle)
  double dp_ = 0.0, t_ = 0.0, t0_ = 0.0, preload_ = 0.0;
  double closest_ = 0.0;  // the lattice's closest spacing (1st percentile nearest distance)
  std::vector<Vec3> annulus0_;  // segmented positions the annulus motion is prescribed from
  int remodels_ = 0;
  LeafletColumns columns_;          // the leaflet sheets' particle columns
  std::vector<double> thickness0_;  // per column: its segmented thickness (m)
  std::array<double, 3> thickness_ratio_{1.0, 1.0, 1.0};
  std::vector<int32_t> leaflet_id_, region_, flags_;
  // chordae particles for leaflet-to-chordae contact
  ContactObstacles obstacles_;
  std::vector<int32_t> obstacle_chord_, obstacle_anchor_;
  std::vector<double> obstacle_s_;
  StepState state_;
  long steps_this_run_ = 0;  // steps this process took (the summary's throughput)
  mutable double limit_ = 0.0;  // dt_limit() at the state max_dt() last saw
  int remodels_logged_ = 0;
};

}  // namespace vsph::structure
