// The particle stage's bileaflet mechanical valve in the aortic_fsi solver: a body of kind
// rigid_body whose attribute "parts" lists its parts (field "part": the housing fixed, each
// leaflet on its hinge) and whose attributes give the angle stops (the case's
// particles.aortic_valve.mechanical.closed_angle_deg / open_angle_deg) and the start angle.
#pragma once
#include <memory>
#include <string>

#include "valvesph/core/config.hpp"
#include "valvesph/core/schema_binding.hpp"
#include "valvesph/solver/rigid/rigid_body.hpp"

namespace vsph::solver::rigid {

/// What solver.mechanical_valve sets.
struct MechanicalValveSection {
  double restitution = 0.0;  // leaflet impact on a stop
};

/// The bound keys of solver.mechanical_valve.
const Binding<MechanicalValveSection>& mechanical_valve_binding();

/// Declares solver.mechanical_valve (the leaflets' restitution at their stops).
void declare_mechanical_valve(Schema& s);

/// The rigid-body model of every rigid_body body in the store (nullptr if none), checked: a
/// leaflet without hinge axis, a start outside the stops, a body without parts are refused with
/// one line naming `file`, the body and the part; at setup, a body not inside the lumen (any
/// particle more than one spacing past the lumen surface by the walls' normals and layers, or
/// no fluid within the kernel support of any particle) with one line naming `file` and the body.
/// Sets those bodies' store mass to the fluid's rho0 x volume (they are dynamic boundary particles
/// to the fluid); their own mass is the body's attribute density x volume. Step scalar
/// valve_angle_deg: the leaflets' angles.
std::unique_ptr<Model> mechanical_valve_model(ParticleStore& st, const Config& valve, double rho0,
                                              double dp, const std::string& file);

}  // namespace vsph::solver::rigid
