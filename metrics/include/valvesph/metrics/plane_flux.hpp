// Flow quantities on a declared cross-section plane from fluid particles: the particles in a
// thin slab around the plane disc stand for the section.
#pragma once
#include <string>
#include <vector>

#include "valvesph/metrics/stress.hpp"

namespace vsph::metrics {

struct Plane {
  std::string name;
  Vec3 centre = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // unit; flow is positive along it
  double radius = 0;            // m, disc radius
};

struct PlaneSample {
  size_t count = 0;         // fluid particles in the slab
  double flow = 0;          // m^3/s along the normal
  double pressure = 0;      // Pa, volume-weighted mean over the slab
  double max_velocity = 0;  // m/s, largest velocity component along the normal in the slab
};

/// Samples the plane: Q = (1/delta) sum_slab V_i (u_i . n) (volume flux through a slab of
/// thickness delta, the SPH analogue of int u.n dA); throws naming the plane if the slab holds
/// no fluid particle.
PlaneSample sample_plane(const Plane& plane, double slab, const std::vector<double>& position,
                         const std::vector<double>& velocity, const std::vector<double>& volume,
                         const std::vector<double>* pressure);

}  // namespace vsph::metrics
