#include "valvesph/metrics/plane_flux.hpp"

#include <cmath>
#include <limits>

#include "valvesph/core/check.hpp"

namespace vsph::metrics {

PlaneSample sample_plane(const Plane& plane, double slab, const std::vector<double>& position,
                         const std::vector<double>& velocity, const std::vector<double>& volume,
                         const std::vector<double>* pressure) {
  VSPH_CHECK(slab > 0.0, "plane " << plane.name << ": slab thickness must be positive");
  const size_t n = volume.size();
  PlaneSample s;
  double vol = 0.0, pv = 0.0, flux = 0.0;
  s.max_velocity = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    Vec3 d = Vec3(position[3 * i], position[3 * i + 1], position[3 * i + 2]) - plane.centre;
    double h = d.dot(plane.normal);
    if (std::abs(h) > 0.5 * slab) continue;
    if ((d - h * plane.normal).norm() > plane.radius) continue;
    double un = Vec3(velocity[3 * i], velocity[3 * i + 1], velocity[3 * i + 2]).dot(plane.normal);
    ++s.count;
    vol += volume[i];
    flux += volume[i] * un;
    if (pressure) pv += volume[i] * (*pressure)[i];
    s.max_velocity = std::max(s.max_velocity, un);
  }
  VSPH_CHECK(s.count > 0, "plane " << plane.name << " cuts no fluid (no fluid particle within "
                                   << 0.5 * slab * 1e3 << " mm of its disc)");
  // Q = (1/delta) sum V_i u_i.n: SPH sum approximation of (1/delta) int_slab u.n dV (Monaghan
  // 2005).
  s.flow = flux / slab;
  s.pressure = pressure ? pv / vol : 0.0;
  return s;
}

}  // namespace vsph::metrics
