// Open boundaries: inlet and outlet buffer zones after Tafuni et al. 2018 (Comput. Methods
// Appl. Mech. Eng. 342). Buffer particles fill a slab of depth D >= 2h inside each opening
// plane, so fluid particles near an opening have a full kernel support. Each evaluation gives
// them the imposed quantity and, for the others, the first-order extrapolation of the fluid
// across the buffer-fluid interface (ghost_extrapolation.hpp):
//   velocity condition (inlets): v = mean velocity(t) x profile along the inward normal,
//     density extrapolated plus the characteristic term rho0 (u - u_fluid) / c0 (so the fluid
//     is pushed or pulled to the imposed velocity, inflow or backflow);
//   pressure / Windkessel condition (outlets): density from the imposed pressure, velocity
//     extrapolated; the RCR Windkessel is driven by the flow measured in the buffer.
// Buffer particles move along the opening normal with their normal velocity; particles cross
// between the fluid and the zones at the end of each step (buffer_transfer.hpp).
// Add it BEFORE the fluid model: its compute() sets the buffer state the fluid then reads.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "valvesph/solver/boundary/buffer_transfer.hpp"
#include "valvesph/solver/boundary/opening.hpp"
#include "valvesph/solver/fluid/tait_eos.hpp"
#include "valvesph/solver/inflow/windkessel_rcr.hpp"
#include "valvesph/solver/inflow/womersley.hpp"
#include "valvesph/solver/neighbour_list.hpp"
#include "valvesph/solver/system.hpp"

namespace vsph::solver::boundary {

struct OpeningCondition {
  enum class Type { Velocity, Pressure, Windkessel };
  Type type = Type::Pressure;
  std::function<double(double)> velocity;  // mean velocity into the lumen at time t, m/s
  std::string profile = "plug";            // over the opening (inflow::profile_factor)
  double pressure = 0.0;                   // Pa (Type::Pressure)
  inflow::WindkesselRcr windkessel;        // (Type::Windkessel; initial state in pc)
  // profile "womersley": the local velocity (s = r / sqrt(area / pi), t), replacing
  // velocity x profile; setup() normalises it over the zone's particles.
  std::shared_ptr<inflow::WomersleyProfile> womersley;
};

struct OpenBoundaryParams {
  fluid::TaitEos eos;  // the fluid's (density <-> pressure)
  std::string fluid_body = "fluid";
  std::map<std::string, OpeningCondition> conditions;  // by opening name; one per opening
  /// Physical pressure of the fluid at rest (density rho0): the SPH pressure is
  /// p - reference_pressure + eos.p0, so a uniform physiological level (80 mmHg) does not act
  /// on the kernel's truncation errors while a background eos.p0 larger than the suction of a
  /// backflow keeps it positive (no tensile fracture of the fluid at a reversing inlet).
  /// Imposed and reported pressures are physical.
  double reference_pressure = 0.0;
  double det_min = 1e-3;  // fit_linear: below, the Shepard average
};

/// Per opening, after each step.
struct OpeningState {
  double flow = 0.0;      // m^3/s out of the lumen: buffer mass flux / rho0
  double pressure = 0.0;  // Pa (physical), mean over the buffer particles
  size_t particles = 0;   // buffer particles
  long linear_fits = 0, shepard_fits = 0, empty_fits = 0;  // of the last evaluation
  TransferTally tally;                                     // accumulated since t = 0
};

class OpenBoundaryModel : public Model {
 public:
  explicit OpenBoundaryModel(OpenBoundaryParams p) : p_(std::move(p)) {}
  std::string name() const override { return "open_boundaries"; }
  void setup(System& s) override;
  void begin_step(System& s) override;
  void compute(System& s) override;
  void end_step(System& s) override;
  json state() const override;
  void restore(const json& j) override;

  const std::vector<Opening>& openings() const { return openings_; }
  const std::vector<OpeningState>& states() const { return states_; }
  /// Step scalars for results.h5: flow_<name> (m^3/s; positive into the lumen at inlets, out
  /// of it at outlets), pressure_<name> (Pa), lumen_mass (kg).
  void step_scalars(const System& s, json& j) const override;
  /// "openings": per opening the net volume through it since t = 0 (into the lumen at inlets,
  /// out at outlets) from the particles moved, particles created, deleted and dropped, the
  /// final flow and pressure, and each outlet's share of the total outflow.
  void summarize(const System& s, json& summary, double wall_s) const override;
  /// Mass in the lumen: fluid plus each buffer particle weighted by d / D (continuous in time
  /// as particles cross the interface or are created at the plane).
  double lumen_mass(const System& s) const;
  /// The pressure imposed at opening o now (Pa, physical; pressure and Windkessel conditions).
  double imposed_pressure(size_t o) const;
  double reference_pressure() const { return p_.reference_pressure; }

 private:
  void impose(System& s);
  void measure(System& s);
  OpenBoundaryParams p_;
  std::vector<Opening> openings_;
  std::vector<ZoneColumns> columns_;  // per opening, from its zone's particles at setup
  SoaPositions xs_;                   // positions as x, y, z arrays for the fits (each evaluation)
  std::vector<OpeningCondition> cond_;
  std::vector<double> profile_norm_;
  std::vector<OpeningState> states_;
  int fluid_ = -1;
};

}  // namespace vsph::solver::boundary
