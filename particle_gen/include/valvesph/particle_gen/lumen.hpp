// The aortic lumen as particles: a fluid lattice inside the closed lumen surface, wall
// particles in layers offset along the surface normals (layer k at (k + 1/2) dp outside), and
// inlet/outlet buffer zones (fluid lattice particles within the buffer depth of each opening).
#pragma once
#include <vector>

#include "valvesph/core/particles.hpp"
#include "valvesph/particle_gen/inputs.hpp"

namespace vsph::pgen {

struct LumenOptions {
  double spacing = 0;
  double h = 0;
  int wall_layers = 0;  // 0: ceil(2h / dp)
  int buffer_layers = 5;
  double fluid_density = 1060;
  int wall_iterations = 10;
  int min_across = 4;
};

struct LumenParticles {
  Body fluid, wall, inlet_buffer, outlet_buffer;
  double lumen_volume = 0;  // m^3
  double lumen_area = 0;    // m^2 (without the opening caps)
  size_t cap_faces = 0;
  int wall_layers = 0;
};

/// Fluid lattice points inside the closed surface (scan lines along x, CGAL ray crossings),
/// in a deterministic order. `origin` is the lattice's first point.
std::vector<Vec3> fluid_lattice(const class SurfaceIndex& lumen, double spacing);

LumenParticles build_lumen(const TriMesh& lumen, const std::vector<Opening>& openings,
                           const LumenOptions& opt);

/// Removes the particles of a fluid-like body closer than `distance` to any of `points`.
size_t remove_near(Body& body, const std::vector<Vec3>& points, double distance);

/// Positions of a body (its "position" field) as vectors.
std::vector<Vec3> body_positions(const Body& b);

}  // namespace vsph::pgen
