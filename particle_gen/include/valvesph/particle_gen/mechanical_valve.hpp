// A parametric bileaflet mechanical valve (St. Jude-like, aortic FSI paper): a housing ring and
// two flat rigid leaflets on hinge axes, with closed / open angle stops. Leaflet outlines are
// shaped so that the closed leaflets fill the orifice (their projection on the valve plane is
// the circular segment between the central gap and the ring). Mass, centre of mass and inertia
// tensor of each part come from its particles (eq. 8-9 of the paper need M, R0 and I).
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "valvesph/core/particles.hpp"
#include "valvesph/particle_gen/geometry.hpp"

namespace vsph::pgen {

struct MechanicalValveOptions {
  double spacing = 0;
  int layers = 3;
  double diameter = 25e-3, housing_height = 5e-3, housing_thickness = 1.5e-3;
  double leaflet_thickness = 0.8e-3, hinge_offset = 0.55, clearance = 0.2e-3;
  double closed_angle = 30 * M_PI / 180, open_angle = 85 * M_PI / 180, initial_angle = -1;
  double density = 2000;
  Vec3 centre = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();       // downstream (flow) direction
  Vec3 hinge_dir = Vec3::UnitX();  // hinge axis direction (perpendicular to axis)
};

struct RigidPart {
  std::string name;
  double mass = 0;
  Vec3 com = Vec3::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the centre of mass, world axes
  bool fixed = false;
  Vec3 hinge_point = Vec3::Zero(), hinge_axis = Vec3::Zero();  // leaflets
};

struct MechanicalValve {
  Body body;  // "mechanical_valve", kind rigid_body, field "part" (0 housing, 1, 2 leaflets)
  std::vector<RigidPart> parts;
};

MechanicalValve build_mechanical_valve(const MechanicalValveOptions& opt);

}  // namespace vsph::pgen
