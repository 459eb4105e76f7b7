// The aortic lumen as particles: a fluid lattice inside the closed lumen surface, wall
// particles in layers offset along the surface normals (layer k at (k + 1/2) dp outside), and
// inlet/outlet buffer zones (fluid lattice particles within the buffer depth of each opening).
#pragma once
#include <vector>

#include "valvesph/core/particles.hpp"
#include "valvesph/particle_gen/inputs.hpp"

namespace vsph::pgen {

/// Wall layers a lumen gets: `declared`, or (0) enough to cover the kernel support 2h.
int wall_layer_count(int declared, double h, double dp);

struct LumenOptions {
  double spacing = 0;
  double h = 0;
  int wall_layers = 0;  // 0: ceil(2h / dp)
  int buffer_layers = 5;
  double fluid_density = 1060;
  int wall_iterations = 10;
  int min_across = 4;
  int fluid_relaxation_iterations = 40;
  double relaxation_band = 0;          // see RelaxOptions::band
  double relaxation_tolerance = 0.02;  // see RelaxOptions::tolerance
};

struct RelaxOptions {
  double dp = 0, h = 0;
  double orient = 1;     // +1 when the lumen's normals point outwards, else -1
  int iterations = 40;   // most steps
  double band = 0;       // fluid within this distance of a wall particle moves (0: 3h)
  double tolerance = 0;  // stop once every mobile kernel sum is within this of 1 (0: never)
};

struct RelaxStats {
  size_t mobile = 0;     // particles that were free to move
  int iterations = 0;    // steps taken
  double last_step = 0;  // largest step of the last iteration, in dp
  double worst = 0;      // largest |kernel sum - 1| of the mobile particles, before that step
};

struct LumenParticles {
  Body fluid, wall, inlet_buffer, outlet_buffer;
  double lumen_volume = 0;  // m^3
  double lumen_area = 0;    // m^2 (without the opening caps)
  size_t cap_faces = 0;
  int wall_layers = 0;
  RelaxStats relaxation;
};

/// Fluid lattice points inside the closed surface (scan lines along x, CGAL ray crossings),
/// in a deterministic order. `origin` is the lattice's first point.
std::vector<Vec3> fluid_lattice(const class SurfaceIndex& lumen, double spacing);

LumenParticles build_lumen(const TriMesh& lumen, const std::vector<Opening>& openings,
                           const LumenOptions& opt);

/// Near-wall relaxation of the fluid lattice: fluid within `band` of a wall particle moves down
/// the gradient of the Shepard sum sum_j V_j W_ij (fluid, buffers and wall as neighbours; only
/// fluid moves; Jacobi steps clipped to 0.1 dp), staying at least dp / 4 inside `lumen`; this
/// replaces the lattice's staircase next to the wall by a uniform number density (the
/// particle-relaxation idea of Zhu, Zhang & Hu 2021, CPC 258). Deterministic.
RelaxStats relax_near_wall(std::vector<Vec3>& fluid, const std::vector<Vec3>& wall,
                           const std::vector<double>& wall_volume, const std::vector<Vec3>& buffers,
                           const class SurfaceIndex& lumen, const RelaxOptions& opt);

struct NearWallSums {
  std::vector<Vec3> at;     // fluid particles within 2h of a wall particle
  std::vector<double> sum;  // their Shepard sums over fluid, buffers and wall
};
/// Kernel support of the fluid next to the wall (issue 4: every sum within 5 % of 1).
NearWallSums near_wall_kernel_sums(const LumenParticles& lumen, double h);

/// Removes the particles of a fluid-like body closer than `distance` to any of `points`.
size_t remove_near(Body& body, const std::vector<Vec3>& points, double distance);

/// Positions of a body (its "position" field) as vectors.
std::vector<Vec3> body_positions(const Body& b);

}  // namespace vsph::pgen
