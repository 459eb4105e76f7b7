// Rigid bodies moved by the forces the other models (the fluid) add to their particles: the
// aortic FSI paper's rigid-body equations (eqs. 8-10), with a free, fixed
// or hinged (one rotation about a declared axis, angle stops with an inelastic impact) body.
// Its bodies have Motion::Driven: the integrator leaves them to this model's integrate(), called
// at each update of the scheme, and the fluid still adds its pair force to their acceleration.
// Add it after the models whose forces it sums.
#pragma once
#include <Eigen/Dense>
#include <limits>
#include <string>
#include <vector>

#include "valvesph/solver/system.hpp"

namespace vsph::solver::rigid {

enum class Constraint { Free, Fixed, Hinge };

/// "free", "fixed" or "hinge" (throws vsph::Error naming the value otherwise).
Constraint constraint_from_string(const std::string& name);

/// A hinge: rotation about `axis` through `point` only. The angle is angle0 at the start and
/// grows with a right-handed rotation about axis; it is held in [angle_min, angle_max] (the
/// stops), where an impact reverses the angular velocity times `restitution`.
struct Hinge {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double angle0 = 0.0;  // rad
  double angle_min = -std::numeric_limits<double>::infinity();
  double angle_max = std::numeric_limits<double>::infinity();
  double restitution = 0.0;  // 0: plastic stop, 1: elastic
};

struct RigidBodyParams {
  std::string body;  // the store's body (any kind the fluid sees as a boundary)
  int part = -1;     // only the body's particles whose int field "part" equals this (-1: all)
  std::string name;  // for scalars, summary and errors (default: body, or body/part)
  Constraint constraint = Constraint::Free;
  Hinge hinge;
  /// Solid density, kg/m^3: each particle's mass is density x its volume (field "volume",
  /// else dp^dim); the "mass" field stays the fluid's (dynamic boundary particles).
  double density = 0.0;
  double cfl = 0.2;  // the body's particles move at most cfl h per step (and by force limit)
};

/// The state of one body: pose (centre of mass X, rotation R from the start), momenta.
struct BodyState {
  Eigen::Vector3d x = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  Eigen::Vector3d l = Eigen::Vector3d::Zero();  // angular momentum about the centre of mass
  double angle = 0.0, rate = 0.0;               // hinge angle (rad) and its rate (rad/s)
};

/// One body's mass properties, loads and impact record.
struct RigidBody {
  RigidBodyParams p;
  int b = -1;  // store body index
  double mass = 0.0;
  Eigen::Vector3d x0 = Eigen::Vector3d::Zero();        // centre of mass at the start
  Eigen::Matrix3d inertia0 = Eigen::Matrix3d::Zero();  // about x0, at the start orientation
  double inertia_axis = 0.0;                           // about the hinge axis
  double reach = 0.0;    // largest particle distance from the centre of mass (hinge: axis)
  BodyState now, start;  // current state; the state at t^n during a step
  // The last evaluation's loads: the other models' (the fluid's) sum, and with gravity.
  Eigen::Vector3d fluid_force = Eigen::Vector3d::Zero(), fluid_torque = Eigen::Vector3d::Zero();
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // fluid + gravity
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // about x (hinge: about the point)
  double force_t = 0.0;                              // the evaluation's time
  long impacts = 0;
  double last_impact_rate = 0.0, last_rebound_rate = 0.0, last_impact_time = -1.0;
  double angle_lo = std::numeric_limits<double>::infinity(), angle_hi = -angle_lo;
  Eigen::Vector3d omega() const;  // world angular velocity now
};

class RigidBodyModel : public Model {
 public:
  explicit RigidBodyModel(std::vector<RigidBodyParams> bodies);
  std::string name() const override { return "rigid_bodies"; }
  /// Checks the bodies, computes mass and inertia, sets Motion::Driven and the particles'
  /// offsets in the body frame ("rigid_offset").
  void setup(System& s) override;
  /// Sums the fluid's force on each body's particles (mass x acceleration) and gravity.
  void compute(System& s) override;
  void integrate(System& s, Update u, double dt) override;
  double max_dt(const System& s) const override;
  /// Per body: velocity, angular_velocity, fluid_force/torque and force/torque (with gravity),
  /// centre_of_mass; hinges also angle_deg, angular_rate, hinge_torque.
  void step_scalars(const System&, json& j) const override;
  void summarize(const System&, json& summary, double wall_s) const override;
  json state() const override;
  void restore(const json& j) override;

  const std::vector<RigidBody>& bodies() const { return bodies_; }

 private:
  void place(System& s, const RigidBody& rb) const;  // particles from the body state
  std::vector<RigidBody> bodies_;
};

}  // namespace vsph::solver::rigid
